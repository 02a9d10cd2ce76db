# Render stage of the figure pipeline: datasets -> figures/<id>.{png,pdf,svg}. Never simulates.
file(GLOB KNEEWALK_DRAW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kneewalk_draw STATIC ${KNEEWALK_DRAW_SOURCES})
kw_sees(kneewalk_draw draw plot spec io model geometry)
target_link_libraries(kneewalk_draw PUBLIC kneewalk_base PkgConfig::CAIRO
  PRIVATE kneewalk_plot kneewalk_spec kneewalk_io kneewalk_model)
# Its anonymous axis_label shares a name with another renderer's: kept out of the unity batches.
set_source_files_properties(sweep_render.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
