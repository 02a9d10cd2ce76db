#pragma once
// Walking speed against the foot radius (beyond the paper; paper/extra/speed_radius.toml): the
// period-1 gait of one knee reference at every foot radius R of a grid, followed by
// continuation from the paper's fixed point at the grid's nearest value outward, and its speed,
// step period, specific resistance and largest multiplier.
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/gait.hpp"
#include "io/dataset.hpp"
#include "sim/walker.hpp"
#include "study/progress.hpp"

namespace kneewalk::study::speed_radius {

struct Config {
  sim::WalkerInputs model;                   // Table I (R replaced per grid value), the Section 5.2 reference
  double from = 0.3, to = 0.6, step = 0.01;  // the foot radii [m]
  int settle = 200;                          // steps walked before retrying Newton where it fails
};

struct Point {
  double R = 0.0;
  analysis::GaitFixedPoint gait;  // gait.fp.converged: a period-1 gait was found
  analysis::GaitDescriptors descriptors;
};

struct Result {
  Config config;
  std::vector<Point> points;  // in grid order
};

// Throws FieldError ("step", "to") for an empty or inverted grid, or one of more than 10^4
// values. One progress phase, "speed_radius", of one unit per radius.
Result run(const Config& c, const Progress& progress = {});

// One row per radius: R, found, speed, step_period, step_length, specific_resistance,
// max_multiplier (NaN where no gait).
io::Dataset to_dataset(const Result& r);
// The grid, the model, the reference, the scuffing rule and the range of R that walks.
nlohmann::json sidecar(const Result& r);

}  // namespace kneewalk::study::speed_radius
