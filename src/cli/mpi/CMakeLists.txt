# kneewalk-mpi-basin: the basin of attraction over MPI ranks (built only when MPI is found;
# Debian: openmpi-bin libopenmpi-dev, see scripts/deps.sh).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_executable(kneewalk-mpi-basin mpi_basin.cpp ../basin_options.cpp ../options.cpp)
  target_include_directories(kneewalk-mpi-basin PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(kneewalk-mpi-basin PRIVATE kneewalk_core MPI::MPI_CXX CLI11::CLI11)
  message(STATUS "kneewalk-mpi-basin: MPI ${MPI_CXX_VERSION} (${MPIEXEC_EXECUTABLE})")
else()
  message(STATUS "kneewalk-mpi-basin: MPI not found, not built")
endif()
