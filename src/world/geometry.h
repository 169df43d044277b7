#pragma once
// Planar and 3D geometry in SI units, Z up. No physics engine types here.
#include <Eigen/Core>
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

// The point where the ray origin + t * dir (|dir| = 1) first meets the
// segment a-b, as t >= 0; negative when it misses.
double raySegment(const Vec2& origin, const Vec2& dir, const Vec2& a, const Vec2& b);
// The first t >= 0 where the ray meets the circle; negative when it misses
// or starts inside.
double rayCircle(const Vec2& origin, const Vec2& dir, const Vec2& centre, double radius);
bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
// Closest point to p on segment a-b.
Vec2 closestOnSegment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace swarmsim::world
