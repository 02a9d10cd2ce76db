# Each renderer family owns a subdirectory with its own library target.
foreach(part plot figures video)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
