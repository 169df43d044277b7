#pragma once
// Anti-aliased text for video overlays (FreeType), blended straight into
// rendered images. Coordinates are the viewer's: x right, y down from the top.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "rendering/image.h"

namespace swarmsim::rendering {

using TextColour = std::array<std::uint8_t, 4>;  // RGBA; alpha is the opacity

class Font {
 public:
  enum class Weight { regular, bold };
  // DejaVu Sans, from Debian's fonts-dejavu-core.
  static Result<Font> loadDejaVuSans(int pixel_height, Weight weight = Weight::regular);
  // Rasterises the Latin-1 glyphs once, so drawing needs no FreeType and a
  // Font is a plain value.
  static Result<Font> load(const std::string& ttf_path, int pixel_height);

  // The width of the text's box: all of its ink lies inside. Text is one
  // line of UTF-8; code points the font lacks or beyond Latin-1 draw as the
  // font's missing-glyph box.
  int textWidth(std::string_view utf8) const;
  // The height of every text's box.
  int lineHeight() const { return line_height_; }
  // Blends the text into the image with its box's top-left corner at (x, y),
  // clipped at the image's borders.
  void draw(Image& image, int x, int y, std::string_view utf8, const TextColour& colour) const;

 private:
  struct Glyph {
    int left = 0, top = 0;  // bitmap's top-left corner from the pen on the baseline, up positive
    int width = 0, rows = 0;
    int advance = 0;
    std::vector<std::uint8_t> coverage;  // width * rows, top row first
  };
  Font() = default;
  const Glyph& glyph(char32_t code_point) const;
  // Calls visit(glyph, pen x) for each glyph in the box; returns the box width.
  template <class Visit>
  int layout(std::string_view utf8, Visit&& visit) const;

  std::array<std::optional<Glyph>, 256> latin1_;
  Glyph missing_;
  int ascent_ = 0;  // box top to baseline
  int line_height_ = 0;
};

// Blends a rectangle of the colour over the image, clipped: a translucent
// dark panel keeps text readable over any background.
void drawPanel(Image& image, int x, int y, int width, int height, const TextColour& colour);

}  // namespace swarmsim::rendering
