#pragma once
// The basin-ball study (Section 6.3's 5.38 %, `kneewalk basin-ball`, Python's basin_ball()): the
// largest ball, in the relative metric, around the gait's fixed point inside its basin, found by
// bisection along evenly spread directions (analysis::basin_ball), with the exits along every
// direction as a dataset and, given a basin dataset, the radius its slices allow.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/basin.hpp"
#include "io/dataset.hpp"
#include "study/progress.hpp"

namespace kneewalk::study::basin_ball {

struct Config {
  analysis::BasinSetup setup;         // the model and the membership rules, as the basin study's
  analysis::BallOptions ball;         // directions, march, largest radius, bisection tolerance
  std::optional<io::Dataset> slices;  // a basin dataset whose slices verify the radius
  int threads = 0;                    // 0: KNEEWALK_THREADS or all cores
};

struct Result {
  Config config;
  analysis::BasinModel model;
  analysis::BallResult ball;
  // Per slice of `slices` ("a", "b", "c") that holds a non-member: its nearest one's distance.
  std::vector<std::pair<std::string, double>> slice_radii;
  double seconds = 0.0;  // wall-clock time of the run
};

// Throws ParameterError for options a double cannot resolve, before the fixed point is sought.
// One progress phase, "basin-ball", of one unit per direction.
Result run(const Config& c, const Progress& progress = {});

// One row per direction: direction, u_theta1, u_dtheta1, u_dtheta2, exit, exit_class.
io::Dataset to_dataset(const Result& r);
// The basin study's description of the model (no grids) and "ball": the options and the radius.
nlohmann::json sidecar(const Result& r);
// The summary `basin-ball --json` prints: radius, the paper's, directions, the worst direction,
// its exit point and class, the slices' radii and the seconds.
nlohmann::json summary(const Result& r);

}  // namespace kneewalk::study::basin_ball
