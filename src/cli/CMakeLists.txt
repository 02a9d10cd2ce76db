# The command-line front end; links whichever renderer libraries exist.
file(GLOB KNEEWALK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(kneewalk ${KNEEWALK_CLI_SOURCES})
target_link_libraries(kneewalk PRIVATE kneewalk_core kneewalk_figdata kneewalk_figrender CLI11::CLI11
  nlohmann_json::nlohmann_json)
foreach(lib kneewalk_video)
  if(TARGET ${lib})
    target_link_libraries(kneewalk PRIVATE ${lib})
  endif()
endforeach()

# The MPI basin driver (only when MPI is found).
add_subdirectory(mpi)
