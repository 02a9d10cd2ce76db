#pragma once
// One's own knee flexion from a file: a CSV with the columns t [s] and angle [rad] (others are
// ignored), one row per sample, read into the periodic spline of model/knee_table.hpp.
#include <memory>
#include <string>

#include "model/knee_table.hpp"
#include "model/params.hpp"

namespace kneewalk::figures {

// Throws std::runtime_error naming the file: unreadable, a column missing or not numeric, or a
// table the spline rejects (its message names the sample).
std::shared_ptr<const KneeTable> read_knee_table(const std::string& path);

// `ref` following the table: T_set its period and δ = 0, unless the caller set them itself
// (then ReferenceParams::validate checks that they agree).
ReferenceParams with_knee_table(ReferenceParams ref, std::shared_ptr<const KneeTable> table, bool keep_tset,
                                bool keep_delta);

}  // namespace kneewalk::figures
