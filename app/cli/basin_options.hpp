#pragma once
// Options shared by `kneewalk basin` and the MPI driver `kneewalk-mpi-basin`: model, grid
// (slice or volume, resolution), membership rules, shard, threads, output.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "analysis/basin.hpp"
#include "study/basin.hpp"
#include "cli/options.hpp"

namespace kneewalk::cli {

struct BasinArgs {
  ModelOptions model;         // scuffing ends a step unless --scuffing ignored (Section 6.3's basin)
  std::string slice = "all";  // a, b, c or all (the three of Fig. 15)
  bool volume = false;
  std::optional<int> res;  // default study::basin::kDefaultSliceRes / kDefaultVolumeRes
  std::string shard;       // "I/N"
  int threads = 0;
  std::string out;
  bool quiet = false, json = false;  // json: the summary as one JSON object
  analysis::BasinOptions rules;
  DfcOptions dfc;
};

// Adds the positional slice and --volume --res --shard -j -o -q --max-steps --capture-tol
// --cycle-tol --dfc-gain --dfc-state and the model options (--scuffing among them). `with_shard` false leaves out --shard.
void add_basin_options(CLI::App& app, BasinArgs& a, bool with_shard = true);

analysis::BasinSetup basin_setup(const BasinArgs& a);
// The study the arguments name (the shard parsed). Throws std::invalid_argument (one line) for
// a slice given with --volume or a malformed --shard.
study::basin::Config basin_config(const BasinArgs& a);
// The grids the arguments name, through the model's fixed point. Throws std::invalid_argument
// (one line) for a bad resolution.
std::vector<analysis::BasinGrid> basin_grids(const BasinArgs& a, const Vec3& fixed_point);

void ensure_parent(const std::string& path);  // creates the folder a file will go to

// Writes the run's dataset and sidecar to a.out, and prints a per-grid summary to stdout (to
// stderr when the dataset goes to stdout).
void report_basin(const BasinArgs& a, const study::basin::Result& r, double seconds);

}  // namespace kneewalk::cli
