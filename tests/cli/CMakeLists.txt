# Runs the real binary: what a user types, including bad input.
add_executable(cli_tests cli_test.cpp conventions_test.cpp knee_reference_test.cpp thread_count_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(cli_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(cli_tests PRIVATE KNEEWALK_BIN="$<TARGET_FILE:kneewalk>"
  KNEEWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(cli_tests kneewalk)
gtest_discover_tests(cli_tests PROPERTIES LABELS unit)

# Every JSON a command prints and every sidecar it writes, validated against docs/schemas/
# (Debian's python3-jsonschema); and the generated bash completion against every --help.
# Debian's interpreter, whose python3-jsonschema make deps installs (not a pyenv or venv first on PATH).
if(EXISTS /usr/bin/python3)
  set(KNEEWALK_TEST_PYTHON /usr/bin/python3)
else()
  find_package(Python3 COMPONENTS Interpreter)
  set(KNEEWALK_TEST_PYTHON ${Python3_EXECUTABLE})
endif()
if(KNEEWALK_TEST_PYTHON)
  add_test(NAME cli_output_schemas
    COMMAND ${KNEEWALK_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schemas_test.py $<TARGET_FILE:kneewalk>
            ${CMAKE_SOURCE_DIR}/docs/schemas)
  set_tests_properties(cli_output_schemas PROPERTIES LABELS unit)
  if(TARGET kneewalk_cli_docs)
    add_test(NAME cli_completion_covers_help
      COMMAND ${KNEEWALK_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.py $<TARGET_FILE:kneewalk>
              ${CMAKE_BINARY_DIR}/share/bash-completion/completions/kneewalk ${CMAKE_BINARY_DIR}/share/man/man1/kneewalk.1)
    set_tests_properties(cli_completion_covers_help PROPERTIES LABELS unit)
  endif()
endif()
