# The C++ package: `cmake --install build --prefix P [--component dev]` installs
#   P/include/kneewalk/<layer>/*.hpp        each layer's headers, included as "sim/walker.hpp"
#   P/lib/libkneewalk_<layer>.a             the layers' static libraries
#   P/lib/cmake/kneewalk/                   kneewalkConfig.cmake, its version file, the targets
# so that `find_package(kneewalk)` gives the namespaced targets kneewalk::<layer> (model, sim,
# analysis, io, spec, study, compute, report; plot, video, draw when the renderers are
# built), the umbrellas kneewalk::kneewalk (every compute layer) and kneewalk::render, and
# include/kneewalk on each target's include path (docs/cpp.md).
#
# The layers are static and link each other PRIVATE: an installed archive still needs the archives
# below it, which the export names as $<LINK_ONLY:kneewalk::...>, so every layer is exported. The
# include roots of the build (build/include-roots, links into the source tree) stay private; the
# installed targets carry only the installed include directory.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(KNEEWALK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/kneewalk CACHE STRING
  "where `cmake --install` puts kneewalkConfig.cmake, relative to the prefix")
set(KNEEWALK_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/kneewalk)

# The compute layers (src/) and the umbrella over them.
set(KW_PACKAGE_LAYERS geometry model sim analysis io spec study compute report)
add_library(kneewalk_all INTERFACE)
target_link_libraries(kneewalk_all INTERFACE kneewalk_model kneewalk_sim kneewalk_analysis kneewalk_io
  kneewalk_spec kneewalk_study kneewalk_compute kneewalk_report)
set_target_properties(kneewalk_base PROPERTIES EXPORT_NAME base)
set_target_properties(kneewalk_all PROPERTIES EXPORT_NAME kneewalk)
set(KW_PACKAGE_TARGETS kneewalk_base kneewalk_all)
foreach(layer ${KW_PACKAGE_LAYERS})
  set_target_properties(kneewalk_${layer} PROPERTIES EXPORT_NAME ${layer})
  list(APPEND KW_PACKAGE_TARGETS kneewalk_${layer})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/${KW_LAYER_${layer}}/ DESTINATION ${KNEEWALK_INSTALL_INCLUDEDIR}/${layer}
    COMPONENT dev FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(TARGETS ${KW_PACKAGE_TARGETS} EXPORT kneewalkTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  INCLUDES DESTINATION ${KNEEWALK_INSTALL_INCLUDEDIR})
install(EXPORT kneewalkTargets NAMESPACE kneewalk:: DESTINATION ${KNEEWALK_INSTALL_CMAKEDIR} COMPONENT dev)

# The renderers, in an export set of their own: kneewalkConfig.cmake loads it when it is there
# (find_package(kneewalk COMPONENTS render) requires it) after recreating the pkg-config targets.
if(KNEEWALK_BUILD_RENDER)
  set(KW_RENDER_LAYERS plot video draw)
  add_library(kneewalk_render_all INTERFACE)
  target_link_libraries(kneewalk_render_all INTERFACE kneewalk_plot kneewalk_video kneewalk_draw)
  set_target_properties(kneewalk_render_all PROPERTIES EXPORT_NAME render)
  set(KW_RENDER_TARGETS kneewalk_render_all)
  foreach(layer ${KW_RENDER_LAYERS})
    set_target_properties(kneewalk_${layer} PROPERTIES EXPORT_NAME ${layer})
    list(APPEND KW_RENDER_TARGETS kneewalk_${layer})
    get_filename_component(dir ${KW_LAYER_${layer}} NAME)  # render/draw -> figures/
    install(DIRECTORY ${CMAKE_SOURCE_DIR}/${KW_LAYER_${layer}}/ DESTINATION ${KNEEWALK_INSTALL_INCLUDEDIR}/${dir}
      COMPONENT dev FILES_MATCHING PATTERN "*.hpp")
  endforeach()
  install(TARGETS ${KW_RENDER_TARGETS} EXPORT kneewalkRenderTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
    INCLUDES DESTINATION ${KNEEWALK_INSTALL_INCLUDEDIR})
  install(EXPORT kneewalkRenderTargets NAMESPACE kneewalk:: DESTINATION ${KNEEWALK_INSTALL_CMAKEDIR} COMPONENT dev)
endif()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/kneewalkConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/kneewalkConfig.cmake INSTALL_DESTINATION ${KNEEWALK_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/kneewalkConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/kneewalkConfig.cmake ${CMAKE_BINARY_DIR}/cmake/kneewalkConfigVersion.cmake
  DESTINATION ${KNEEWALK_INSTALL_CMAKEDIR} COMPONENT dev)
