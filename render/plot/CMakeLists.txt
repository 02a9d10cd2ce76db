# kneewalk_plot: journal figures (PNG, PDF, SVG) from one Cairo/Pango drawing code.
# pangoft2 + fontconfig are needed beyond pangocairo to give Pango a private font
# configuration that holds only DejaVu, so no machine's fonts leak into the output.
pkg_check_modules(PLOT_FONTS REQUIRED IMPORTED_TARGET pangoft2 fontconfig)

set(KNEEWALK_PLOT_FONT_DIR /usr/share/fonts/truetype/dejavu CACHE PATH
  "Directory holding the DejaVu fonts (Debian fonts-dejavu-core) used for every figure")

add_library(kneewalk_plot STATIC
  axes.cpp
  axes_artists.cpp
  axes_labels.cpp
  axes_legend.cpp
  axes_ticks.cpp
  figure.cpp
  image_compare.cpp
  output.cpp
  png_meta.cpp
  stick.cpp
  style.cpp
  text.cpp
  ticks.cpp)
kw_sees(kneewalk_plot plot geometry io)
target_link_libraries(kneewalk_plot
  PUBLIC PkgConfig::CAIRO kneewalk_base
  PRIVATE kneewalk_io PkgConfig::PLOT_FONTS)
target_compile_definitions(kneewalk_plot PRIVATE
  KNEEWALK_PLOT_FONT_DIR="${KNEEWALK_PLOT_FONT_DIR}")
