# Beyond the paper (issue 15): bifurcations and delayed feedback control.
add_executable(extra_bif_tests dfc_test.cpp)
target_link_libraries(extra_bif_tests PRIVATE kneewalk_study GTest::gtest_main)
gtest_discover_tests(extra_bif_tests PROPERTIES LABELS unit)
add_executable(extra_bif_claims_tests claims_test.cpp)
target_link_libraries(extra_bif_claims_tests PRIVATE kneewalk_report GTest::gtest_main)
target_compile_definitions(extra_bif_claims_tests PRIVATE KNEEWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(extra_bif_claims_tests PROPERTIES LABELS unit)
