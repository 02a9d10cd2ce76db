// kneewalk-mpi-basin: `kneewalk basin` over MPI ranks with dynamic load balancing.
//
// Rank 0 cuts the grid points (the grids in order, each point by index) into chunks and hands
// a chunk to whichever rank asks; every rank, rank 0 included (on a second thread that makes
// no MPI calls: MPI_THREAD_FUNNELED), classifies its chunk on -j threads and returns the
// results. Rank 0 stores result k at position k, so the dataset is the single-process one, byte
// for byte, whatever the ranks, threads or timing.
//
//   mpirun -np 4 kneewalk-mpi-basin --volume --res 61 -j 4 -o basin3d.csv
#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <thread>

#include "analysis/basin.hpp"
#include "analysis/parallel.hpp"
#include "cli/basin_options.hpp"
#include "cli/mpi/mpi_main.hpp"
#include "io/progress.hpp"

using namespace kneewalk;

namespace {

enum Tag : int { kRequest = 1, kWork = 2, kResult = 3, kStop = 4 };

struct Chunk {
  long begin = 0, end = 0;  // positions in the flattened work list
};

// All grid points of all grids, flattened: position → (grid, index).
struct WorkList {
  std::vector<std::pair<std::size_t, std::size_t>> items;
  explicit WorkList(const std::vector<analysis::BasinGrid>& grids) {
    for (std::size_t g = 0; g < grids.size(); ++g)
      for (std::size_t i = 0; i < grids[g].size(); ++i) items.emplace_back(g, i);
  }
};

// Classifies positions [begin, end) into flat ints (class, steps, period) per point.
std::vector<int> compute(const analysis::BasinClassifier& c, const std::vector<analysis::BasinGrid>& grids,
                         const WorkList& w, Chunk ch, unsigned threads) {
  const std::size_t n = static_cast<std::size_t>(ch.end - ch.begin);
  std::vector<int> out(3 * n);
  analysis::parallel_for(n, threads, [&](std::size_t k) {
    const auto [g, i] = w.items[static_cast<std::size_t>(ch.begin) + k];
    const analysis::BasinPoint p = c.classify(grids[g].point(i));
    out[3 * k] = static_cast<int>(p.cls);
    out[3 * k + 1] = p.steps;
    out[3 * k + 2] = p.period;
  });
  return out;
}

int run(int argc, char** argv, int rank, int size) {
  CLI::App app{"kneewalk-mpi-basin: basin of attraction (Fig. 15) over MPI ranks"};
  cli::BasinArgs a;
  app.footer(cli::kExitFooter);
  cli::add_basin_options(app, a, /*with_shard=*/false);
  int chunk = 64;
  app.add_option("--chunk", chunk, "points per work unit handed out by rank 0")
      ->check(cli::in(ValueDomain::count(1, 1e9)))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return rank == 0 ? app.exit(e) : 0;
  } catch (const CLI::ParseError& e) {
    if (rank == 0) std::cerr << "kneewalk-mpi-basin: " << e.what() << "\n";
    return cli::kExitUsage;
  }
  const auto t0 = std::chrono::steady_clock::now();
  (void)cli::basin_grids(a, analysis::paper_fixed_point());  // bad --res: fail before any work
  if (a.out.empty() && rank == 0) std::fprintf(stderr, "kneewalk-mpi-basin: no -o/--out, printing the summary only\n");
  const analysis::BasinSetup s = cli::basin_setup(a);
  const analysis::BasinModel m = analysis::make_basin_model(s);  // deterministic: the same on every rank
  const auto grids = cli::basin_grids(a, m.gait.fp.x);
  const WorkList work(grids);
  const long total = static_cast<long>(work.items.size());
  const unsigned threads = analysis::thread_count(a.threads);

  if (rank != 0) {
    for (;;) {
      int dummy = 0;
      MPI_Send(&dummy, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
      long range[2];
      MPI_Status st;
      MPI_Recv(range, 2, MPI_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
      if (st.MPI_TAG == kStop) break;
      const std::vector<int> res = compute(m.classifier, grids, work, {range[0], range[1]}, threads);
      MPI_Send(range, 2, MPI_LONG, 0, kResult, MPI_COMM_WORLD);
      MPI_Send(res.data(), static_cast<int>(res.size()), MPI_INT, 0, kResult, MPI_COMM_WORLD);
    }
    return 0;
  }

  // Rank 0: dispenser, collector, and a local worker thread.
  std::atomic<long> next{0};
  auto take = [&](Chunk& ch) {
    const long b = next.fetch_add(chunk);
    if (b >= total) return false;
    ch = {b, std::min(total, b + chunk)};
    return true;
  };
  std::vector<int> results(3 * static_cast<std::size_t>(total), -1);
  io::Progress progress("basin (" + std::to_string(size) + " ranks)", static_cast<std::size_t>(total));
  std::thread local([&] {
    for (Chunk ch; take(ch);) {
      const std::vector<int> res = compute(m.classifier, grids, work, ch, threads);
      std::copy(res.begin(), res.end(), results.begin() + 3 * ch.begin);  // disjoint ranges: no lock
      progress.advance(static_cast<std::size_t>(ch.end - ch.begin));
    }
  });
  int stopped = 0;
  while (stopped < size - 1) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {  // poll gently: rank 0's cores belong to its worker thread
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    if (st.MPI_TAG == kRequest) {
      int dummy;
      MPI_Recv(&dummy, 1, MPI_INT, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      Chunk ch;
      if (take(ch)) {
        long range[2] = {ch.begin, ch.end};
        MPI_Send(range, 2, MPI_LONG, st.MPI_SOURCE, kWork, MPI_COMM_WORLD);
      } else {
        long range[2] = {0, 0};
        MPI_Send(range, 2, MPI_LONG, st.MPI_SOURCE, kStop, MPI_COMM_WORLD);
        ++stopped;
      }
    } else if (st.MPI_TAG == kResult) {
      long range[2];
      MPI_Recv(range, 2, MPI_LONG, st.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      const int n = static_cast<int>(3 * (range[1] - range[0]));
      MPI_Recv(results.data() + 3 * range[0], n, MPI_INT, st.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      progress.advance(static_cast<std::size_t>(range[1] - range[0]));
    }
  }
  local.join();

  // The single-process study's result: every point of every grid, in index order.
  study::basin::Result r{cli::basin_config(a), m, grids, {}};
  std::size_t pos = 0;
  for (const auto& g : grids) {
    study::basin::GridPoints& c = r.classified.emplace_back();
    for (std::size_t i = 0; i < g.size(); ++i, ++pos) {
      if (results[3 * pos] < 0)
        throw std::runtime_error("kneewalk-mpi-basin: point " + std::to_string(pos) + " missing");
      c.indices.push_back(i);
      c.points.push_back(
          {static_cast<analysis::BasinClass>(results[3 * pos]), results[3 * pos + 1], results[3 * pos + 2]});
    }
  }
  cli::report_basin(a, r, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  std::printf("(%d ranks × %u threads, chunks of %d points)\n", size, threads, chunk);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cli::mpi_main("kneewalk-mpi-basin", argc, argv, run); }
