#pragma once
// Reads videos back: what a container claims and what its frames hold. Used by the tests and
// handy to check a rendered file without external tools.
#include <cstdint>
#include <string>
#include <vector>

namespace kneewalk::video {

struct VideoInfo {
  std::string codec;         // decoder name, e.g. "h264"
  std::string pixel_format;  // e.g. "yuv420p"
  int width = 0;
  int height = 0;
  int frames = 0;           // counted by decoding every frame, not taken from the header
  double duration_s = 0.0;  // as the container states it
  double avg_fps = 0.0;     // the stream's average frame rate
};

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // rows top to bottom, 3 bytes a pixel, no padding
};

// Both throw std::runtime_error naming the file when it cannot be opened or decoded;
// decode_frame_rgb throws std::out_of_range past the last frame (index counts from 0).
VideoInfo probe(const std::string& path);
RgbImage decode_frame_rgb(const std::string& path, int index);

// Writes an RgbImage as PNG (via Cairo); throws std::invalid_argument for an empty or
// inconsistent image and std::runtime_error when the file cannot be written.
void write_png(const std::string& path, const RgbImage& image);

}  // namespace kneewalk::video
