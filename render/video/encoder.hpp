#pragma once
// H.264/MP4 encoder fed one RGBA (or BGRA) frame at a time, so videos are encoded while they
// are rendered. The file appears under its final name only after finish(): until then it is
// written to a temporary file next to it, which is removed on any error or if the encoder is
// destroyed unfinished, so a failure never leaves a truncated video under the final name.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "io/atomic_file.hpp"
#include "yuv.hpp"

namespace kneewalk::video {

struct EncoderOptions {
  PixelOrder input = PixelOrder::RGBA;
  // RGB -> YUV 4:2:0: kneewalk's integer conversion (yuv.hpp) or libswscale's bit-exact one,
  // which cost ~15% of the frame time at 1280x720 and stays as the reference it is tested against.
  enum class Converter { Native, Swscale } converter = Converter::Native;
  // x264 constant rate factor: 0 lossless ... 51 worst; 23: ~40 dB PSNR against the rendered frames.
  int crf = 23;
  // x264 speed/size trade-off: "superfast" with tune "zerolatency" (no B-frames, no lookahead)
  // spends about half the CPU time per frame of "veryfast", for a higher PSNR on the 2-D walk
  // (40.7 vs 40.0 dB) at 1.5x the bit rate; "ultrafast" was no faster here and needs 2-3x the
  // bits. bench/video prints each (BM_Video rows "before", "after" and the alternatives).
  std::string preset = "superfast";
  std::string tune = "zerolatency";  // x264 tune; empty: none
  // A fixed thread count keeps the bytes identical across machines (x264 output depends on it).
  int threads = 1;
};

// Limits enforced by the constructor; yuv420p halves chroma, hence even sizes.
inline constexpr int kMaxVideoSize = 8192;
inline constexpr double kMaxVideoFps = 240.0;

class VideoEncoder {
 public:
  // Throws std::invalid_argument naming the bad parameter (size, fps, options, path) or
  // std::runtime_error when libav cannot set the encoder up.
  VideoEncoder(const std::string& path, int width, int height, double fps, const EncoderOptions& options = {});
  ~VideoEncoder();  // unfinished: discards the temporary file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame of width x height pixels, rows `stride` bytes apart (stride >= 4 * width).
  void push_frame(const std::uint8_t* pixels, std::ptrdiff_t stride);
  // Flushes the encoder, writes the index (moov at the front), renames onto the final path.
  void finish();
  // The same, but the finished file joins `set` (last so far) instead of being renamed: it
  // appears with its companions when the caller commits the set.
  void finish(io::FileSet& set);

  int frames() const;                    // frames pushed so far
  const std::string& path() const;       // final path
  const std::string& temp_path() const;  // where the file grows until finish()
  const std::string& codec() const;      // encoder in use, e.g. "libx264"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kneewalk::video
