# Compute stage of the figure pipeline: specs -> datasets. Links the core only, so a change to
# a renderer never invalidates the data (the Makefile's data rules depend on this library).
file(GLOB KNEEWALK_FIGDATA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kneewalk_figdata STATIC ${KNEEWALK_FIGDATA_SOURCES})
target_link_libraries(kneewalk_figdata PUBLIC kneewalk_core tomlplusplus::tomlplusplus)
