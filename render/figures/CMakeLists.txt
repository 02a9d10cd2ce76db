# Render stage of the figure pipeline: datasets -> figures/<id>.{png,pdf,svg}. Never simulates.
file(GLOB KNEEWALK_FIGRENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kneewalk_figrender STATIC ${KNEEWALK_FIGRENDER_SOURCES})
target_include_directories(kneewalk_figrender PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kneewalk_figrender PUBLIC kneewalk_plot kneewalk_figdata)
