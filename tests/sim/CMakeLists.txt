add_executable(sim_tests walker_test.cpp event_integrator_test.cpp hybrid_system_test.cpp terrain_test.cpp)
target_link_libraries(sim_tests PRIVATE kneewalk_sim GTest::gtest_main)
gtest_discover_tests(sim_tests PROPERTIES LABELS unit)
