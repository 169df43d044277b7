#include "rendering/frame_outputs.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::rendering {

namespace {

// Frame times are multiples of the control step; this absorbs rounding.
constexpr double kTimeTolerance = 1e-9;

}  // namespace

FrameOutputs::FrameOutputs(recording::Scene scene, std::optional<VideoRequest> video,
                           std::vector<SnapshotRequest> snapshots)
    : scene_(std::move(scene)), video_(std::move(video)), snapshots_(std::move(snapshots)) {
  std::stable_sort(snapshots_.begin(), snapshots_.end(),
                   [](const SnapshotRequest& a, const SnapshotRequest& b) { return a.time < b.time; });
}

Result<std::unique_ptr<FrameOutputs>> FrameOutputs::create(const recording::Scene& scene,
                                                           std::optional<VideoRequest> video,
                                                           std::vector<SnapshotRequest> snapshots) {
  std::unique_ptr<FrameOutputs> outputs(
      new FrameOutputs(scene, std::move(video), std::move(snapshots)));
  if (const auto& v = outputs->video_) {
    auto encoder = VideoEncoder::open(v->path, {v->width, v->height, v->fps});
    if (!encoder) return encoder.errors();
    outputs->encoder_ = std::move(encoder.value());
    if (auto ready = outputs->canvas(v->width, v->height); !ready) return ready.errors();
  }
  // Renderers and fonts now, so that a missing library or font fails early.
  for (const auto& s : outputs->snapshots_)
    if (auto ready = outputs->canvas(s.width, s.height); !ready) return ready.errors();
  return outputs;
}

long FrameOutputs::videoFramesUpTo(double end) const {
  if (!video_) return 0;
  const double last = video_->to >= 0 ? std::min(video_->to, end) : end;
  if (last < video_->from) return 0;
  return static_cast<long>(std::floor((last - video_->from) * video_->fps / video_->speed +
                                      kTimeTolerance)) +
         1;
}

Result<FrameOutputs::Canvas*> FrameOutputs::canvas(int width, int height) {
  const auto key = std::pair{width, height};
  if (const auto found = canvases_.find(key); found != canvases_.end()) return &found->second;
  auto renderer = Renderer::create(scene_, width, height);
  if (!renderer) return renderer.errors();
  auto overlay = Overlay::create(height);
  if (!overlay) return overlay.errors();
  return &canvases_.emplace(key, Canvas{std::move(renderer.value()), std::move(overlay.value())})
              .first->second;
}

Result<Image*> FrameOutputs::render(const recording::Frame& frame,
                                    const scenario::CameraDefinition& camera, int width, int height) {
  auto c = canvas(width, height);
  if (!c) return c.errors();
  Image& image = c.value()->renderer->draw(frame, viewOf(camera, scene_, frame, width, height));
  c.value()->overlay.draw(image, scene_, frame);
  return &image;
}

Result<bool> FrameOutputs::add(const recording::Frame& frame) {
  const double time = frame.step * scene_.control_step + kTimeTolerance;
  if (encoder_) {
    const auto& v = *video_;
    const Image* image = nullptr;  // drawn once, however many video frames show it
    for (long k = encoder_->framesWritten();
         videoTime(k) <= time && (v.to < 0 || videoTime(k) <= v.to + kTimeTolerance); ++k) {
      if (!image) {
        auto drawn = render(frame, v.camera, v.width, v.height);
        if (!drawn) return drawn.errors();
        image = drawn.value();
      }
      if (auto added = encoder_->add(*image); !added) return added;
    }
  }
  for (; next_snapshot_ < snapshots_.size() && snapshots_[next_snapshot_].time <= time;
       ++next_snapshot_) {
    const auto& s = snapshots_[next_snapshot_];
    auto image = render(frame, s.camera, s.width, s.height);
    if (!image) return image.errors();
    if (auto written = writePng(*image.value(), s.path); !written) return written;
  }
  return true;
}

Result<bool> FrameOutputs::finish() {
  if (next_snapshot_ < snapshots_.size())
    return Diagnostic{{}, "no frame at or after " + std::to_string(snapshots_[next_snapshot_].time) +
                              " s for the still " + snapshots_[next_snapshot_].path};
  if (encoder_) return encoder_->finish();
  return true;
}

}  // namespace swarmsim::rendering
