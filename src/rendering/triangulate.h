#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace swarmsim::rendering {

// Twice the signed area: positive when the points run counter-clockwise.
float twiceSignedArea(const std::vector<Eigen::Vector2f>& polygon);

// Triangles (three indices each) covering a simple polygon, by ear clipping;
// either winding.
std::vector<std::uint32_t> triangulate(const std::vector<Eigen::Vector2f>& polygon);

}  // namespace swarmsim::rendering
