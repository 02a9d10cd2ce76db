// kneewalk-mpi-mfpt: `kneewalk mfpt` over MPI ranks.
//
// Rank r walks the walks i with i % ranks == r (the shards of `kneewalk mfpt --shard r/N`, each
// walk drawing its own terrain stream) on -j threads, and sends (steps, fell) per walk to rank
// 0, which puts walk i at position i: the dataset and sidecar are the single-process ones, byte
// for byte, whatever the ranks or threads. The walks of one σ cost about alike, so a static
// split balances well enough (the basin's driver hands out chunks instead).
//
//   mpirun -np 4 kneewalk-mpi-mfpt --sigma 0.002 --walks 10000 --cap 5000 --scuffing ignored -j 4 -o mfpt.csv
#include <mpi.h>

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/mfpt_options.hpp"
#include "cli/mpi/mpi_main.hpp"
#include "cli/options.hpp"
#include "compute/terminal_progress.hpp"

using namespace kneewalk;

namespace {

int run(int argc, char** argv, int rank, int size) {
  CLI::App app{"kneewalk-mpi-mfpt: mean first-passage time on rough ground over MPI ranks"};
  cli::MfptArgs a;
  app.footer(cli::kExitFooter);
  cli::add_mfpt_options(app, a, /*with_shard=*/false);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return rank == 0 ? app.exit(e) : 0;
  } catch (const CLI::ParseError& e) {
    if (rank == 0) std::cerr << "kneewalk-mpi-mfpt: " << e.what() << "\n";
    return cli::kExitUsage;
  }
  const auto t0 = std::chrono::steady_clock::now();
  study::mfpt::Config shard = a.config;
  shard.shard = {rank, size};
  const study::mfpt::Result part =
      study::mfpt::run(shard, rank != 0 ? study::Progress{} : figures::terminal_progress());
  // Per walk of the part, in its walk order: (steps, fell).
  std::vector<int> mine;
  for (const analysis::FirstPassage& p : part.passages) {
    mine.push_back(p.steps);
    mine.push_back(p.fell ? 1 : 0);
  }
  if (rank != 0) {
    MPI_Send(mine.data(), static_cast<int>(mine.size()), MPI_INT, 0, 1, MPI_COMM_WORLD);
    return 0;
  }
  std::vector<analysis::FirstPassage> walks(static_cast<std::size_t>(a.config.walks));
  for (int from = 0; from < size; ++from) {
    const std::vector<std::size_t> idx = analysis::shard_indices(walks.size(), {from, size});
    std::vector<int> got(2 * idx.size());
    if (from == 0)
      got = mine;
    else
      MPI_Recv(got.data(), static_cast<int>(got.size()), MPI_INT, from, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    for (std::size_t k = 0; k < idx.size(); ++k) walks[idx[k]] = {got[2 * k], got[2 * k + 1] != 0};
  }
  const study::mfpt::Result whole = study::mfpt::whole(a.config, walks);
  cli::report_mfpt(a, whole, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (!a.json) std::printf("(%d ranks)\n", size);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cli::mpi_main("kneewalk-mpi-mfpt", argc, argv, run); }
