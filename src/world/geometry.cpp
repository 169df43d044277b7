#include "world/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmsim::world {

namespace {
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

bool Polygon::contains(const Vec2& p) const {
  bool inside = false;
  const std::size_t n = points.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = points[i];
    const Vec2& b = points[j];
    if ((closestOnSegment(p, a, b) - p).squaredNorm() < 1e-24) return true;
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double Polygon::area() const {
  double twice = 0;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) twice += cross(points[i], points[(i + 1) % n]);
  return std::abs(twice) / 2;
}

Box2 Polygon::bounds() const {
  Box2 box{Vec2::Constant(std::numeric_limits<double>::infinity()),
           Vec2::Constant(-std::numeric_limits<double>::infinity())};
  for (const auto& p : points) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

bool Polygon::isSimple() const {
  const std::size_t n = points.size();
  if (n < 3 || area() <= 0) return false;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segmentsIntersect(points[i], points[(i + 1) % n], points[j], points[(j + 1) % n]))
        return false;
    }
  return true;
}

double Polygon::distanceToBoundary(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i)
    best = std::min(best, (closestOnSegment(p, points[i], points[(i + 1) % n]) - p).norm());
  return best;
}

Polygon Polygon::rectangle(Vec2 min, Vec2 max) {
  return Polygon{{min, {max.x(), min.y()}, max, {min.x(), max.y()}}};
}

double raySegment(const Vec2& origin, const Vec2& dir, const Vec2& a, const Vec2& b) {
  const Vec2 edge = b - a;
  const double denom = cross(dir, edge);
  if (std::abs(denom) < 1e-15) return -1;
  const Vec2 offset = a - origin;
  const double t = cross(offset, edge) / denom;
  const double u = cross(offset, dir) / denom;
  return (t >= 0 && u >= 0 && u <= 1) ? t : -1;
}

double rayCircle(const Vec2& origin, const Vec2& dir, const Vec2& centre, double radius) {
  const Vec2 offset = origin - centre;
  const double b = offset.dot(dir);
  const double c = offset.squaredNorm() - radius * radius;
  if (c < 0) return -1;  // starts inside
  const double disc = b * b - c;
  if (disc < 0) return -1;
  const double t = -b - std::sqrt(disc);
  return t >= 0 ? t : -1;
}

bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto onSegment = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return (closestOnSegment(r, p, q) - r).squaredNorm() < 1e-24;
  };
  return onSegment(a, b, c) || onSegment(a, b, d) || onSegment(c, d, a) || onSegment(c, d, b);
}

Vec2 closestOnSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 edge = b - a;
  const double length2 = edge.squaredNorm();
  if (length2 == 0) return a;
  const double t = std::clamp((p - a).dot(edge) / length2, 0.0, 1.0);
  return a + t * edge;
}

}  // namespace swarmsim::world
