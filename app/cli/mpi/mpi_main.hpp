#pragma once
// The main of every MPI driver: MPI set up and torn down around the driver's run, and its
// errors reported as the single-process commands report theirs.
#include <mpi.h>

#include <iostream>
#include <stdexcept>

#include "cli/options.hpp"
#include "study/field_error.hpp"

namespace kneewalk::cli {

// run(argc, argv, rank, size) gives the exit code. Bad arguments are the same on every rank, so
// rank 0 alone reports them and no rank waits for another; any other failure aborts every rank.
// The drivers walk on threads but call MPI from the main thread only: MPI_THREAD_FUNNELED.
template <class Run>
int mpi_main(const char* name, int argc, char** argv, Run run) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int rc = 0;
  try {
    rc = run(argc, argv, rank, size);
  } catch (const study::FieldError& e) {  // a config value a study refused, named by its flag
    if (rank == 0) std::cerr << name << ": " << e.worded(flag_of) << "\n";
    rc = kExitUsage;
  } catch (const std::invalid_argument& e) {
    if (rank == 0) std::cerr << name << ": " << e.what() << "\n";
    rc = kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << name << " (rank " << rank << "): " << e.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
  return rc;
}

}  // namespace kneewalk::cli
