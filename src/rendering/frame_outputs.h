#pragma once
// Videos and stills of a stream of frames, whether the frames come from a
// running simulation or from a recording: the same code renders both.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "recording/frame_sink.h"
#include "rendering/overlay.h"
#include "rendering/png_writer.h"
#include "rendering/renderer.h"
#include "rendering/video_encoder.h"

namespace swarmsim::rendering {

struct VideoRequest {
  std::string path;
  scenario::CameraDefinition camera;
  int width = 1280, height = 720;
  double fps = 25;
  double speed = 10;  // simulated seconds per video second
  double from = 0;    // s of simulated time
  double to = -1;     // s; < 0: up to the last frame
};

struct SnapshotRequest {
  double time = 0;  // s of simulated time
  std::string path;
  scenario::CameraDefinition camera;
  int width = 1280, height = 720;
};

class FrameOutputs : public recording::FrameSink {
 public:
  // Opens the video file at once, so that a bad path fails before any work.
  static Result<std::unique_ptr<FrameOutputs>> create(const recording::Scene& scene,
                                                      std::optional<VideoRequest> video,
                                                      std::vector<SnapshotRequest> snapshots);
  // Frames in step order. Video frame k shows the first frame at or after
  // from + k * speed / fps; a still, the first frame at or after its time.
  Result<bool> add(const recording::Frame& frame) override;
  // Ends the video; fails if a still's time was never reached.
  Result<bool> finish() override;

  long videoFramesWritten() const { return encoder_ ? encoder_->framesWritten() : 0; }
  // How many video frames a stream ending at `end` seconds gives.
  long videoFramesUpTo(double end) const;

 private:
  struct Canvas {
    std::unique_ptr<Renderer> renderer;
    Overlay overlay;
  };
  FrameOutputs(recording::Scene scene, std::optional<VideoRequest> video,
               std::vector<SnapshotRequest> snapshots);
  Result<Canvas*> canvas(int width, int height);
  Result<Image*> render(const recording::Frame& frame, const scenario::CameraDefinition& camera,
                        int width, int height);
  double videoTime(long k) const { return video_->from + static_cast<double>(k) * video_->speed / video_->fps; }

  recording::Scene scene_;
  std::optional<VideoRequest> video_;
  std::vector<SnapshotRequest> snapshots_;  // by time; the next one first
  std::size_t next_snapshot_ = 0;
  std::unique_ptr<VideoEncoder> encoder_;
  std::map<std::pair<int, int>, Canvas> canvases_;
};

}  // namespace swarmsim::rendering
