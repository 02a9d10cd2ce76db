#pragma once
// The gait study (`kneewalk fixed-point`, Python's fixed_point()): the period-1 gait of a model,
// its multipliers, descriptors and, on request, their sensitivities — set up once.
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "analysis/dfc.hpp"
#include "analysis/gait.hpp"
#include "sim/walker.hpp"

namespace kneewalk::study::gait {

struct Config {
  sim::WalkerInputs model;     // Table I, the Section 5.2 reference, scuffing ending a step
  std::optional<Vec3> guess;   // Newton's start; default: the paper's printed fixed point
  int settle = 200;            // steps walked before retrying Newton when it fails
  bool sensitivities = false;  // also d/d(A_m, T_set, δ) of the fixed point and descriptors
  // Delayed feedback control (analysis/dfc.hpp): the same fixed point, the augmented multipliers.
  std::optional<analysis::dfc::Control> control;
};

struct Result {
  Config config;
  analysis::GaitFixedPoint gait;
  analysis::GaitDescriptors descriptors;
  std::optional<analysis::GaitSensitivities> sensitivities;
  std::vector<std::complex<double>> controlled_multipliers;  // with a control: largest |·| first
};

// No period-1 gait for the parameters: the outcome that ended the search (Walked when Newton
// just did not converge). what(): "no gait for these parameters: <why>".
struct NoGait : std::runtime_error {
  NoGait(const std::string& why, sim::Outcome o) : std::runtime_error(why), outcome(o) {}
  sim::Outcome outcome;
};

// Throws NoGait, or std::runtime_error when the sensitivities were asked for and the step from
// the fixed point fails when differentiated.
Result run(const Config& c);

// The gait's one JSON form (`fixed-point --json`, Python's GaitFixedPoint.to_dict()): fixed
// point, multipliers, descriptors, any sensitivities and, with a control, "dfc": the gain, the
// state fed back and the augmented multipliers. The study writes no dataset.
nlohmann::json sidecar(const Result& r);

}  // namespace kneewalk::study::gait
