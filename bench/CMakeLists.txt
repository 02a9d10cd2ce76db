include_directories(${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/tests/support)
foreach(part core plot video sweep basin)
  add_subdirectory(${part})
endforeach()
