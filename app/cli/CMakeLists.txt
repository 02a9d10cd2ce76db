# The command-line front end, the top floor: it sees and links every layer.
file(GLOB KNEEWALK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(kneewalk ${KNEEWALK_CLI_SOURCES})
set_target_properties(kneewalk PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_include_directories(kneewalk PRIVATE ${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(kneewalk PRIVATE kneewalk_pipeline kneewalk_figures kneewalk_report kneewalk_figrender kneewalk_video
  kneewalk_plot kneewalk_study kneewalk_spec kneewalk_analysis kneewalk_sim kneewalk_model kneewalk_io
  kneewalk_base CLI11::CLI11 tomlplusplus::tomlplusplus)

# The MPI basin driver (only when MPI is found).
add_subdirectory(mpi)
