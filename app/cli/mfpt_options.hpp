#pragma once
// The options and report of `kneewalk mfpt`, shared with kneewalk-mpi-mfpt (app/cli/mpi), so
// that both take the same arguments and print and write the same results.
#include <string>

#include <CLI/CLI.hpp>

#include "study/mfpt.hpp"

namespace kneewalk::cli {

struct MfptArgs {
  study::mfpt::Config config;
  std::string shard, out;
  bool json = false, quiet = false;
};
// --shard only where `with_shard` (the MPI driver splits the walks over its ranks itself).
void add_mfpt_options(CLI::App& app, MfptArgs& a, bool with_shard);
// Writes -o/--out (when given) and prints the estimate (one JSON object with --json).
void report_mfpt(const MfptArgs& a, const study::mfpt::Result& r, double seconds);

}  // namespace kneewalk::cli
