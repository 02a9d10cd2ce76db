add_executable(analysis_tests gait_test.cpp sensitivity_test.cpp terrain_test.cpp ball_test.cpp knee_table_test.cpp)
target_link_libraries(analysis_tests PRIVATE kneewalk_study GTest::gtest_main)
gtest_discover_tests(analysis_tests PROPERTIES LABELS unit)

add_executable(optimize_tests optimize_test.cpp)
target_link_libraries(optimize_tests PRIVATE kneewalk_study GTest::gtest_main)
gtest_discover_tests(optimize_tests PROPERTIES LABELS unit)
# Suites with fixtures of the same names (nominal()) are kept out of the unity batch.
set_source_files_properties(sensitivity_test.cpp terrain_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
