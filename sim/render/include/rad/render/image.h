// An 8-bit RGB image with its top row first, the order PNG files and video encoders expect.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace rad::render {

// Any failure of the renderer, the image writers or the video encoder; the text says what to do.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Image {
  int width = 0;             // pixels
  int height = 0;            // pixels
  std::vector<uint8_t> rgb;  // width * height * 3 bytes, rows top to bottom

  [[nodiscard]] const uint8_t* Pixel(int x, int y) const {  // x from the left, y from the top
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
};

}  // namespace rad::render
