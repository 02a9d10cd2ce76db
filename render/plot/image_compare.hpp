#pragma once
// Pixel comparison of two PNG files, for golden-image tests.
#include <string>

namespace kneewalk::plot {

struct ImageDiff {
  bool same_size = false;
  // Share of pixels where some channel (R, G, B or A) differs by more than the
  // threshold; 1 when the sizes differ.
  double differing_fraction = 1.0;
  // Mean absolute difference over all channels of all pixels, 0-255 scale; 255 when the sizes differ.
  double mean_abs_diff = 255.0;
  int width = 0;  // of image a
  int height = 0;
  int width_b = 0;
  int height_b = 0;
  long differing_pixels = 0;
};

// Compares PNG files a and b channel by channel (premultiplied RGBA, so fully
// transparent pixels compare equal whatever their colour). When diff_out is
// not empty and the sizes match, writes there a PNG of a, faded to light grey,
// with the differing pixels in red. Throws std::runtime_error naming the file
// when a or b cannot be read as PNG, or the diff image cannot be written.
ImageDiff compare_png(const std::string& a, const std::string& b, int channel_threshold = 16,
                      const std::string& diff_out = "");

}  // namespace kneewalk::plot
