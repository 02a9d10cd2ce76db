#pragma once
// H.264/MP4 encoder fed one RGBA (or BGRA) frame at a time, so videos are encoded while they
// are rendered. The file appears under its final name only after finish(): until then it is
// written to a temporary file next to it, which is removed on any error or if the encoder is
// destroyed unfinished, so a failure never leaves a truncated video under the final name.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace kneewalk::video {

enum class PixelOrder { RGBA, BGRA };  // byte order of one 4-byte input pixel

struct EncoderOptions {
  PixelOrder input = PixelOrder::RGBA;
  int crf = 23;  // x264 constant rate factor: 0 lossless ... 51 worst; 23: ~40 dB PSNR here
  // x264 speed/size trade-off. On a 1280x720 walk, "medium" made a 4% smaller file (0.7 dB
  // better) but encoded 1.7x slower; the frames are flat-shaded drawings that code easily.
  std::string preset = "veryfast";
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
  VideoEncoder(const std::string& path, int width, int height, double fps,
               const EncoderOptions& options = {});
  ~VideoEncoder();  // unfinished: discards the temporary file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame of width x height pixels, rows `stride` bytes apart (stride >= 4 * width).
  void push_frame(const std::uint8_t* pixels, std::ptrdiff_t stride);
  // Flushes the encoder, writes the index (moov at the front), renames onto the final path.
  void finish();

  int frames() const;                    // frames pushed so far
  const std::string& path() const;       // final path
  const std::string& temp_path() const;  // where the file grows until finish()
  const std::string& codec() const;      // encoder in use, e.g. "libx264"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kneewalk::video
