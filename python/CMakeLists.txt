# The `kneewalk` Python module (pybind11): the library's own functions, called as the CLI calls
# them, so every number is the CLI's. Built with the project (`make python`), importable from
# build/python, installed with `cmake --install build --prefix P --component python`.

# Debian's interpreter by default, not whichever python3 is first on PATH (pyenv, venv): the
# module's ABI and the NumPy it imports must be python3-numpy's. Override with -DPython_EXECUTABLE.
if(EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "interpreter the Python module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

file(GLOB KNEEWALK_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO or stripping, the project's own flags; hidden visibility as pybind11 advises.
pybind11_add_module(kneewalk_python NO_EXTRAS ${KNEEWALK_PY_SOURCES})
set_target_properties(kneewalk_python PROPERTIES OUTPUT_NAME kneewalk CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(kneewalk_python PRIVATE ${KW_ALL_INCLUDES})
target_link_libraries(kneewalk_python PRIVATE kneewalk_compute kneewalk_base)
# GCC 12 false positive inside pybind11's Eigen caster (a fixed-size vector built as Type(3, 1)).
target_compile_options(kneewalk_python PRIVATE -Wno-maybe-uninitialized)
# figure() and video(): the figure pipeline's stages (app/pipeline, with the spec lookup of
# app/cli) and the renderers, when the build has them; without, both raise (python/src/render.cpp).
if(KNEEWALK_BUILD_RENDER AND KNEEWALK_BUILD_CLI)
  target_compile_definitions(kneewalk_python PRIVATE KNEEWALK_PY_RENDER)
  target_include_directories(kneewalk_python PRIVATE ${CMAKE_SOURCE_DIR}/app)
  target_link_libraries(kneewalk_python PRIVATE kneewalk_pipeline kneewalk_cli_options kneewalk_video)
  # Linked into a shared module: position-independent, as the compute layers already are.
  set_target_properties(kneewalk_pipeline kneewalk_pipeline_data kneewalk_pipeline_render kneewalk_cli_options
    kneewalk_draw kneewalk_plot kneewalk_video PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# The installed form is the package the wheel holds (setup.py): site-packages/kneewalk/ with
# __init__.py re-exporting the module, its stubs (__init__.pyi) and py.typed.
set(KNEEWALK_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages
  CACHE STRING "where `cmake --install` puts the package, relative to the prefix")
install(TARGETS kneewalk_python LIBRARY DESTINATION ${KNEEWALK_PYTHON_INSTALL_DIR}/kneewalk COMPONENT python)
install(FILES kneewalk/__init__.py kneewalk/__init__.pyi kneewalk/py.typed
  DESTINATION ${KNEEWALK_PYTHON_INSTALL_DIR}/kneewalk COMPONENT python)

if(NOT KNEEWALK_BUILD_TESTS)
  return()
endif()
# pytest against the build tree and the CLI beside it. Not labelled `unit`: the sanitizer build
# runs those, and an ASan-instrumented module cannot be loaded into an uninstrumented python3.
add_test(NAME python_tests
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python_tests PROPERTIES LABELS python
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};KNEEWALK_CLI=$<TARGET_FILE:kneewalk>")

# examples/python/fig13.py against the dataset `make figures` wrote (`make test` computes the figures
# before CTest runs); without the dataset it exits 77, which CTest reports as skipped.
add_test(NAME python_example_fig13
  COMMAND ${Python_EXECUTABLE} examples/python/fig13.py --no-plot --data figures/data/fig13.csv
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(python_example_fig13 PROPERTIES LABELS python SKIP_RETURN_CODE 77
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}")

# examples/python, as a user runs them: each must finish (their own asserts hold), writing what
# it writes into the build tree.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/examples)
foreach(example fixed_point own_knee_table optimize plot_gait)
  add_test(NAME python_example_${example}
    COMMAND ${Python_EXECUTABLE} ${CMAKE_SOURCE_DIR}/examples/python/${example}.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/examples)
  set_tests_properties(python_example_${example} PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}")
endforeach()

# The package pip installs, into a fresh venv from a staging copy of its sources, with this
# module (nothing compiles again); imported from elsewhere, its fixed point is the CLI's.
add_test(NAME package_python
  COMMAND ${CMAKE_SOURCE_DIR}/tests/package/check_python_package.sh ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:kneewalk_python> $<TARGET_FILE:kneewalk> ${CMAKE_CURRENT_BINARY_DIR}/package ${Python_EXECUTABLE})
set_tests_properties(package_python PROPERTIES LABELS package TIMEOUT 300)
