#pragma once
// A renderer draws sample i of the sequence it was built with into an RGBA buffer.
#include <cstddef>
#include <cstdint>

namespace kneewalk::video {

class FrameRenderer {
 public:
  virtual ~FrameRenderer() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual std::size_t size() const = 0;  // number of samples, i.e. renderable frames
  // out_rgba holds height rows of width pixels (R, G, B, A bytes), rows `stride` bytes apart.
  // Throws std::out_of_range for index >= size().
  virtual void render(std::size_t index, std::uint8_t* out_rgba, std::ptrdiff_t stride) = 0;
};

// What every renderer's constructor checks before it builds anything: a sequence to draw and a
// positive size. Throws std::invalid_argument, naming the renderer `who`.
void check_frame_sequence(const char* who, std::size_t samples, int width, int height);

// What every render() checks before it draws: an index within the sequence (std::out_of_range
// otherwise) and a buffer with room for `width` pixels a row (std::invalid_argument otherwise).
void check_render_target(const char* who, std::size_t index, std::size_t samples, const std::uint8_t* out_rgba,
                         std::ptrdiff_t stride, int width);

}  // namespace kneewalk::video
