# Beyond the paper (issue 15): bifurcations and delayed feedback control.
add_executable(extra_bif_tests dfc_test.cpp)
target_link_libraries(extra_bif_tests PRIVATE kneewalk_study GTest::gtest_main)
gtest_discover_tests(extra_bif_tests PROPERTIES LABELS unit)
