#include "rendering/triangulate.h"

namespace swarmsim::rendering {

namespace {

float cross(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c) {
  const Eigen::Vector2f u = b - a, v = c - a;
  return u.x() * v.y() - u.y() * v.x();
}

bool inside(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b,
            const Eigen::Vector2f& c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

}  // namespace

float twiceSignedArea(const std::vector<Eigen::Vector2f>& polygon) {
  float area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area;
}

std::vector<std::uint32_t> triangulate(const std::vector<Eigen::Vector2f>& polygon) {
  std::vector<std::uint32_t> out;
  const std::size_t n = polygon.size();
  if (n < 3) return out;
  const float area = twiceSignedArea(polygon);
  std::vector<std::uint32_t> ring;  // counter-clockwise
  for (std::size_t i = 0; i < n; ++i)
    ring.push_back(static_cast<std::uint32_t>(area >= 0 ? i : n - 1 - i));
  // Each pass clips one ear; a pass without one means degenerate input, and
  // what is left is dropped rather than looping forever.
  while (ring.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < ring.size() && !clipped; ++i) {
      const auto prev = ring[(i + ring.size() - 1) % ring.size()], cur = ring[i],
                 next = ring[(i + 1) % ring.size()];
      const auto &a = polygon[prev], &b = polygon[cur], &c = polygon[next];
      if (cross(a, b, c) <= 0) continue;
      bool empty = true;
      for (const auto other : ring)
        if (other != prev && other != cur && other != next && inside(polygon[other], a, b, c))
          empty = false;
      if (!empty) continue;
      out.insert(out.end(), {prev, cur, next});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) return out;
  }
  out.insert(out.end(), {ring[0], ring[1], ring[2]});
  return out;
}

}  // namespace swarmsim::rendering
