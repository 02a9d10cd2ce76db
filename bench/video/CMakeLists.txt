add_executable(bench_video bench_video.cpp)
# The synthetic walk used by the tests is the benchmark's input too.
target_include_directories(bench_video PRIVATE ${PROJECT_SOURCE_DIR}/tests/video)
target_link_libraries(bench_video PRIVATE kneewalk_video benchmark::benchmark)
