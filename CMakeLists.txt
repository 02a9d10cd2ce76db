cmake_minimum_required(VERSION 3.20)
project(kneewalk VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every dependency is a Debian package (see scripts/deps.sh); nothing is downloaded.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo pangocairo)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Provenance compiled into every output: the commit the binaries were built from.
execute_process(COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE KNEEWALK_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT KNEEWALK_COMMIT)
  set(KNEEWALK_COMMIT unknown)
endif()

enable_testing()
add_subdirectory(src)
add_subdirectory(render)
if(EXISTS ${CMAKE_SOURCE_DIR}/src/cli/main.cpp)
  add_subdirectory(src/cli)
endif()
add_subdirectory(tests)
add_subdirectory(bench)
