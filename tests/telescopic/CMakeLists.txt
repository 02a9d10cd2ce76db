add_executable(telescopic_tests telescopic_model_test.cpp telescopic_walker_test.cpp telescopic_system_test.cpp)
# kneewalk_compute: the gait tests read the assumed parameters through Fig. 4's spec.
target_link_libraries(telescopic_tests PRIVATE kneewalk_compute GTest::gtest_main)
target_compile_definitions(telescopic_tests PRIVATE KNEEWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(telescopic_tests PROPERTIES LABELS unit)
# Suites with fixtures of the same names (kGuess, walker()) are kept out of the unity batch.
set_source_files_properties(telescopic_system_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
