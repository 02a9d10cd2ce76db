# The command-line front end, in two binaries. `kneewalk` runs the physics commands and links no
# drawing library (a process starts in milliseconds); it hands figure-render and video to
# `kneewalk-draw`, which links Cairo, OSMesa and libav. Both sit in build/bin.
set(KNEEWALK_DRAW_SOURCES draw_main.cpp figure_render_cmd.cpp video_cmd.cpp)
# The option adapters every front end shares (both binaries and the MPI drivers), compiled once.
set(KNEEWALK_SHARED_SOURCES options.cpp run_app.cpp figure_spec.cpp paths.cpp basin_options.cpp mfpt_options.cpp)
file(GLOB KNEEWALK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(TRANSFORM KNEEWALK_DRAW_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE KNEEWALK_DRAW_PATHS)
list(TRANSFORM KNEEWALK_SHARED_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE KNEEWALK_SHARED_PATHS)
list(REMOVE_ITEM KNEEWALK_CLI_SOURCES ${KNEEWALK_DRAW_PATHS} ${KNEEWALK_SHARED_PATHS})

add_library(kneewalk_cli_options STATIC ${KNEEWALK_SHARED_SOURCES})
target_include_directories(kneewalk_cli_options PRIVATE ${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(kneewalk_cli_options PUBLIC kneewalk_study kneewalk_spec kneewalk_analysis kneewalk_sim
  kneewalk_model kneewalk_io kneewalk_base CLI11::CLI11 tomlplusplus::tomlplusplus)

add_executable(kneewalk ${KNEEWALK_CLI_SOURCES})
target_include_directories(kneewalk PRIVATE ${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(kneewalk PRIVATE kneewalk_cli_options kneewalk_pipeline_data kneewalk_compute kneewalk_report kneewalk_study
  kneewalk_spec kneewalk_analysis kneewalk_sim kneewalk_model kneewalk_io kneewalk_base CLI11::CLI11
  tomlplusplus::tomlplusplus)

set(KNEEWALK_CLI_BINARIES kneewalk)
if(KNEEWALK_BUILD_RENDER)
  add_executable(kneewalk-draw ${KNEEWALK_DRAW_SOURCES})
  target_include_directories(kneewalk-draw PRIVATE ${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/app)
  target_link_libraries(kneewalk-draw PRIVATE kneewalk_cli_options kneewalk_pipeline_render kneewalk_draw kneewalk_video kneewalk_plot
    kneewalk_compute kneewalk_study kneewalk_spec kneewalk_analysis kneewalk_sim kneewalk_model kneewalk_io kneewalk_base CLI11::CLI11
    tomlplusplus::tomlplusplus)
  # `kneewalk video` and `figure-render` need their other half built.
  add_dependencies(kneewalk kneewalk-draw)
  list(APPEND KNEEWALK_CLI_BINARIES kneewalk-draw)
else()
  # Without the renderers `kneewalk` says so instead of failing to start its drawing half.
  target_compile_definitions(kneewalk PRIVATE KNEEWALK_NO_DRAW)
endif()
set_target_properties(${KNEEWALK_CLI_BINARIES} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The MPI drivers.
if(KNEEWALK_BUILD_MPI)
  add_subdirectory(mpi)
endif()

# The command line's own documentation, generated from its --help text on every build: the man
# page kneewalk(1) (help2man) and the bash completion, both installed.
find_package(Python3 COMPONENTS Interpreter)
find_program(KNEEWALK_HELP2MAN help2man)
if(Python3_Interpreter_FOUND AND KNEEWALK_HELP2MAN)
  set(KNEEWALK_MAN ${CMAKE_BINARY_DIR}/share/man/man1/kneewalk.1)
  set(KNEEWALK_COMPLETION ${CMAKE_BINARY_DIR}/share/bash-completion/completions/kneewalk)
  add_custom_command(OUTPUT ${KNEEWALK_MAN} ${KNEEWALK_COMPLETION}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/cli_docs.py $<TARGET_FILE:kneewalk>
            --man ${KNEEWALK_MAN} --completion ${KNEEWALK_COMPLETION} --help2man ${KNEEWALK_HELP2MAN}
    DEPENDS ${KNEEWALK_CLI_BINARIES} ${CMAKE_SOURCE_DIR}/scripts/cli_docs.py
    COMMENT "kneewalk.1 and bash completion from --help")
  add_custom_target(kneewalk_cli_docs ALL DEPENDS ${KNEEWALK_MAN} ${KNEEWALK_COMPLETION})
  install(FILES ${KNEEWALK_MAN} DESTINATION share/man/man1 COMPONENT cli)
  install(FILES ${KNEEWALK_COMPLETION} DESTINATION share/bash-completion/completions COMPONENT cli)
else()
  message(STATUS "help2man or python3 not found: no kneewalk.1 or bash completion (make deps installs them)")
endif()

# Installed, the commands find the project's specs and claims in <prefix>/share/kneewalk/paper
# (cli/paths.hpp), and the JSON schemas of their outputs beside them.
install(TARGETS ${KNEEWALK_CLI_BINARIES} RUNTIME DESTINATION bin COMPONENT cli)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/paper DESTINATION share/kneewalk COMPONENT cli)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/schemas DESTINATION share/kneewalk COMPONENT cli)


# Its anonymous MergeArgs and run_merge share names with basin_cmd.cpp's: kept out of the unity
# batches.
set_source_files_properties(terrain_cmd.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
