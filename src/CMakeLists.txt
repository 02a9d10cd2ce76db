# The kneewalk core: model (pure functions), sim (hybrid simulator), analysis (maps, sweeps),
# io (atomic file output, provenance).
file(GLOB KNEEWALK_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/study/*.cpp)
set(KNEEWALK_COMMIT_TEXT ${KNEEWALK_BUILD_COMMIT})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/io/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
add_library(kneewalk_core STATIC ${KNEEWALK_CORE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp ${CMAKE_CURRENT_SOURCE_DIR}/geometry/pose.hpp)
set_target_properties(kneewalk_core PROPERTIES LINKER_LANGUAGE CXX)
target_include_directories(kneewalk_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kneewalk_core PUBLIC Eigen3::Eigen Boost::headers Threads::Threads
  nlohmann_json::nlohmann_json)


add_subdirectory(figures)
