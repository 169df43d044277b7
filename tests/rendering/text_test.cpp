// Overlay text: measured boxes hold all ink, drawing clips, panels blend.
#include "rendering/text.h"

#include <gtest/gtest.h>

#include <chrono>

namespace swarmsim::rendering {
namespace {

Image opaque(int width, int height, std::uint8_t grey) {
  Image image(width, height);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = i % 4 == 3 ? 255 : grey;
  return image;
}

Font dejaVuSans(int pixel_height, Font::Weight weight = Font::Weight::regular) {
  auto font = Font::loadDejaVuSans(pixel_height, weight);
  EXPECT_TRUE(font) << formatAll(font.errors());
  return std::move(*font);
}

constexpr TextColour kWhite{255, 255, 255, 255};

TEST(Font, InkStaysInsideTheTextBox) {
  const Font font = dejaVuSans(20);
  Image image = opaque(120, 60, 0);
  const Image before = image;
  const int x = 10, y = 12;
  font.draw(image, x, y, "Hg", kWhite);
  const int width = font.textWidth("Hg"), height = font.lineHeight();
  EXPECT_GE(height, 20);
  int inside = 0, outside = 0;
  for (int row = 0; row < image.height; ++row)
    for (int column = 0; column < image.width; ++column) {
      if (image.pixel(column, row)[0] == before.pixel(column, row)[0]) continue;
      const bool in_box = column >= x && column < x + width && row >= y && row < y + height;
      ++(in_box ? inside : outside);
    }
  EXPECT_GT(inside, 40);
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(image.pixel(x + 3, y + height / 2)[3], 255);  // alpha stays opaque
}

TEST(Font, LongerTextMeasuresWider) {
  const Font font = dejaVuSans(16);
  EXPECT_EQ(font.textWidth(""), 0);
  EXPECT_GT(font.textWidth("H"), 0);
  EXPECT_GT(font.textWidth("HH"), font.textWidth("H"));
  EXPECT_GT(font.textWidth("HHHH"), font.textWidth("HH"));
  EXPECT_GT(dejaVuSans(32).textWidth("HH"), font.textWidth("HH"));
  EXPECT_GT(dejaVuSans(16, Font::Weight::bold).textWidth("Hg Hg"), font.textWidth("Hg Hg"));
}

TEST(Font, DrawingClipsAtTheBorders) {
  const Font font = dejaVuSans(18);
  Image image = opaque(64, 32, 0);
  for (const auto& [x, y] :
       {std::pair{-15, -6}, {50, 20}, {-500, 0}, {500, 500}, {0, -100}, {10, 28}})
    font.draw(image, x, y, "Clipped, not crashed", kWhite);
  int changed = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) changed += image.rgba[i] != 0;
  EXPECT_GT(changed, 0);
}

TEST(Font, LatinOneHasGlyphsAndOthersTheMissingBox) {
  const Font font = dejaVuSans(20);
  const auto drawn = [&](const char* text) {
    Image image = opaque(40, 30, 0);
    font.draw(image, 2, 2, text, kWhite);
    return image.rgba;
  };
  EXPECT_NE(drawn("\xC3\xA9"), drawn("\xE2\x82\xAC"));      // é, €
  EXPECT_EQ(drawn("\xE2\x82\xAC"), drawn("\xE2\x86\x92"));  // €, → both missing
  EXPECT_NE(drawn("\xE2\x82\xAC"), opaque(40, 30, 0).rgba);
  EXPECT_EQ(font.textWidth("\xFF"),
            font.textWidth("\xE2\x82\xAC"));  // a malformed byte is one missing glyph
}

TEST(Font, MissingFileNamesThePathAndPackage) {
  const auto font = Font::load("/nonexistent/Sans.ttf", 20);
  ASSERT_FALSE(font);
  const std::string text = formatAll(font.errors());
  EXPECT_NE(text.find("/nonexistent/Sans.ttf"), std::string::npos) << text;
  EXPECT_NE(text.find("fonts-dejavu-core"), std::string::npos) << text;
}

TEST(DrawPanel, BlendsInsideAndClipsOutside) {
  Image image = opaque(20, 10, 255);
  drawPanel(image, 15, -3, 10, 8, {0, 0, 0, 128});
  EXPECT_EQ(image.pixel(16, 0)[0], 127);
  EXPECT_EQ(image.pixel(19, 4)[1], 127);
  EXPECT_EQ(image.pixel(19, 4)[3], 255);
  EXPECT_EQ(image.pixel(14, 0)[0], 255);
  EXPECT_EQ(image.pixel(16, 5)[0], 255);
}

}  // namespace
}  // namespace swarmsim::rendering
