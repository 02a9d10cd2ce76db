# Tests for kneewalk_plot. The demo figure is shared with the benchmark and the
# plot_demo tool that renders it for a visual check.
add_library(kneewalk_plot_demo STATIC demo_figure.cpp)
target_include_directories(kneewalk_plot_demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kneewalk_plot_demo PUBLIC kneewalk_plot)

add_executable(plot_tests
  figure_test.cpp
  image_compare_test.cpp
  output_test.cpp
  placement_test.cpp
  png_meta_test.cpp
  stick_test.cpp
  ticks_test.cpp)
target_link_libraries(plot_tests PRIVATE kneewalk_plot_demo GTest::gtest_main)
target_include_directories(plot_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
gtest_discover_tests(plot_tests PROPERTIES LABELS unit)

add_executable(plot_demo plot_demo.cpp)
target_link_libraries(plot_demo PRIVATE kneewalk_plot_demo)
