# Runs the real binary: what a user types, including bad input.
add_executable(cli_tests cli_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(cli_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(cli_tests PRIVATE KNEEWALK_BIN="$<TARGET_FILE:kneewalk>")
add_dependencies(cli_tests kneewalk)
gtest_discover_tests(cli_tests PROPERTIES LABELS unit)
