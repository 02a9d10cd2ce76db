# The library's layers (see cmake/layers.cmake for the directions). Header-only third-party
# libraries every layer may use travel with kneewalk_base.
add_library(kneewalk_base INTERFACE)
target_link_libraries(kneewalk_base INTERFACE Eigen3::Eigen Boost::headers Threads::Threads
  nlohmann_json::nlohmann_json)

set(KNEEWALK_COMMIT_TEXT ${KNEEWALK_BUILD_COMMIT})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/io/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)

kw_layer(geometry)
kw_layer(model    SEES geometry                              LINKS kneewalk_base)
kw_layer(sim      SEES geometry model                        LINKS kneewalk_base)
kw_layer(analysis SEES geometry model sim                    LINKS kneewalk_base)
# NLopt is the optimiser's implementation detail: no header of ours includes it.
target_link_libraries(kneewalk_analysis PRIVATE NLopt::nlopt)
kw_layer(io       SEES geometry                              LINKS kneewalk_base
                  SOURCES ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
kw_layer(spec     SEES geometry model io                     LINKS kneewalk_base tomlplusplus::tomlplusplus)
kw_layer(study    SEES geometry model sim analysis io spec   LINKS kneewalk_base)
# The compute stage of the figure pipeline: specs -> datasets. The Makefile's data rules depend
# on this library and the layers below it only, so a renderer's or the report's change never
# recomputes a dataset.
kw_layer(compute  SEES geometry model sim analysis io spec study LINKS kneewalk_base)
# The report (HTML/CSS) and the claims check: reads specs, claims and datasets.
kw_layer(report   SEES geometry model io spec               LINKS kneewalk_base tomlplusplus::tomlplusplus)

# Position-independent, so that the Python module and a user's shared library can link them.
set_target_properties(kneewalk_model kneewalk_sim kneewalk_analysis kneewalk_io kneewalk_spec kneewalk_study
  kneewalk_compute PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The kneed step's value and variational instantiations compile side by side, not in one batch.
set_source_files_properties(sim/kneed_system_value.cpp sim/kneed_system_section.cpp sim/kneed_system_params.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
