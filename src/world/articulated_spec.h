#pragma once
// A body of links and joints as its URDF says, for the world to build as
// Bullet rigid bodies and joints (articulated_body.h): plain figures, no
// physics engine. The model loader fills it (robots/articulated_derivation.cpp);
// docs/models.md says what each URDF element becomes.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "world/geometry.h"

namespace swarmsim::world {

// One collision element of a link.
struct CollisionShape {
  enum class Kind { box, cylinder, sphere, convex_hull };
  Kind kind = Kind::box;
  Vec3 size{0, 0, 0};  // box: full extents; cylinder: radius, -, length (along z); sphere: radius, -, -
  std::vector<Vec3> points;  // convex_hull: its points, scaled, in the shape's frame
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link's frame
};

// A rigid part: a URDF link with the links fixed to it merged in.
struct ArticulatedLink {
  std::string name;  // the URDF link's
  double mass = 0;   // kg; 0 only for a root fixed to the world
  // Its centre of mass and principal axes in the link's frame, and the
  // principal moments there.
  Eigen::Isometry3d inertial = Eigen::Isometry3d::Identity();
  Vec3 inertia{0, 0, 0};  // kg m^2
  std::vector<CollisionShape> collisions;
  double friction = 1.0;  // with what it touches (<contact><lateral_friction>)
  // Its frame in the root link's frame with every joint at 0.
  Eigen::Isometry3d at_rest = Eigen::Isometry3d::Identity();
  // The URDF links it is made of (its own first), each's frame in its frame.
  std::vector<std::pair<std::string, Eigen::Isometry3d>> urdf_links;
};

struct ArticulatedJoint {
  enum class Kind { revolute, continuous, prismatic };
  std::string name;  // the URDF joint's
  Kind kind = Kind::revolute;
  std::size_t parent = 0, child = 0;  // links
  // The joint's frame in the parent link's frame (the child link's frame
  // at 0), and its axis there, a unit vector.
  Eigen::Isometry3d in_parent = Eigen::Isometry3d::Identity();
  Vec3 axis{1, 0, 0};
  double lower = 0, upper = 0;  // rad or m; continuous: none
  double effort = 0;            // N m or N: the motor's limit
  double velocity = 0;          // rad/s or m/s: the motor's limit
  double damping = 0;           // N m per rad/s, or N per m/s
  double friction = 0;          // N m or N, opposing motion
};

// A tyre that rolls about an axle through its link's origin: the middle of
// its tread on the axle, and its radius.
struct TyreShape {
  Vec3 middle{0, 0, 0};  // in the link's frame
  double rim = 0;        // m
};

// The tyre one collision makes about unit `axis` (the link's joint's, in its
// frame): a cylinder about the axle, a ball on it, a mesh's hull about it;
// nullopt for anything else, which cannot roll.
inline std::optional<TyreShape> tyreOf(const CollisionShape& c, const Vec3& axis) {
  const Vec3 centre = c.origin.translation();
  const Vec3 on_axle = axis * centre.dot(axis);
  const bool centred = (centre - on_axle).norm() < 1e-6;
  switch (c.kind) {
    case CollisionShape::Kind::cylinder:
      if (!centred || std::abs((c.origin.rotation() * Vec3::UnitZ()).dot(axis)) < 0.999) return std::nullopt;
      return TyreShape{on_axle, c.size.x()};
    case CollisionShape::Kind::sphere:
      if (!centred) return std::nullopt;
      return TyreShape{on_axle, c.size.x()};
    case CollisionShape::Kind::convex_hull: {
      double rim = 0, low = INFINITY, high = -INFINITY;
      for (const Vec3& point : c.points) {
        const Vec3 p = c.origin * point;
        const double along = p.dot(axis);
        low = std::min(low, along);
        high = std::max(high, along);
        rim = std::max(rim, (p - along * axis).norm());
      }
      if (c.points.empty()) return std::nullopt;
      return TyreShape{axis * (low + high) / 2, rim};
    }
    case CollisionShape::Kind::box:
      break;
  }
  return std::nullopt;
}

// A wheel the differential drive turns: its joint, +1 when the joint's
// positive direction rolls the robot forwards, and the rim's radius.
struct DrivenWheel {
  std::size_t joint = 0;
  double sign = 1;
  double radius = 0;  // m
};

struct ArticulatedSpec {
  std::vector<ArticulatedLink> links;    // [0] the root; parents before children
  std::vector<ArticulatedJoint> joints;  // each joint's child link is links[joint + 1]
  bool fixed_base = false;               // the root is fixed to the world where it is added
  // The root's frame above the body's lowest point with every joint at 0
  // (m): where the body stands on the floor.
  double root_height = 0;
  std::vector<DrivenWheel> left_wheels, right_wheels;  // none: no differential drive

  // The joint of that name, or joints.size().
  std::size_t joint(const std::string& name) const {
    std::size_t k = 0;
    while (k < joints.size() && joints[k].name != name) ++k;
    return k;
  }
};

}  // namespace swarmsim::world
