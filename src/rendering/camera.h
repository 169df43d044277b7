#pragma once
// Where a camera is at one frame: the matrices OpenGL draws with.
#include <Eigen/Core>

#include "recording/frame.h"
#include "recording/scene.h"
#include "scenario/scenario.h"

namespace swarmsim::rendering {

struct View {
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();  // world to eye
  Eigen::Vector3f eye{0, 0, 0};

  // Pixel (column, row from the top) where world point p appears.
  Eigen::Vector2f project(const Eigen::Vector3f& p, int width, int height) const;
};

// The camera's view of `frame` in an image of width x height pixels. A
// follow camera's robot must exist (scenario::findCamera checks).
View viewOf(const scenario::CameraDefinition& camera, const recording::Scene& scene,
            const recording::Frame& frame, int width, int height);

}  // namespace swarmsim::rendering
