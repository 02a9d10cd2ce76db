#pragma once
// The basin study (Section 6.3, Fig. 15): what analysis/basin.hpp classifies, as a dataset —
// one row per grid point — with the sidecar that describes the run, shards that merge back into
// one run byte for byte, and the summaries the command line and the figure print.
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
  std::optional<int> res;  // points per axis; default kDefaultSliceRes or kDefaultVolumeRes
  analysis::Shard shard;   // {0, 1}: every point
  int threads = 0;         // 0: KNEEWALK_THREADS or all cores
};

// The grids a configuration names, through a fixed point. Throws std::invalid_argument (one
// line) for an unknown slice or a bad resolution, before any costly work when given the
// printed fixed point.
std::vector<analysis::BasinGrid> grids(const Config& c, const Vec3& fixed_point);

struct Result {
  analysis::BasinModel model;
  std::vector<analysis::BasinGrid> grids;
  io::Dataset data;  // the shard's rows of every grid, grid by grid, in index order
};
// Finds the gait, then classifies the shard's points of every grid in one parallel loop (the
// threads stay busy to the end): one progress phase, "basin", of one unit per point.
Result run(const Config& c, const Progress& progress = {});

// The largest ball around the model's fixed point inside the basin (the paper's 5.38 %): one
// progress phase, "basin-ball", of one unit per direction.
analysis::BallResult ball(const analysis::BasinModel& m, const analysis::BallOptions& o, int threads,
                          const Progress& progress = {});

// Parses "I/N" (the command line's --shard); throws std::invalid_argument with a one-line
// message ("--shard 3/2: ...").
analysis::Shard parse_shard(const std::string& text);

// The dataset of a grid (or a shard of it): one row per point, in index order, columns
//   grid,i,ix,iy,iz,theta1,dtheta1,dtheta2,class,steps,period
std::vector<std::string> columns();
void append_rows(io::Dataset& d, const analysis::BasinGrid& g, const std::vector<std::size_t>& indices,
                 const std::vector<analysis::BasinPoint>& points);
// The sidecar's description of a run: grids, model, reference, options, fixed point.
nlohmann::json meta(const analysis::BasinSetup& s, const analysis::BasinModel& m,
                    const std::vector<analysis::BasinGrid>& grids);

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

}  // namespace kneewalk::study::basin
