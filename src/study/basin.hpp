#pragma once
// The basin study (Section 6.3, Fig. 15, `kneewalk basin`, Python's basin()): the class of every
// point of the paper's slices or of the 3-D volume under analysis/basin.hpp's rules — or of one
// shard of those points — as plain results, their dataset (one row per point) and the sidecar
// that describes the run; shards merge back into one run byte for byte. Section 6.3's readings
// of a run of the slices: each slice's shares and whether it holds the fixed point inside its
// basin, and the 5.38 % ball under each plain reading of the print's "relative error".
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/basin.hpp"
#include "io/dataset.hpp"
#include "study/progress.hpp"

namespace kneewalk::study::basin {

using analysis::BasinClass;

inline constexpr int kDefaultSliceRes = 101;  // Fig. 15
inline constexpr int kDefaultVolumeRes = 41;  // as paper/extra/basin3d.toml

// A basin run: the setup (model, reference, scuffing ignored, membership rules), which grids
// (the paper's slices "a", "b", "c", any of them, or the 3-D volume) and which shard of them.
struct Config {
  analysis::BasinSetup setup;
  std::string slices = "abc";
  bool volume = false;
  std::optional<int> res;                // points per axis; default kDefaultSliceRes or kDefaultVolumeRes
  std::optional<analysis::Shard> shard;  // one shard of the points, named in the sidecar; none: every point
  int threads = 0;                       // 0: KNEEWALK_THREADS or all cores
};

// The grids a configuration names, through a fixed point. Throws std::invalid_argument (one
// line) for an unknown slice or a bad resolution, before any costly work when given the
// printed fixed point.
std::vector<analysis::BasinGrid> grids(const Config& c, const Vec3& fixed_point);

// The points of one grid a run classified: grid indices ascending, and their classes.
struct GridPoints {
  std::vector<std::size_t> indices;
  std::vector<analysis::BasinPoint> points;
};

struct Result {
  Config config;
  analysis::BasinModel model;
  std::vector<analysis::BasinGrid> grids;
  std::vector<GridPoints> classified;  // [grid]: the shard's points of that grid
};
// Finds the gait, then classifies the shard's points of every grid in one parallel loop (the
// threads stay busy to the end): one progress phase, "basin", of one unit per point.
Result run(const Config& c, const Progress& progress = {});

// One row per classified point, grid by grid, in index order, in columns().
io::Dataset to_dataset(const Result& r);
// The run: grids, model, reference, options, fixed point (model_json), and "shard" when the
// configuration names one.
nlohmann::json sidecar(const Result& r);

// Parses "I/N" (the command line's --shard); throws FieldError naming "shard".
analysis::Shard parse_shard(const std::string& text);

// The dataset's columns: grid,i,ix,iy,iz,theta1,dtheta1,dtheta2,class,steps,period
std::vector<std::string> columns();
// The description of the model a basin was classified under: model, reference, scuffing,
// integrator, fixed point with its multipliers, metric, membership rules and any control.
nlohmann::json model_json(const analysis::BasinSetup& s, const analysis::BasinModel& m);

// Share of each class in a dataset's rows (optionally only those of one grid).
struct Summary {
  std::size_t points = 0;
  std::array<std::size_t, analysis::kBasinClassCount> counts{};
  double mean_steps = 0.0;
  double share(BasinClass c) const { return points ? double(counts[static_cast<int>(c)]) / points : 0.0; }
};
Summary summarize(const io::Dataset& d, const std::string& grid = "");

// Reassembles shard datasets (files written with meta["shard"] = {index, count}) into the
// dataset and meta of a single run. Throws std::runtime_error naming the file when parts are
// missing, repeated, from different runs, or incomplete.
struct Merged {
  io::Dataset data;
  nlohmann::json meta;
};
Merged merge_parts(const std::vector<std::string>& part_paths);

// The largest ball (relative metric) around the fixed point that a slice's data allow: the
// smallest distance from the fixed point to a non-member point of that grid. Verifies the ball
// on the slices: it must be ≥ the ball radius (up to the grid spacing).
double slice_ball_radius(const io::Dataset& d, const analysis::RelativeMetric& m, const std::string& grid);

// One grid cell's diagonal in the relative metric: a fixed point whose nearest non-member on
// the grid is farther than this sits inside a black region, not on its edge.
double cell_diagonal(const analysis::BasinGrid& g, const analysis::RelativeMetric& m);

// --- Section 6.3's readings of a run -----------------------------------------------------------
struct ReadingsConfig {
  int ball_directions = analysis::BallOptions{}.directions;  // the ball's bisection directions
};
struct GridReading {
  std::string grid;
  Summary summary;
  double nearest_non_member = 0.0;  // slice_ball_radius
  double cell_diagonal = 0.0;
  bool contains_fixed_point() const { return nearest_non_member > cell_diagonal; }
};
// The ball's radius under one norm: for any norm N the largest ball is the least over the
// directions of N(exit point − x*), since N scales along a ray.
struct BallReading {
  std::string reading;  // the norm, in words
  double radius_percent = 0.0;
};
struct Readings {
  std::vector<GridReading> grids;  // [grid of the run]
  int ball_directions = 0;
  analysis::BallResult ball;         // in the relative metric, the exits bounded by every reading's minimum
  std::vector<BallReading> by_norm;  // the relative metric's own (Euclidean) first
};
// Classifies nothing again: the grids' readings come from the run, the ball from a basin-ball
// run on its setup (one progress phase, "basin-ball").
Readings readings(const ReadingsConfig& c, const Result& r, const Progress& progress = {});
// "summary": per grid its points, shares, mean steps, nearest non-member, cell diagonal and
// whether it contains the fixed point; "ball": the radius, directions, worst direction and class,
// the readings and their radii in order.
nlohmann::json sidecar(const Readings& r);

}  // namespace kneewalk::study::basin
