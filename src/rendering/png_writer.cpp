#include "rendering/png_writer.h"

#include <png.h>

#include <cassert>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace swarmsim::rendering {

namespace {

void onPngError(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp: this frame holds no object with a
// destructor, so nothing is skipped. Returns false with `error` set.
bool encode(std::FILE* file, const Image& image, png_bytepp rows, std::string& error) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, onPngError, onPngWarning);
  if (png == nullptr) {
    error = "out of memory";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    if (error.empty()) error = "out of memory";
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  // Stills are written while a run is recorded: speed over the last few
  // percent of size. The Sub filter suits the flat areas of a rendered scene.
  png_set_compression_level(png, 2);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // when writing: strips the fourth byte
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Result<bool> writePng(const Image& image, const std::string& path) {
  assert(image.rgba.size() == static_cast<std::size_t>(image.width) * image.height * 4);
  // PNG rows go top first; libpng copies each row before filtering, so the
  // image itself is never written to.
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) rows[y] = const_cast<png_bytep>(image.pixel(0, y));

  const std::string partial = path + ".partial";
  std::FILE* file = std::fopen(partial.c_str(), "wbe");  // "e": not inherited by ffmpeg
  if (file == nullptr)
    return fileError(path, std::string("cannot create the PNG file: ") + std::strerror(errno));
  std::string error;
  const bool encoded = encode(file, image, rows.data(), error);
  if (encoded && std::fflush(file) != 0) error = std::strerror(errno);
  if (std::fclose(file) != 0 && error.empty()) error = std::strerror(errno);
  if (encoded && error.empty() && std::rename(partial.c_str(), path.c_str()) != 0)
    error = std::string("cannot rename into place: ") + std::strerror(errno);
  if (error.empty()) return true;
  std::remove(partial.c_str());
  return fileError(path, "cannot write PNG: " + error);
}

}  // namespace swarmsim::rendering
