# The figure registry: above both halves of the figure pipeline, beside the command line.
add_library(kneewalk_pipeline STATIC figure_registry.cpp)
target_include_directories(kneewalk_pipeline PUBLIC ${KW_ALL_INCLUDES} ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(kneewalk_pipeline PUBLIC kneewalk_figures kneewalk_figrender kneewalk_base
  tomlplusplus::tomlplusplus PkgConfig::CAIRO)
