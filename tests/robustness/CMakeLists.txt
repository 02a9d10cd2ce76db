# Hostile input and faults, driven through the real binary: each case asserts the one-line
# error, the exit code and the file system afterwards (nothing replaced, nothing partial, no
# temporaries). Library-level cases (concurrent writers of one dataset) link kneewalk_io kneewalk_model.
add_executable(robustness_tests robustness_test.cpp atomic_file_test.cpp)
target_link_libraries(robustness_tests PRIVATE kneewalk_io kneewalk_model GTest::gtest_main)
target_include_directories(robustness_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(robustness_tests PRIVATE KNEEWALK_BIN="$<TARGET_FILE:kneewalk>"
  KNEEWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(robustness_tests kneewalk)
gtest_discover_tests(robustness_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
