// H.264 videos through ffmpeg, checked with ffprobe and by decoding a frame.
#include "rendering/video_encoder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace swarmsim::rendering {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 320, kHeight = 240, kSquare = 40;
constexpr std::uint8_t kBackground[3] = {20, 30, 80}, kRed[3] = {230, 40, 40};

std::string temporaryPath(const std::string& name) {
  return ::testing::TempDir() + "swarmsim_video_" + std::to_string(getpid()) + "_" + name;
}

// Frame n: a red square in the upper half, 6 px further right each frame.
Image movingSquare(int n) {
  Image frame(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const bool square =
          x >= 20 + 6 * n && x < 20 + 6 * n + kSquare && y >= 30 && y < 30 + kSquare;
      std::uint8_t* p = frame.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = square ? kRed[c] : kBackground[c];
      p[3] = 255;
    }
  return frame;
}

std::string commandOutput(const std::string& command) {
  std::string out;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[65536];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    out.append(buffer, got);
  ::pclose(pipe);
  return out;
}

VideoSettings small() { return VideoSettings{kWidth, kHeight, 10, 23, "veryfast"}; }

std::string message(const Result<bool>& result) { return formatAll(result.errors()); }

TEST(VideoEncoder, EncodesH264WithEveryFrameUpright) {
  const std::string path = temporaryPath("square.mp4");
  {
    auto encoder = VideoEncoder::open(path, small());
    ASSERT_TRUE(encoder) << formatAll(encoder.errors());
    for (int n = 0; n < 30; ++n) ASSERT_TRUE((*encoder)->add(movingSquare(n)));
    EXPECT_EQ((*encoder)->framesWritten(), 30);
    const auto finished = (*encoder)->finish();
    ASSERT_TRUE(finished) << message(finished);
  }
  EXPECT_FALSE(fs::exists(path + ".partial"));

  const std::string probe = commandOutput(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames,pix_fmt -show_entries format=duration "
      "-of default=nw=1 " +
      path);
  for (const char* line : {"codec_name=h264\n", "width=320\n", "height=240\n", "pix_fmt=yuv420p\n",
                           "nb_read_frames=30\n"})
    EXPECT_NE(probe.find(line), std::string::npos) << line << " in\n" << probe;
  const auto duration = probe.find("duration=");
  ASSERT_NE(duration, std::string::npos) << probe;
  EXPECT_NEAR(std::atof(probe.c_str() + duration + 9), 3.0, 0.15) << probe;

  // Frame 10, as RGB rows from the top: its square spans x 80..119, y 30..69.
  const std::string rgb =
      commandOutput("ffmpeg -v error -nostdin -i " + path +
                    " -vf 'select=eq(n\\,10)' -frames:v 1 -f rawvideo -pix_fmt rgb24 -");
  fs::remove(path);
  ASSERT_EQ(rgb.size(), static_cast<std::size_t>(kWidth) * kHeight * 3);
  const auto expectColour = [&](int x, int y, const std::uint8_t* colour, const char* what) {
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(
          static_cast<unsigned char>(rgb[(static_cast<std::size_t>(y) * kWidth + x) * 3 + c]),
          colour[c], 24)
          << what << " at " << x << "," << y << " channel " << c;
  };
  expectColour(100, 50, kRed, "square");
  expectColour(100, kHeight - 1 - 50, kBackground, "mirror image of the square");
  expectColour(40, 50, kBackground, "where the square was at frame 0");
}

TEST(VideoEncoder, UnfinishedVideoLeavesNoFile) {
  const std::string path = temporaryPath("unfinished.mp4");
  {
    auto encoder = VideoEncoder::open(path, small());
    ASSERT_TRUE(encoder) << formatAll(encoder.errors());
    for (int n = 0; n < 3; ++n) ASSERT_TRUE((*encoder)->add(movingSquare(n)));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(VideoEncoder, InvalidSettingsAreErrorsBeforeAnyFile) {
  const std::string path = temporaryPath("invalid.mp4");
  const auto expectError = [&](VideoSettings settings, const std::string& expected) {
    const auto encoder = VideoEncoder::open(path, settings);
    ASSERT_FALSE(encoder) << expected;
    const std::string text = formatAll(encoder.errors());
    EXPECT_NE(text.find(expected), std::string::npos) << text;
    EXPECT_NE(text.find(path), std::string::npos) << text;
  };
  expectError({321, 240, 10}, "must be even");
  expectError({8, 8, 10}, "outside 16x16..7680x4320");
  expectError({8000, 240, 10}, "outside 16x16..7680x4320");
  expectError({320, 240, 0}, "frame rate");
  expectError({320, 240, 300}, "frame rate");
  expectError({320, 240, 10, 60}, "crf");
  expectError({320, 240, 10, 23, "quick"}, "preset");
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(VideoEncoder, MissingFolderIsAnError) {
  const std::string path = temporaryPath("missing") + "/video.mp4";
  const auto encoder = VideoEncoder::open(path, small());
  ASSERT_FALSE(encoder);
  const std::string text = formatAll(encoder.errors());
  EXPECT_NE(text.find(path), std::string::npos) << text;
  EXPECT_NE(text.find("No such file or directory"), std::string::npos) << text;
}

TEST(VideoEncoder, MissingFfmpegIsNamed) {
  const std::string path = temporaryPath("no_ffmpeg.mp4");
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", "/nonexistent", 1);
  const auto encoder = VideoEncoder::open(path, small());
  ::setenv("PATH", saved.c_str(), 1);
  ASSERT_FALSE(encoder);
  const std::string text = formatAll(encoder.errors());
  EXPECT_NE(text.find("ffmpeg not found: install Debian's ffmpeg package"), std::string::npos)
      << text;
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(VideoEncoder, WrongFrameSizeIsRejected) {
  const std::string path = temporaryPath("wrong_size.mp4");
  auto encoder = VideoEncoder::open(path, small());
  ASSERT_TRUE(encoder) << formatAll(encoder.errors());
  const auto added = (*encoder)->add(Image(160, 120));
  ASSERT_FALSE(added);
  EXPECT_NE(message(added).find("frame is 160x120, the video 320x240"), std::string::npos)
      << message(added);
  EXPECT_EQ((*encoder)->framesWritten(), 0);
}

// ffmpeg cannot create its output once the folder is gone: it exits, and the
// next frames are an error naming what it said, not a SIGPIPE.
TEST(VideoEncoder, FfmpegDyingIsAnError) {
  const std::string folder = temporaryPath("vanishing");
  fs::create_directories(folder);
  const std::string path = folder + "/video.mp4";
  auto encoder = VideoEncoder::open(path, small());
  ASSERT_TRUE(encoder) << formatAll(encoder.errors());
  fs::remove_all(folder);
  Result<bool> added = true;
  for (int n = 0; n < 200 && added; ++n) added = (*encoder)->add(movingSquare(0));
  ASSERT_FALSE(added);
  EXPECT_NE(message(added).find("ffmpeg stopped after"), std::string::npos) << message(added);
  EXPECT_NE(message(added).find("No such file or directory"), std::string::npos) << message(added);
  EXPECT_FALSE((*encoder)->finish());
  EXPECT_FALSE(fs::exists(folder));
}

}  // namespace
}  // namespace swarmsim::rendering
