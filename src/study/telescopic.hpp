#pragma once
// The telescopic-leg biped's gait of Figs. 3–4 (its walker and fixed point, as Fig. 4, the video
// and the tests all use them) and Fig. 4's record of it: the steady gait from its fixed point on
// the dense output, a walk from a far start that settles onto it, the energy balance per step.
// The parameters come in as config: the front end reads them (figures/telescopic_config.hpp reads
// the file a figure spec's `parameters` key names, paper/telescopic.toml for Fig. 4).
//
//   const auto cfg = kneewalk::figures::telescopic_config(spec);  // the spec's file and start
//   const auto r = kneewalk::study::telescopic::run(cfg);
//   kneewalk::io::write_dataset("fig04.csv", time_series(r), sidecar(r));
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/fixed_point.hpp"
#include "analysis/gait.hpp"
#include "geometry/pose.hpp"
#include "io/dataset.hpp"
#include "model/telescopic_biped.hpp"
#include "sim/telescopic_walker.hpp"
#include "study/progress.hpp"

namespace kneewalk::study::telescopic {

// The biped: the assumed parameters and the file they were read from (recorded by name).
struct Setup {
  std::string path;  // the parameter file as resolved
  TelescopicParams params;
  TelescopicReference ref;
};

// {"file", "model", "reference"} for a dataset's sidecar.
nlohmann::json to_json(const Setup& s);

// The walker of the gait. Point feet: the new swing foot starts on the ground and the shortening
// lifts it, so a touchdown behind the stance foot at lift-off is not a scuff that ends the step.
sim::TelescopicWalker walker(const Setup& s, double tolerance = analysis::kNewtonTolerance);

struct Config {
  Setup setup;
  std::string source;         // where the config was read from (a spec's path), named in errors
  std::optional<Vec3> start;  // Newton's guess (θ1, θ̇1, θ̇2) for the fixed point
  // Fig. 4's record: a walk of far_steps from far_start (when given), then `steps` steps of the
  // steady gait sampled at `rate` per second, a stick posture every stick_interval.
  std::optional<Vec3> far_start;
  int far_steps = 100;
  int steps = 4;
  double rate = 500.0;          // [1/s]
  double stick_interval = 0.1;  // [s]
};

// The gait's fixed point (analysis::find_telescopic_gait) from c.start; check `converged`.
// Throws std::runtime_error naming c.source when there is no start.
analysis::FixedPoint<3> gait(const Config& c, const sim::TelescopicWalker& w);

// A sample of the recording: the state at local time t_local into step `step`.
struct SeriesPoint {
  double t = 0.0;
  int step = 0;
  double t_local = 0.0;
  sim::TelescopicState state;
};
struct Result {
  Config config;
  analysis::FixedPoint<3> fixed_point;
  sim::TelescopicStep gait;  // the step from the fixed point
  sim::Outcome far_outcome = sim::Outcome::Walked;
  double far_final_distance = 0.0;  // |last section − fixed point| after the far walk (inf if it fell)
  std::vector<SeriesPoint> series;  // exact rows at each step's ends, the grid samples between
  std::vector<WalkerPose> sticks;   // every stick_interval
  std::vector<double> periods;      // of the recorded steps
  double min_clearance = 0.0;       // swing-foot height, lowest over the recording
  double energy_rise = 0.0;         // the smallest rise of energy while shortening, over the steps
};
// Throws std::runtime_error when there is no fixed point near c.start or a recorded step fails.
Result run(const Config& c, const Progress& progress = {});
// t,step,theta1,theta2,dtheta1,dtheta2,b2,db2,energy,force,clearance: one row per sample.
io::Dataset time_series(const Result& r);
// The stick postures (io/pose_table's pose columns).
io::Dataset sticks(const Result& r);
// The parameters, the starts, the fixed point with its multipliers, the step period against
// T_set and the energy balance per step.
nlohmann::json sidecar(const Result& r);

}  // namespace kneewalk::study::telescopic
