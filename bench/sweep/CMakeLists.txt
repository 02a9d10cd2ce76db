# All three parameter studies of Figs. 12–14 at step 0.01 (the figures' resolution), timed once.
add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE kneewalk_study benchmark::benchmark_main)
