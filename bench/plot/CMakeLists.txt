# Rendering cost of one multi-panel journal figure (the demo figure from tests/plot).
add_executable(bench_plot bench_plot.cpp)
target_link_libraries(bench_plot PRIVATE kneewalk_plot_demo benchmark::benchmark_main)
