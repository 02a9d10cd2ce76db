cmake_minimum_required(VERSION 3.20)
project(kneewalk VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# Warnings as errors, for CI (the Makefile turns it on where CI is set). Every target of this tree
# is the project's own: the dependencies are system packages, their headers included as system
# headers, so -Werror reaches only our code.
option(KNEEWALK_WERROR "treat compiler warnings as errors" OFF)
if(KNEEWALK_WERROR)
  add_compile_options(-Werror)
endif()
# `make sanitize`: AddressSanitizer + UndefinedBehaviorSanitizer; any undefined behaviour fails.
option(KNEEWALK_SANITIZE "build with ASan + UBSan" OFF)
if(KNEEWALK_SANITIZE)
  set(KNEEWALK_SAN_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${KNEEWALK_SAN_FLAGS})
  add_link_options(${KNEEWALK_SAN_FLAGS})
  # Line tables only: enough for the sanitizers' stack traces, and far cheaper to compile.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1")
endif()
# ccache, where it is installed, for incremental work (CCACHE_DISABLE=1 turns it off for one
# command); CI builds from scratch.
option(KNEEWALK_CCACHE "compile through ccache when it is installed (never under CI)" ON)
if(KNEEWALK_CCACHE AND NOT DEFINED ENV{CI} AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(KNEEWALK_CCACHE_PROGRAM ccache)
  if(KNEEWALK_CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${KNEEWALK_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${KNEEWALK_CCACHE_PROGRAM})
  endif()
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Unity builds: each target's files compiled in batches of eight, so the headers every file of a
# layer includes (Eigen, the walker, the study configs, CLI11, GoogleTest) are parsed, and their
# inline functions compiled, once a batch instead of once a file. Files whose anonymous helpers
# share a name with a neighbour's, and the kneed step's three instantiations (kept apart so that
# they compile side by side), are marked SKIP_UNITY_BUILD_INCLUSION where they are listed.
option(KNEEWALK_UNITY_BUILD "compile each target's files in batches (unity build)" ON)
set(CMAKE_UNITY_BUILD ${KNEEWALK_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
# A test fixture in a file's anonymous namespace reads, once the file is included into a batch,
# as if declared in a header.
if(KNEEWALK_UNITY_BUILD)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-subobject-linkage>)
endif()

# What to build. Everything is on by default; the library alone (all six OFF) needs only Eigen,
# Boost, nlohmann-json, toml++ and NLopt (docs/cpp.md), and with the command line CLI11 too. The
# command line's drawing half (`kneewalk-draw`: figure-render, video) comes with the renderers,
# its MPI drivers with MPI. The test suites drive all of them; the benchmarks use the tests'
# demo figure.
include(CMakeDependentOption)
option(KNEEWALK_BUILD_RENDER "build the renderers (Cairo/Pango figures, libav/OSMesa videos)" ON)
option(KNEEWALK_BUILD_MPI "build the MPI drivers (Open MPI)" ON)
option(KNEEWALK_BUILD_PYTHON "build the Python module (pybind11)" ON)
option(KNEEWALK_BUILD_CLI "build the command line (kneewalk; kneewalk-draw with the renderers; CLI11)" ON)
cmake_dependent_option(KNEEWALK_BUILD_TESTS "build the test suites (GoogleTest)" ON
  "KNEEWALK_BUILD_CLI;KNEEWALK_BUILD_RENDER;KNEEWALK_BUILD_MPI" OFF)
cmake_dependent_option(KNEEWALK_BUILD_BENCH "build the benchmarks (Google Benchmark)" ON "KNEEWALK_BUILD_TESTS" OFF)

# Every dependency is a Debian package (see scripts/deps.sh); nothing is downloaded.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(NLopt REQUIRED)  # the gait optimisation (analysis/optimize)
if(KNEEWALK_BUILD_CLI)
  find_package(CLI11 REQUIRED)
endif()
if(KNEEWALK_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(KNEEWALK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
if(KNEEWALK_BUILD_RENDER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo pangocairo)
  pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()
message(STATUS "kneewalk: library; renderers ${KNEEWALK_BUILD_RENDER}, MPI ${KNEEWALK_BUILD_MPI}, "
  "Python ${KNEEWALK_BUILD_PYTHON}, command line ${KNEEWALK_BUILD_CLI}, tests ${KNEEWALK_BUILD_TESTS}, "
  "benchmarks ${KNEEWALK_BUILD_BENCH}")

# Provenance compiled into every output: the commit the binaries were built from. A fixed
# -DKNEEWALK_COMMIT=... pins it, so two builds can be compared byte for byte (the refactor check).
set(KNEEWALK_COMMIT "" CACHE STRING "commit recorded in provenance (empty: git describe)")
set(KNEEWALK_BUILD_COMMIT ${KNEEWALK_COMMIT})
if(NOT KNEEWALK_BUILD_COMMIT)
  execute_process(COMMAND git describe --always --dirty --abbrev=12
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE KNEEWALK_BUILD_COMMIT
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(NOT KNEEWALK_BUILD_COMMIT)
  set(KNEEWALK_BUILD_COMMIT unknown)
endif()

enable_testing()
include(cmake/layers.cmake)
add_subdirectory(src)
if(KNEEWALK_BUILD_RENDER)
  add_subdirectory(render)
endif()
if(KNEEWALK_BUILD_CLI)
  add_subdirectory(app/pipeline)
  add_subdirectory(app/cli)
endif()
if(KNEEWALK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(KNEEWALK_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(KNEEWALK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The C++ package: `cmake --install build --prefix P` (headers, libraries, kneewalkConfig.cmake).
include(cmake/package.cmake)
