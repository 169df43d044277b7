#pragma once
// An RGBA image as OpenGL reads it back: rows bottom-up.
#include <cstdint>
#include <vector>

namespace swarmsim::rendering {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row 0 at the bottom

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  // The pixel at column x, row y counted from the top, as a viewer sees it.
  std::uint8_t* pixel(int x, int y) {
    return rgba.data() + (static_cast<std::size_t>(height - 1 - y) * width + x) * 4;
  }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(height - 1 - y) * width + x) * 4;
  }
};

}  // namespace swarmsim::rendering
