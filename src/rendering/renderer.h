#pragma once
// Draws a Scene at one Frame through OSMesa (software OpenGL: no display, no
// GPU). Everything it draws comes from the scene and the frame, never from
// a live world, so a run and its recording render the same pixels.
#include <memory>

#include "common/result.h"
#include "recording/frame.h"
#include "recording/scene.h"
#include "rendering/camera.h"
#include "rendering/image.h"

namespace swarmsim::rendering {

inline constexpr int kMinImageSize = 16, kMaxImageWidth = 7680, kMaxImageHeight = 4320;

class Renderer {
 public:
  // Edges are anti-aliased after drawing (antialias.h).
  static Result<std::unique_ptr<Renderer>> create(const recording::Scene& scene, int width,
                                                  int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The frame as `view` sees it; valid until the next draw. Writable, so that
  // overlays can be drawn into it.
  Image& draw(const recording::Frame& frame, const View& view);

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsim::rendering
