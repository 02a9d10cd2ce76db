# Image and number tests of the paper's figures: the real specs, the real pipeline, small PNGs.
add_executable(figure_tests figure_test.cpp schematic_test.cpp placement_test.cpp)
target_link_libraries(figure_tests PRIVATE kneewalk_pipeline kneewalk_report GTest::gtest_main)
target_compile_definitions(figure_tests PRIVATE KNEEWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(figure_tests DISCOVERY_TIMEOUT 60)

# The figure contracts against the registry, the claims and the sidecars written: cheap (the
# paper's quick figures and two extras at their CI profile), so in `make check`.
add_executable(contract_tests contract_test.cpp)
target_link_libraries(contract_tests PRIVATE kneewalk_pipeline kneewalk_report GTest::gtest_main)
target_compile_definitions(contract_tests PRIVATE KNEEWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(contract_tests PROPERTIES LABELS unit)
