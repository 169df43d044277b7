#pragma once
// The text drawn over every frame: simulated time and the scene's counters.
#include <string>
#include <vector>

#include "recording/frame.h"
#include "recording/scene.h"
#include "rendering/image.h"
#include "rendering/text.h"

namespace swarmsim::rendering {

// The lines an overlay shows for a frame, e.g. "time 0:01:30.0", "storers: 4".
std::vector<std::string> overlayLines(const recording::Scene& scene, const recording::Frame& frame);

class Overlay {
 public:
  // Text sized for images `image_height` pixels high.
  static Result<Overlay> create(int image_height);
  void draw(Image& image, const recording::Scene& scene, const recording::Frame& frame) const;

 private:
  explicit Overlay(Font font) : font_(std::move(font)) {}
  Font font_;
};

}  // namespace swarmsim::rendering
