add_executable(sim_tests walker_test.cpp event_integrator_test.cpp hybrid_system_test.cpp terrain_test.cpp invariants_test.cpp)
target_link_libraries(sim_tests PRIVATE kneewalk_sim GTest::gtest_main)
gtest_discover_tests(sim_tests PROPERTIES LABELS unit)
# Suites with fixtures of the same names (kFixed) are kept out of the unity batch.
set_source_files_properties(hybrid_system_test.cpp terrain_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
