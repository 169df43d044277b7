// PNG stills: upright, exact pixels, atomic.
#include "rendering/png_writer.h"

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace swarmsim::rendering {
namespace {

namespace fs = std::filesystem;

TEST(WritePng, RoundTripsPixelsUpright) {
  Image image(7, 5);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = y == 0 ? 255 : static_cast<std::uint8_t>(30 * x);
      p[1] = y == 0 ? 0 : static_cast<std::uint8_t>(40 * y);
      p[2] = y == 0 ? 0 : static_cast<std::uint8_t>(x * y);
      p[3] = 255;
    }
  const std::string path =
      ::testing::TempDir() + "swarmsim_png_" + std::to_string(getpid()) + ".png";
  ASSERT_TRUE(writePng(image, path));
  EXPECT_FALSE(fs::exists(path + ".partial"));

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&png, path.c_str())) << png.message;
  EXPECT_EQ(png.width, 7u);
  EXPECT_EQ(png.height, 5u);
  EXPECT_EQ(png.format, static_cast<png_uint_32>(PNG_FORMAT_RGB));
  std::vector<std::uint8_t> rgb(PNG_IMAGE_SIZE(png));
  ASSERT_TRUE(png_image_finish_read(&png, nullptr, rgb.data(), 0, nullptr)) << png.message;
  fs::remove(path);

  // The viewer's top row is the PNG's first: red.
  EXPECT_EQ(rgb[0], 255);
  EXPECT_EQ(rgb[1], 0);
  EXPECT_EQ(rgb[2], 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(rgb[(static_cast<std::size_t>(y) * image.width + x) * 3 + c],
                  image.pixel(x, y)[c])
            << "x " << x << " y " << y << " channel " << c;
}

TEST(WritePng, MissingFolderIsAnErrorThatLeavesNoFile) {
  const std::string folder =
      ::testing::TempDir() + "swarmsim_png_missing_" + std::to_string(getpid());
  const std::string path = folder + "/still.png";
  const auto written = writePng(Image(16, 16), path);
  ASSERT_FALSE(written);
  const std::string message = formatAll(written.errors());
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(folder));
}

TEST(WritePng, FolderThatIsAFileIsAnError) {
  const std::string file = ::testing::TempDir() + "swarmsim_png_file_" + std::to_string(getpid());
  std::ofstream{file};
  const auto written = writePng(Image(16, 16), file + "/still.png");
  fs::remove(file);
  ASSERT_FALSE(written);
  const std::string message = formatAll(written.errors());
  EXPECT_NE(message.find("Not a directory"), std::string::npos) << message;
}

}  // namespace
}  // namespace swarmsim::rendering
