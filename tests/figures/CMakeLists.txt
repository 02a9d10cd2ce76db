# Image and number tests of the paper's figures: the real specs, the real pipeline, small PNGs.
add_executable(figure_tests figure_test.cpp schematic_test.cpp placement_test.cpp)
target_link_libraries(figure_tests PRIVATE kneewalk_pipeline kneewalk_report GTest::gtest_main)
target_compile_definitions(figure_tests PRIVATE KNEEWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(figure_tests DISCOVERY_TIMEOUT 60)
