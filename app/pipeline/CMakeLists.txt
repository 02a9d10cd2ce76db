# The figure registry, one table (figure_table.hpp) in halves: the compute stages (linked by
# `kneewalk`, which must not load the drawing stack) and the render stages (`kneewalk-draw`);
# the whole pairs them for the tests.
add_library(kneewalk_pipeline_data STATIC data_stages.cpp)
target_include_directories(kneewalk_pipeline_data PUBLIC ${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(kneewalk_pipeline_data PUBLIC kneewalk_compute kneewalk_base tomlplusplus::tomlplusplus)

if(NOT KNEEWALK_BUILD_RENDER)
  return()
endif()
add_library(kneewalk_pipeline_render STATIC render_stages.cpp)
target_include_directories(kneewalk_pipeline_render PUBLIC ${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(kneewalk_pipeline_render PUBLIC kneewalk_draw kneewalk_base tomlplusplus::tomlplusplus PkgConfig::CAIRO)

add_library(kneewalk_pipeline STATIC figure_registry.cpp)
target_include_directories(kneewalk_pipeline PUBLIC ${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(kneewalk_pipeline PUBLIC kneewalk_pipeline_data kneewalk_pipeline_render)
