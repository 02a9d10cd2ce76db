add_executable(video_tests encoder_test.cpp render_test.cpp golden_test.cpp animation_test.cpp)
# The animation tests check the study's dataset against the frames drawn from it; they read the
# telescopic subject's config as the front ends do (kneewalk_compute).
target_link_libraries(video_tests PRIVATE kneewalk_video kneewalk_plot kneewalk_compute kneewalk_study GTest::gtest_main)
target_include_directories(video_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(video_tests PRIVATE
  KNEEWALK_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden/video"
  KNEEWALK_TELESCOPIC_SPEC="${PROJECT_SOURCE_DIR}/paper/specs/fig04.toml"
  KNEEWALK_VIDEO_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(video_tests DISCOVERY_TIMEOUT 60)
# Runs the real `kneewalk video` and decodes what it wrote.
add_executable(video_cli_tests video_cli_test.cpp)
target_link_libraries(video_cli_tests PRIVATE kneewalk_video GTest::gtest_main)
target_include_directories(video_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(video_cli_tests PRIVATE KNEEWALK_BIN="$<TARGET_FILE:kneewalk>"
  KNEEWALK_TELESCOPIC_SPEC="${PROJECT_SOURCE_DIR}/paper/specs/fig04.toml")
add_dependencies(video_cli_tests kneewalk)
gtest_discover_tests(video_cli_tests DISCOVERY_TIMEOUT 60)
# The 3-D view's geometry (video/camera.hpp) on its own: no OSMesa context, no encoder.
add_executable(camera_tests camera_test.cpp)
target_link_libraries(camera_tests PRIVATE kneewalk_video GTest::gtest_main)
gtest_discover_tests(camera_tests PROPERTIES LABELS unit)
