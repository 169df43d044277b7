#pragma once
// A robot model as its URDF file describes it: links with inertia and
// collision/visual geometry, joints, and the sensors and actuators declared
// in the file's <swarmsim> extension block. Parsed once, immutable, shared by
// every run and every robot of that model.
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/result.h"
#include "control/colour.h"
#include "control/params.h"
#include "world/body_spec.h"

namespace swarmsim::robots {

using world::Vec3;

struct Pose3 {
  Vec3 position{0, 0, 0};
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(position);
    t.rotate(orientation);
    return t;
  }
};

// Triangles of a mesh file, in the mesh's own units times its URDF scale.
struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle
};

struct Shape {
  enum class Kind { box, cylinder, sphere, mesh };
  Kind kind = Kind::box;
  Vec3 box_size{0, 0, 0};     // full extents (m), box
  double radius = 0;          // m, cylinder and sphere
  double length = 0;          // m, cylinder (along its local z)
  std::string mesh_file;      // resolved absolute path, mesh
  Vec3 mesh_scale{1, 1, 1};
  std::shared_ptr<const Mesh> mesh;  // loaded with assimp, mesh
};

struct Geometry {
  Shape shape;
  Pose3 origin;  // in the link frame
  float rgba[4] = {0.7f, 0.7f, 0.7f, 1.0f};
  std::string material;  // "led_ring": videos show the robot's LED colour here
};

struct Link {
  std::string name;
  double mass = 0;                    // kg
  Pose3 inertial_origin;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, about the inertial origin
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
  // Its contacts' friction coefficient (<contact><lateral_friction>); NaN:
  // not given.
  double friction = std::numeric_limits<double>::quiet_NaN();
};

struct Joint {
  enum class Kind { fixed, continuous, revolute, prismatic, floating, planar };
  std::string name;
  Kind kind = Kind::fixed;
  std::string parent, child;
  Pose3 origin;             // child frame in the parent link frame
  Vec3 axis{1, 0, 0};
  double lower = 0, upper = 0;  // rad or m (revolute, prismatic)
  double effort = 0;            // N m or N, 0 = none given
  double velocity = 0;          // rad/s or m/s, 0 = none given
  double damping = 0, friction = 0;  // <dynamics>: N m s/rad (N s/m) and N m (N)
};

// Where a sensor sits whose declaration names a link (link="..."): that
// link's frame, fixed on part `part` of the body: 0, the body itself (its
// frame the centre of its bottom, as World::position); k, an articulated
// body's part k (World::movingLink(k - 1)).
struct SensorMount {
  std::size_t part = 0;
  Pose3 in_part;
};

// A sensor or actuator as declared in the model, e.g.
// <sensor type="proximity_ring" count="24" range="0.15" height="0.06"/>.
struct DeviceDeclaration {
  std::string type;
  std::vector<ParamEntry> params;  // the element's attributes except "type" (and "noise")
  SourceLocation where;
  // A sensor's own relative noise (its "noise" attribute), in place of the
  // scenario's sensor_noise; NaN: the scenario's.
  double noise = std::numeric_limits<double>::quiet_NaN();
  std::optional<SensorMount> mount;  // a sensor on a link: where
};

// A link that the world moves as a body of its own (world::World::movingLink).
struct MovingLink {
  std::string link;  // the URDF link
  // The world's frame of it (World::movingLink) in the link's frame: where
  // the world has the link's origin and axes, e.g. a hand's centre.
  Pose3 frame;
};

struct RobotModel {
  std::string name;  // the URDF robot name
  std::string file;  // absolute path of the URDF
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::string root_link;
  std::vector<DeviceDeclaration> sensors;
  std::vector<DeviceDeclaration> actuators;
  // The differential-drive body derived from the links, joints and the
  // differential_drive actuator; level_of_detail is left to the scenario.
  world::BodySpec body;
  // The links the world moves, in World::movingLink's order (the arms: the
  // nose's, the left and right hand joints' child links); none for a rigid
  // robot.
  std::vector<MovingLink> moving_links;

  const Link* link(std::string_view name) const;
  const Joint* joint(std::string_view name) const;
};

}  // namespace swarmsim::robots
