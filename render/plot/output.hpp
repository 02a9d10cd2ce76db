#pragma once
// Writing figure bytes: the post-processing that makes Cairo's PDF/SVG/PNG streams
// reproducible and self-describing. Files are written by io/atomic_file.
#include <cairo.h>

#include <filesystem>
#include <string>
#include <string_view>

#include "plot/png_meta.hpp"

namespace kneewalk::plot {

namespace detail {

// cairo_write_func_t appending to the std::string passed as closure.
cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length);

// PNG bytes of an image surface; throws std::runtime_error on Cairo errors.
std::string encode_png(cairo_surface_t* surface);

// Cairo names SVG images and surfaces after process-wide counters, so the same
// figure drawn twice gets different ids; this renumbers them by first
// appearance. It also marks images for nearest-neighbour scaling, which
// Cairo's SVG writer does not express (raster maps must not be smoothed).
std::string svg_normalize(std::string_view svg);

// A <metadata> element holding `meta`, right after the <svg ...> opening tag.
std::string svg_add_metadata(std::string_view svg, const Metadata& meta);

}  // namespace detail
}  // namespace kneewalk::plot
