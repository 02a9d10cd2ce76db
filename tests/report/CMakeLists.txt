# The report in a real browser (headless Chromium): every image decodes, every claim has a row,
# the verdict is first and in view at 1400 and 390 px. Its screenshots are kept in artifacts/.
add_executable(report_tests report_test.cpp)
target_link_libraries(report_tests PRIVATE kneewalk_report GTest::gtest_main)
target_compile_definitions(report_tests PRIVATE KNEEWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                KNEEWALK_ARTIFACT_DIR="${CMAKE_CURRENT_BINARY_DIR}/artifacts")
gtest_discover_tests(report_tests)

# The claims themselves: each can fail, tolerances are justified, consistency checks apart,
# explanations read their numbers from the data.
add_executable(claims_tests claims_meta_test.cpp document_test.cpp explanation_test.cpp)
target_link_libraries(claims_tests PRIVATE kneewalk_report GTest::gtest_main)
target_compile_definitions(claims_tests PRIVATE KNEEWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(claims_tests)
