// Videos, stills and recordings through the swarmsim program.
#include <gtest/gtest.h>

#include "tools/cli_support.h"

namespace {

using namespace cli;

const std::string kShort = SWARMSIM_TEST_DATA "/cli/short_video.yaml";

// "codec,width,height,frames,duration" of a video's first stream.
std::string probe(const fs::path& video) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames -show_entries format=duration -of "
      "csv=p=0:s=, '" + video.string() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  std::array<char, 256> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) out.append(buffer.data(), n);
  pclose(pipe);
  return out;
}

bool anyPartialFile(const fs::path& dir) {
  std::error_code ignored;
  for (const auto& entry : fs::recursive_directory_iterator(dir, ignored))
    if (entry.path().extension() == ".partial") return true;
  return false;
}

class MediaCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(freshDirectory("media"));
    fs::create_directories(*dir_);
    run_ = new Outcome(swarmsim("run " + kShort + " --quiet --out " + (*dir_ / "run").string() +
                                " --record " + (*dir_ / "run.rec").string() + " --snapshot 30:" +
                                (*dir_ / "live.png").string() + " --size 320x240"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete run_;
  }
  static fs::path* dir_;
  static Outcome* run_;
};
fs::path* MediaCli::dir_ = nullptr;
Outcome* MediaCli::run_ = nullptr;

TEST_F(MediaCli, TheScenarioVideoBlockGivesAnH264VideoOfTheExpectedLength) {
  ASSERT_EQ(run_->status, 0) << run_->output;
  // 50 s at 5 simulated seconds per video second, 10 frames per second: the
  // frames at 0, 0.5, ..., 50 s.
  const std::string info = probe(*dir_ / "run" / "clip.mp4");
  EXPECT_NE(info.find("h264,320,240,101"), std::string::npos) << info;
  const double duration = std::stod(info.substr(info.rfind('\n', info.size() - 2) + 1));
  EXPECT_NEAR(duration, 10.1, 0.15) << info;
  EXPECT_TRUE(fs::exists(*dir_ / "run" / "metrics.json"));
  EXPECT_FALSE(anyPartialFile(*dir_));
}

TEST_F(MediaCli, ARecordingGoesIntoAFolderNotMadeYet) {
  const fs::path folder = *dir_ / "into" / "run";
  const auto r = swarmsim("run " + kShort + " --quiet --no-video --out " + folder.string() +
                          " --record " + (folder / "run.rec").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_GT(fs::file_size(folder / "run.rec"), 1000u);
  EXPECT_TRUE(fs::exists(folder / "metrics.json"));
}

TEST_F(MediaCli, RenderingTheRecordingGivesTheSameStillAsTheRun) {
  ASSERT_EQ(run_->status, 0) << run_->output;
  const auto again = swarmsim("render " + (*dir_ / "run.rec").string() + " --quiet --snapshot 30:" +
                              (*dir_ / "replay.png").string() + " --size 320x240");
  ASSERT_EQ(again.status, 0) << again.output;
  const std::string live = slurp(*dir_ / "live.png");
  EXPECT_GT(live.size(), 1000u);
  EXPECT_TRUE(live == slurp(*dir_ / "replay.png")) << "the stills differ";
}

TEST_F(MediaCli, RenderUsesAnotherCameraSizeAndWindow) {
  ASSERT_EQ(run_->status, 0) << run_->output;
  const fs::path video = *dir_ / "chase.mp4";
  const auto r = swarmsim("render " + (*dir_ / "run.rec").string() +
                          " --quiet --camera chase --size 160x120 --fps 5 --speed 2 --from 10 --to 20 --video " +
                          video.string());
  ASSERT_EQ(r.status, 0) << r.output;
  // 10 s at 2 s per video second, 5 frames per second: 26 frames.
  EXPECT_NE(probe(video).find("h264,160,120,26"), std::string::npos) << probe(video);
  const auto still = swarmsim("render " + (*dir_ / "run.rec").string() +
                              " --quiet --camera corner --snapshot 12.5:" + (*dir_ / "corner.png").string() +
                              " --snapshot 40:" + (*dir_ / "follow.png").string());
  EXPECT_EQ(still.status, 0) << still.output;
  EXPECT_TRUE(fs::exists(*dir_ / "corner.png") && fs::exists(*dir_ / "follow.png"));
}

TEST_F(MediaCli, BadRenderRequestsAreRefusedWithStatusTwoAndNoFile) {
  ASSERT_EQ(run_->status, 0) << run_->output;
  const std::string rec = (*dir_ / "run.rec").string();
  const fs::path out = *dir_ / "bad.mp4";
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"--camera nowhere", "unknown camera 'nowhere'; valid: corner, chase, top"},
      {"--camera follow:6", "no robot with that id (ids 0 to 5)"},
      {"--size 8x8", "out of range"},
      {"--size 321x240", "even size"},
      {"--from 40 --to 60", "time 60 s is outside the run"},
  };
  for (const auto& c : cases) {
    const auto r = swarmsim("render " + rec + " --quiet --video " + out.string() + " " + c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.arguments;
  }
  const auto late = swarmsim("render " + rec + " --snapshot 51:" + (*dir_ / "late.png").string());
  EXPECT_EQ(late.status, 2);
  EXPECT_FALSE(fs::exists(*dir_ / "late.png"));
  const auto unwritable = swarmsim("render " + rec + " --video /nonexistent/dir/v.mp4");
  EXPECT_EQ(unwritable.status, 2);
  EXPECT_NE(unwritable.output.find("/nonexistent/dir/v.mp4"), std::string::npos) << unwritable.output;
  EXPECT_FALSE(anyPartialFile(*dir_));
}

TEST_F(MediaCli, TruncatedOrForeignRecordingsAreRefused) {
  ASSERT_EQ(run_->status, 0) << run_->output;
  const std::string bytes = slurp(*dir_ / "run.rec");
  const fs::path cut = *dir_ / "cut.rec", foreign = *dir_ / "foreign.rec";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  std::ofstream(foreign, std::ios::binary) << "name: not a recording\n";
  for (const auto& file : {cut, foreign}) {
    const auto r = swarmsim("render " + file.string() + " --snapshot 1:" + (*dir_ / "x.png").string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(file.string()), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(*dir_ / "x.png"));
}

TEST(MediaCliRun, BadVideoOptionsStopTheRunBeforeItStarts) {
  const fs::path out = freshDirectory("bad-video");
  const auto r = swarmsim("run " + kShort + " --camera follow:99 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--camera"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "metrics.json"));
  EXPECT_EQ(swarmsim("render").status, 2);
  EXPECT_EQ(swarmsim("render x.rec").status, 2);  // nothing to render
  EXPECT_EQ(swarmsim("run " + kShort + " --snapshot soon:a.png").status, 2);
  // An unwritable still is found before the run, and leaves no empty folder.
  const auto still = swarmsim("run " + kShort + " --snapshot 10:/nonexistent/a.png --out " + out.string());
  EXPECT_EQ(still.status, 2);
  EXPECT_NE(still.output.find("/nonexistent/a.png: cannot write"), std::string::npos) << still.output;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(out);
}

}  // namespace
