include(GoogleTest)
# Tests sit above the layers: they include any layer, and link only the layers they test.
include_directories(${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/tests/support)
# Every suite, named: a missing directory is a configure error, not a silently dropped suite.
foreach(part model sim analysis cli plot draw video sweep basin telescopic report robustness extra docs package)
  add_subdirectory(${part})
endforeach()

# The layers' include roots let each library see only the layers below it (cmake/layers.cmake).
add_test(NAME layer_directions
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.sh ${CMAKE_CXX_COMPILER} ${CMAKE_BINARY_DIR})
set_tests_properties(layer_directions PROPERTIES LABELS unit)

# `kneewalk` (the physics commands) loads no drawing library: a script calling it a thousand
# times waits for physics, not for the dynamic linker. kneewalk-draw has them all.
add_test(NAME physics_binary_links_no_drawing_stack
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_binaries.sh $<TARGET_FILE:kneewalk> $<TARGET_FILE:kneewalk-draw>)
set_tests_properties(physics_binary_links_no_drawing_stack PROPERTIES LABELS unit)
