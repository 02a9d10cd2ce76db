# Headless MP4 walking animations: Cairo (2-D) and OSMesa (3-D) frames encoded with libav, drawn
# from animation datasets. kneewalk_plot: the one Pango font set-up (plot/text.hpp).
add_library(kneewalk_video STATIC
  camera.cpp encoder.cpp probe.cpp track.cpp frame_renderer.cpp frame2d.cpp frame3d.cpp walk_video.cpp
  yuv.cpp)
kw_sees(kneewalk_video video plot geometry io)
target_link_libraries(kneewalk_video
  PUBLIC kneewalk_base
  PRIVATE kneewalk_plot kneewalk_io PkgConfig::LIBAV PkgConfig::OSMESA PkgConfig::CAIRO Threads::Threads)
# Their anonymous constants (the colours, kWho) share names with other files': kept out of
# the unity batches.
set_source_files_properties(probe.cpp frame3d.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
