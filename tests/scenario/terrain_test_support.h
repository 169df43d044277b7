#pragma once
// Shared by the terrain tests: kMinimal with dynamic robots, and greyscale
// PNG height maps written with libpng's simplified API.
#include <png.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <vector>

#include "scenario/scenario_test_support.h"

namespace swarmsim::scenario::testing {

// kMinimal (a 2 m x 1 m arena) with dynamic robots: 10 lines, so that
// appended keys start on line 11.
inline const std::string kDynamic = [] {
  std::string text = kMinimal;
  const std::string controller = "    controller:";
  return text.insert(text.find(controller), "    level_of_detail: dynamic\n");
}();

// A file in the test's temporary folder, unique to this process.
inline std::string tempFile(const std::string& name) {
  return ::testing::TempDir() + "swarmsim_terrain_" + std::to_string(getpid()) + "_" + name;
}

// A PNG in one of libpng's simplified formats (PNG_FORMAT_RGB, _GA, ...),
// rows from the top.
inline void writePng(const std::string& path, int width, int height, png_uint_32 format,
                     const void* data) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = format;
  ASSERT_TRUE(png_image_write_to_file(&image, path.c_str(), 0, data, 0, nullptr)) << image.message;
}

// A grey PNG, `values` row by row from the top; 16 bits a sample when
// `sixteen_bit` (stored as given: libpng's linear format), else 8 (values
// must then be below 256).
inline void writeGreyPng(const std::string& path, int width, int height,
                         const std::vector<std::uint16_t>& values, bool sixteen_bit) {
  if (sixteen_bit) return writePng(path, width, height, PNG_FORMAT_LINEAR_Y, values.data());
  const std::vector<std::uint8_t> bytes(values.begin(), values.end());
  writePng(path, width, height, PNG_FORMAT_GRAY, bytes.data());
}

}  // namespace swarmsim::scenario::testing
