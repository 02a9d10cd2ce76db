# Fig. 15 at 101 × 101 per slice: wall time and mean steps per point.
add_executable(bench_basin bench_basin.cpp)
target_link_libraries(bench_basin PRIVATE kneewalk_study benchmark::benchmark)
