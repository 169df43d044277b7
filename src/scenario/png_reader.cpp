#include "scenario/png_reader.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace swarmsim::scenario {

namespace {

void onPngError(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

// The pixels after libpng's expansion to 8 or 16 bits a channel: 1 (grey),
// 2 (grey, alpha), 3 (RGB) or 4 (RGBA) channels.
struct Decoded {
  png_uint_32 width = 0, height = 0;
  int depth = 8, channels = 1;
  bool too_large = false;
  std::vector<png_byte> bytes;
  std::vector<png_bytep> rows;
};

// libpng reports errors by longjmp: this frame holds no object with a
// destructor, so nothing is skipped. Returns false with `error` set, or
// with out.too_large.
bool decode(std::FILE* file, long max_pixels, Decoded& out, std::string& error) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, onPngError, onPngWarning);
  if (png == nullptr) {
    error = "out of memory";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    if (error.empty()) error = "out of memory";
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  out.width = png_get_image_width(png, info);
  out.height = png_get_image_height(png, info);
  if (static_cast<double>(out.width) * out.height > static_cast<double>(max_pixels)) {
    out.too_large = true;
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const int type = png_get_color_type(png, info);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out.depth = png_get_bit_depth(png, info);
  out.channels = png_get_channels(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  out.bytes.resize(row_bytes * out.height);
  out.rows.resize(out.height);
  for (png_uint_32 y = 0; y < out.height; ++y) out.rows[y] = out.bytes.data() + y * row_bytes;
  png_read_image(png, out.rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

// Channel c of pixel x in `row`; 16-bit samples are stored big-endian.
unsigned channel(const Decoded& d, png_const_bytep row, png_uint_32 x, int c) {
  const std::size_t k = static_cast<std::size_t>(x) * d.channels + c;
  return d.depth == 16 ? (row[2 * k] << 8) | row[2 * k + 1] : row[k];
}

std::uint16_t grey(const Decoded& d, png_const_bytep row, png_uint_32 x, int max_value) {
  const unsigned first = channel(d, row, x, 0);
  if (d.channels < 3) return static_cast<std::uint16_t>(first);
  const unsigned g = channel(d, row, x, 1), b = channel(d, row, x, 2);
  if (first == g && g == b) return static_cast<std::uint16_t>(first);
  const double luminance = 0.2126 * first + 0.7152 * g + 0.0722 * b;
  return static_cast<std::uint16_t>(std::min<long>(std::lround(luminance), max_value));
}

}  // namespace

std::variant<GreyImage, PngProblem> readGreyPng(const std::string& path, long max_pixels) {
  std::FILE* file = std::fopen(path.c_str(), "rbe");
  if (file == nullptr) return PngProblem{std::string("cannot open it: ") + std::strerror(errno)};
  Decoded d;
  std::string error;
  const bool decoded = decode(file, max_pixels, d, error);
  std::fclose(file);
  if (d.too_large)
    return PngProblem{"it has " + std::to_string(d.width) + " x " + std::to_string(d.height) +
                          " pixels, more than " + std::to_string(max_pixels),
                      true};
  if (!decoded) return PngProblem{"not a readable PNG image: " + error};
  GreyImage image;
  image.width = static_cast<int>(d.width);
  image.height = static_cast<int>(d.height);
  image.max_value = d.depth == 16 ? 65535 : 255;
  image.values.reserve(static_cast<std::size_t>(d.width) * d.height);
  for (png_uint_32 y = 0; y < d.height; ++y)
    for (png_uint_32 x = 0; x < d.width; ++x)
      image.values.push_back(grey(d, d.rows[y], x, image.max_value));
  return image;
}

}  // namespace swarmsim::scenario
