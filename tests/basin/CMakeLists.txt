# Basin of attraction (Section 6.3, Fig. 15): classification, determinism, shards, MPI, ball.
add_executable(basin_tests basin_test.cpp)
target_link_libraries(basin_tests PRIVATE kneewalk_study GTest::gtest_main)
add_dependencies(basin_tests kneewalk)
target_compile_definitions(basin_tests PRIVATE KNEEWALK_CLI="$<TARGET_FILE:kneewalk>")
add_dependencies(basin_tests kneewalk-mpi-basin kneewalk-mpi-mfpt)
target_compile_definitions(basin_tests PRIVATE KNEEWALK_MPI_BASIN="$<TARGET_FILE:kneewalk-mpi-basin>"
  KNEEWALK_MPI_MFPT="$<TARGET_FILE:kneewalk-mpi-mfpt>"
  KNEEWALK_MPIEXEC="${MPIEXEC_EXECUTABLE}")
gtest_discover_tests(basin_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
