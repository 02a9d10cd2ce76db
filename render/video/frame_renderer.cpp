#include "frame_renderer.hpp"

#include <stdexcept>
#include <string>

namespace kneewalk::video {

void check_frame_sequence(const char* who, std::size_t samples, int width, int height) {
  if (samples == 0) throw std::invalid_argument(std::string(who) + ": the sample sequence is empty");
  if (width <= 0 || height <= 0)
    throw std::invalid_argument(std::string(who) + ": size " + std::to_string(width) + "x" + std::to_string(height) +
                                " must be positive");
}

void check_render_target(const char* who, std::size_t index, std::size_t samples, const std::uint8_t* out_rgba,
                         std::ptrdiff_t stride, int width) {
  if (index >= samples)
    throw std::out_of_range(std::string(who) + ": frame " + std::to_string(index) + " requested but only " +
                            std::to_string(samples) + " samples");
  if (!out_rgba || stride < std::ptrdiff_t(4) * width)
    throw std::invalid_argument(std::string(who) + ": output buffer is null or its stride " + std::to_string(stride) +
                                " < 4 * width");
}

}  // namespace kneewalk::video
