#pragma once
// Planar and 3D geometry in SI units, Z up. No physics engine types here.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace swarmsim::world {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// A pose on the floor: position (m) and heading (rad, CCW from +x).
struct Pose2 {
  double x = 0, y = 0, yaw = 0;
};

struct Box2 {
  Vec2 min{0, 0}, max{0, 0};
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  bool overlaps(const Box2& o) const {
    return min.x() <= o.max.x() && o.min.x() <= max.x() && min.y() <= o.max.y() &&
           o.min.y() <= max.y();
  }
};

// A simple polygon (counter-clockwise or clockwise, not self-intersecting).
struct Polygon {
  std::vector<Vec2> points;

  bool contains(const Vec2& p) const;  // boundary counts as inside
  double area() const;                 // m^2, always >= 0
  Box2 bounds() const;
  bool isSimple() const;               // no self-intersections, >= 3 points
  // Distance from p to the nearest edge (m).
  double distanceToBoundary(const Vec2& p) const;

  static Polygon rectangle(Vec2 min, Vec2 max);
};

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The first t >= 0 where the ray origin + t * dir (|dir| = 1) meets the
// segment a-b; negative when it misses. Inline: sensors call it per ray.
inline double raySegment(const Vec2& origin, const Vec2& dir, const Vec2& a, const Vec2& b) {
  const Vec2 edge = b - a;
  const double denom = cross(dir, edge);
  if (std::abs(denom) < 1e-15) return -1;
  const Vec2 offset = a - origin;
  const double t = cross(offset, edge) / denom;
  const double u = cross(offset, dir) / denom;
  return (t >= 0 && u >= 0 && u <= 1) ? t : -1;
}

// The first t >= 0 where the ray meets the circle; negative when it misses
// or starts inside.
inline double rayCircle(const Vec2& origin, const Vec2& dir, const Vec2& centre, double radius) {
  const Vec2 offset = origin - centre;
  const double b = offset.dot(dir);
  const double c = offset.squaredNorm() - radius * radius;
  if (c < 0 || b > 0) return -1;  // starts inside, or points away
  const double disc = b * b - c;
  if (disc < 0) return -1;
  return -b - std::sqrt(disc);
}

// Closest point to p on segment a-b.
inline Vec2 closestOnSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 edge = b - a;
  const double length2 = edge.squaredNorm();
  if (length2 == 0) return a;
  const double t = std::clamp((p - a).dot(edge) / length2, 0.0, 1.0);
  return a + t * edge;
}

bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

}  // namespace swarmsim::world
