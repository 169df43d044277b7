#pragma once
// A body of links and joints as its URDF says, for the world to build as
// Bullet rigid bodies and joints (articulated_body.h): plain figures, no
// physics engine. The model loader fills it (robots/articulated_derivation.cpp);
// docs/models.md says what each URDF element becomes.
#include <Eigen/Geometry>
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
