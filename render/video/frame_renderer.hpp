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

}  // namespace kneewalk::video
