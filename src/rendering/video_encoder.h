#pragma once
// H.264 MP4 videos through the ffmpeg program: raw RGBA frames are piped to
// its stdin, so encoding runs in parallel with rendering on another core.
#include <sys/types.h>

#include <memory>
#include <string>

#include "common/result.h"
#include "rendering/image.h"

namespace swarmsim::rendering {

struct VideoSettings {
  int width = 0, height = 0;        // even (yuv420p), 16..7680 x 16..4320
  double fps = 0;                   // (0, 240]
  int crf = 23;                     // libx264 quality, 0 (lossless) ..51
  std::string preset = "veryfast";  // a libx264 preset: ultrafast .. placebo
};

class VideoEncoder {
 public:
  // Checks the settings and that the file can be created, then starts ffmpeg
  // writing path + ".partial".
  static Result<std::unique_ptr<VideoEncoder>> open(const std::string& path,
                                                    const VideoSettings& settings);

  // Hands one frame (rows bottom-up, as read back) to ffmpeg without copying.
  // After an error the encoder is dead: every later call returns that error.
  Result<bool> add(const Image& frame);
  // Ends the video: waits for ffmpeg and renames the file into place.
  Result<bool> finish();
  // Unfinished: stops ffmpeg and removes the partial file.
  ~VideoEncoder();

  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  long framesWritten() const { return frames_; }

 private:
  VideoEncoder(std::string path, VideoSettings settings, pid_t ffmpeg, int frames_in,
               int ffmpeg_stderr);
  // Stops ffmpeg if it still runs and removes the partial file.
  void discard();
  // Discards the video and keeps the reason for every later call.
  Diagnostics fail(const std::string& message);
  // Waits for ffmpeg to end; "" when it succeeded, else how it ended and the
  // tail of what it wrote to stderr.
  std::string reap();

  std::string path_, partial_;
  VideoSettings settings_;
  pid_t ffmpeg_;
  int frames_in_;      // write end of ffmpeg's stdin; -1 once closed
  int ffmpeg_stderr_;  // an anonymous file ffmpeg's stderr goes to
  long frames_ = 0;
  bool finished_ = false;
  Diagnostics failure_;
};

}  // namespace swarmsim::rendering
