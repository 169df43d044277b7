#include "rendering/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <filesystem>
#include <memory>

#include "common/utf8.h"

namespace swarmsim::rendering {

namespace {

struct LibraryDone {
  void operator()(FT_Library library) const { FT_Done_FreeType(library); }
};
struct FaceDone {
  void operator()(FT_Face face) const { FT_Done_Face(face); }
};

std::string freetypeError(FT_Error error) {
  if (error == FT_Err_Unknown_File_Format) return "not a font file FreeType can read";
  return "FreeType error " + std::to_string(error);
}

// The colour over the pixel at coverage/255 of its opacity.
void blend(std::uint8_t* pixel, const TextColour& colour, int coverage) {
  const int a = coverage * colour[3];  // 0..255*255
  for (int c = 0; c < 3; ++c)
    pixel[c] = static_cast<std::uint8_t>((colour[c] * a + pixel[c] * (65025 - a) + 32512) / 65025);
  pixel[3] = static_cast<std::uint8_t>((255 * a + pixel[3] * (65025 - a) + 32512) / 65025);
}

}  // namespace

Result<Font> Font::loadDejaVuSans(int pixel_height, Weight weight) {
  return load(weight == Weight::bold ? "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf"
                                     : "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
              pixel_height);
}

Result<Font> Font::load(const std::string& ttf_path, int pixel_height) {
  if (pixel_height < 4 || pixel_height > 512)
    return fileError(ttf_path,
                     "font pixel height must be 4..512, not " + std::to_string(pixel_height));
  std::error_code exists_error;
  if (!std::filesystem::exists(ttf_path, exists_error))
    return fileError(
        ttf_path, "font not found: install Debian's fonts-dejavu-core package (tools/setup does)");

  FT_Library raw_library = nullptr;
  if (const FT_Error error = FT_Init_FreeType(&raw_library))
    return fileError(ttf_path, "cannot start FreeType: " + freetypeError(error));
  const std::unique_ptr<FT_LibraryRec_, LibraryDone> library(raw_library);
  FT_Face raw_face = nullptr;
  if (const FT_Error error = FT_New_Face(library.get(), ttf_path.c_str(), 0, &raw_face))
    return fileError(ttf_path, "cannot read font: " + freetypeError(error));
  const std::unique_ptr<FT_FaceRec_, FaceDone> face(raw_face);
  if (const FT_Error error = FT_Set_Pixel_Sizes(face.get(), 0, static_cast<FT_UInt>(pixel_height)))
    return fileError(ttf_path, "cannot size font to " + std::to_string(pixel_height) +
                                   " px: " + freetypeError(error));

  // Light hinting keeps the outlines' shapes and puts stems on whole pixels.
  const auto rasterise = [&](FT_UInt index, Glyph& glyph) -> FT_Error {
    if (const FT_Error error = FT_Load_Glyph(
            face.get(), index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT | FT_LOAD_NO_BITMAP))
      return error;
    const FT_GlyphSlot slot = face->glyph;  // outlines render to 8-bit grey
    glyph.left = slot->bitmap_left;
    glyph.top = slot->bitmap_top;
    glyph.width = static_cast<int>(slot->bitmap.width);
    glyph.rows = static_cast<int>(slot->bitmap.rows);
    glyph.advance = static_cast<int>((slot->advance.x + 32) >> 6);
    glyph.coverage.resize(static_cast<std::size_t>(glyph.width) * glyph.rows);
    for (int row = 0; row < glyph.rows; ++row)
      std::copy_n(slot->bitmap.buffer + row * slot->bitmap.pitch, glyph.width,
                  glyph.coverage.begin() + static_cast<std::ptrdiff_t>(row) * glyph.width);
    return 0;
  };

  Font font;
  if (const FT_Error error = rasterise(0, font.missing_))
    return fileError(ttf_path, "cannot rasterise the missing-glyph box: " + freetypeError(error));
  int ascent = static_cast<int>((face->size->metrics.ascender + 63) >> 6);
  int descent = static_cast<int>((-face->size->metrics.descender + 63) >> 6);
  const auto extend = [&](const Glyph& glyph) {
    ascent = std::max(ascent, glyph.top);
    descent = std::max(descent, glyph.rows - glyph.top);
  };
  extend(font.missing_);
  for (char32_t code_point = 0x20; code_point <= 0xFF; ++code_point) {
    if (code_point >= 0x7F && code_point < 0xA0) continue;  // controls
    const FT_UInt index = FT_Get_Char_Index(face.get(), code_point);
    Glyph glyph;
    if (index == 0 || rasterise(index, glyph) != 0) continue;  // drawn as the missing-glyph box
    extend(glyph);
    font.latin1_[code_point] = std::move(glyph);
  }
  // Tall enough for every cached glyph, so all ink lies inside the box.
  font.ascent_ = ascent;
  font.line_height_ =
      std::max(ascent + descent, static_cast<int>((face->size->metrics.height + 32) >> 6));
  return font;
}

const Font::Glyph& Font::glyph(char32_t code_point) const {
  if (code_point < latin1_.size() && latin1_[code_point]) return *latin1_[code_point];
  return missing_;
}

template <class Visit>
int Font::layout(std::string_view utf8, Visit&& visit) const {
  int pen = 0, width = 0;
  for (std::size_t i = 0; i < utf8.size();) {
    const bool first = i == 0;
    const Glyph& g = glyph(nextCodePoint(utf8, i));
    // Ink left of the first glyph's origin moves the text right, into the box.
    if (first) pen = std::max(0, -g.left);
    visit(g, pen);
    width = std::max({width, pen + g.advance, pen + g.left + g.width});
    pen += g.advance;
  }
  return width;
}

int Font::textWidth(std::string_view utf8) const {
  return layout(utf8, [](const Glyph&, int) {});
}

void Font::draw(Image& image, int x, int y, std::string_view utf8, const TextColour& colour) const {
  if (colour[3] == 0) return;
  const int baseline = y + ascent_;
  layout(utf8, [&](const Glyph& g, int pen) {
    const int left = x + pen + g.left, top = baseline - g.top;
    const int first_column = std::max(0, -left), end_column = std::min(g.width, image.width - left);
    const int first_row = std::max(0, -top), end_row = std::min(g.rows, image.height - top);
    if (first_column >= end_column) return;
    for (int row = first_row; row < end_row; ++row) {
      const std::uint8_t* coverage = g.coverage.data() + static_cast<std::ptrdiff_t>(row) * g.width;
      std::uint8_t* pixel = image.pixel(left + first_column, top + row);
      for (int column = first_column; column < end_column; ++column, pixel += 4)
        if (coverage[column] != 0) blend(pixel, colour, coverage[column]);
    }
  });
}

void drawPanel(Image& image, int x, int y, int width, int height, const TextColour& colour) {
  const int first_column = std::max(0, x), end_column = std::min(image.width, x + width);
  const int first_row = std::max(0, y), end_row = std::min(image.height, y + height);
  if (first_column >= end_column || colour[3] == 0) return;
  for (int row = first_row; row < end_row; ++row) {
    std::uint8_t* pixel = image.pixel(first_column, row);
    for (int column = first_column; column < end_column; ++column, pixel += 4)
      blend(pixel, colour, 255);
  }
}

}  // namespace swarmsim::rendering
