# kneewalk-mpi-basin: the basin of attraction over MPI ranks; kneewalk-mpi-mfpt below (Open MPI is a dependency:
# Debian: openmpi-bin libopenmpi-dev, see scripts/deps.sh).
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(kneewalk-mpi-basin mpi_basin.cpp)
set_target_properties(kneewalk-mpi-basin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_include_directories(kneewalk-mpi-basin PRIVATE ${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(kneewalk-mpi-basin PRIVATE kneewalk_cli_options kneewalk_study kneewalk_analysis kneewalk_sim kneewalk_model
  kneewalk_io kneewalk_base MPI::MPI_CXX CLI11::CLI11)


# kneewalk-mpi-mfpt: the mean first-passage time over MPI ranks.
add_executable(kneewalk-mpi-mfpt mpi_mfpt.cpp)
set_target_properties(kneewalk-mpi-mfpt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_include_directories(kneewalk-mpi-mfpt PRIVATE ${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(kneewalk-mpi-mfpt PRIVATE kneewalk_cli_options kneewalk_compute kneewalk_study kneewalk_analysis kneewalk_sim kneewalk_model
  kneewalk_io kneewalk_base MPI::MPI_CXX CLI11::CLI11)
