#pragma once
// Greyscale PNG images read as stored values, for height maps. The scenario
// library reads them itself: it must not depend on the rendering library.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace swarmsim::scenario {

struct GreyImage {
  int width = 0, height = 0;
  int max_value = 255;  // 255 for images of up to 8 bits, 65535 for 16-bit ones
  std::vector<std::uint16_t> values;  // values[row * width + column], row 0 at the top
};

// Why an image could not be read, without the file's name.
struct PngProblem {
  std::string message;
  bool too_large = false;  // more than max_pixels; nothing was decoded
};

// The PNG file's grey values, as stored (its gamma is ignored). Grey and
// grey + alpha images are read as they are, alpha dropped; colour and
// palette images become their luminance, 0.2126 R + 0.7152 G + 0.0722 B,
// so that a grey pixel keeps its value. Images with more than `max_pixels`
// pixels are refused before they are decoded.
std::variant<GreyImage, PngProblem> readGreyPng(const std::string& path, long max_pixels);

}  // namespace swarmsim::scenario
