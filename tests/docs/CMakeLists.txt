# The documentation: its links resolve, the repository names nothing outside itself, and the
# command-line reference is the binaries' own --help (python3 standard library, bash). And the
# sources keep their layout (.clang-format).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_links
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py --root ${CMAKE_SOURCE_DIR})
add_test(NAME repo_self_contained
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.py --root ${CMAKE_SOURCE_DIR})
# figure-render and video print their help from kneewalk-draw: skipped where it is not built.
add_test(NAME cli_doc_current
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_doc.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:kneewalk>)
add_test(NAME sources_formatted COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_links repo_self_contained cli_doc_current sources_formatted PROPERTIES LABELS unit)
set_tests_properties(cli_doc_current sources_formatted PROPERTIES SKIP_RETURN_CODE 77)
