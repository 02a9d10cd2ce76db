add_executable(model_tests model_test.cpp impact_test.cpp params_test.cpp trig_test.cpp knee_table_test.cpp)
target_link_libraries(model_tests PRIVATE kneewalk_model GTest::gtest_main)
gtest_discover_tests(model_tests PROPERTIES LABELS unit)
