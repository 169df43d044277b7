// A wheeled body: the differential_drive declaration and the wheels it
// names. Its body is either the links and joints the URDF gives, the wheels
// driven (body="links"), or the foot-bot's tuned model: the root link's
// collision cylinder over two treels (body="treels").
#include <cmath>
#include <optional>
#include <string>

#include "control/device_types.h"
#include "robots/articulated_derivation.h"
#include "robots/body_derivation.h"
#include "robots/device_declarations.h"

namespace swarmsim::robots {
namespace {

// What the body model needs from one wheel; both wheels must agree.
struct WheelSpec {
  double radius, width, mass, effort;
  double velocity;  // rad/s, the motor's no-load speed; 0 = not given
  friend bool operator==(const WheelSpec&, const WheelSpec&) = default;
};

struct Wheel {
  WheelSpec spec;
  Vec3 position;  // of the joint, in the root link frame
};

std::optional<Wheel> wheel(BodyDerivation& body, const DeviceDeclaration& drive,
                           const std::string& key_name) {
  const std::string name = body.actuatorParam(drive, key_name);
  const Joint* joint = body.model().joint(name);
  if (!joint) {
    body.error(attribute(drive, key_name), "differential_drive: no joint named '" + name + "'");
    return std::nullopt;
  }
  if (joint->kind != Joint::Kind::continuous && joint->kind != Joint::Kind::revolute) {
    body.error(body.joint(name), "wheel joint '" + name + "' must be continuous or revolute");
    return std::nullopt;
  }
  if (joint->effort <= 0) {
    body.error(body.joint(name),
               "wheel joint '" + name + "' needs <limit effort=\"...\"> (N m): the motor torque");
    return std::nullopt;
  }
  const Link& link = *body.model().link(joint->child);
  const Geometry* tyre = largest(link.collisions, Shape::Kind::cylinder);
  if (!tyre) {
    body.error(body.link(link.name), "wheel link '" + link.name + "' needs a collision cylinder");
    return std::nullopt;
  }
  return Wheel{{tyre->shape.radius, tyre->shape.length, link.mass, joint->effort, joint->velocity},
               body.poseInRoot(*joint).translation()};
}

// What both levels of detail need of a wheeled body to be physical.
void checkBody(BodyDerivation& body, const DeviceDeclaration& drive) {
  const world::BodySpec& b = body.model().body;
  if (b.wheel_separation < 1e-3)
    return body.error(attribute(drive, "right_joint"),
                      "differential_drive: the wheels are " + formatNumber(b.wheel_separation) +
                          " m apart; they need to be apart to steer");
  if (b.wheel_separation / 2 + b.wheel_width / 2 > b.radius)
    body.error(attribute(drive, "right_joint"),
               "differential_drive: the wheels reach " +
                   formatNumber(b.wheel_separation / 2 + b.wheel_width / 2) +
                   " m from the centre, outside the body's " + formatNumber(b.radius) +
                   " m radius");
  if (b.height <= b.wheel_radius)
    body.error(attribute(drive, "right_joint"),
               "differential_drive: the body is no taller than its wheels' radius");
}

void deriveTreels(BodyDerivation& body, const DeviceDeclaration& drive, const Geometry* footprint) {
  const std::string& root = body.model().root_link;
  if (!footprint)
    return body.error(body.link(root), "root link '" + root +
                                           "' needs a collision cylinder: the body of the "
                                           "differential_drive");
  if (body.actuatorParam(drive, "left_joint") == body.actuatorParam(drive, "right_joint"))
    return body.error(attribute(drive, "right_joint"),
                      "differential_drive: left and right wheel are the same joint");
  const auto left = wheel(body, drive, "left_joint");
  const auto right = wheel(body, drive, "right_joint");
  if (!left || !right) return;
  if (!(left->spec == right->spec))
    return body.error(
        attribute(drive, "right_joint"),
        "differential_drive: the two wheels differ (collision cylinder, mass, effort or velocity); "
        "the body model needs identical wheels");
  world::BodySpec& spec = body.model().body;
  spec.wheel_radius = left->spec.radius;
  spec.wheel_width = left->spec.width;
  spec.wheel_mass = left->spec.mass;
  spec.max_wheel_torque = left->spec.effort;
  spec.wheel_separation = (left->position - right->position).norm();
  if (const auto max_speed = parseNumber(body.actuatorParam(drive, "max_speed")))
    spec.max_wheel_speed = *max_speed;
  else
    body.error(attribute(drive, "max_speed"), "differential_drive needs max_speed (m/s)");
  // The joint's velocity limit is the motor's no-load speed: its torque
  // falls to 0 there. None given: an ideal motor, full torque at any speed.
  if (left->spec.velocity > 0) {
    spec.no_load_wheel_speed = left->spec.velocity * spec.wheel_radius;
    if (spec.no_load_wheel_speed <= spec.max_wheel_speed)
      body.error(body.joint(body.actuatorParam(drive, "left_joint")),
                 "wheel joint velocity " + formatNumber(left->spec.velocity) +
                     " rad/s (the motor's no-load speed) must exceed max_speed / wheel radius = " +
                     formatNumber(spec.max_wheel_speed / spec.wheel_radius) + " rad/s");
  }
  checkBody(body, drive);
}

// g, for the default wheel torque.
constexpr double kGravity = 9.81;
// A wheel joint with no <limit effort>: all wheels together push with half
// the robot's weight, what rubber on a floor (friction about 0.5) carries.
constexpr double kDefaultTraction = 0.5;

// The body the links make, its wheels the joints the drive names on each
// side (several a side: skid steering).
void deriveLinks(BodyDerivation& body, const DeviceDeclaration& drive) {
  world::ArticulatedSpec* spec = deriveArticulated(body);
  if (!spec) return;
  world::BodySpec& out = body.model().body;
  std::vector<std::string> sides[2] = {jointNames(body.actuatorParam(drive, "left_joint")),
                                       jointNames(body.actuatorParam(drive, "right_joint"))};
  double radius_sum = 0, y_sum[2] = {0, 0};
  std::size_t count = 0;
  for (int side = 0; side < 2; ++side) {
    const std::string key = side == 0 ? "left_joint" : "right_joint";
    if (sides[side].empty()) body.error(attribute(drive, key), "differential_drive: " + key + " names no joint");
    for (const std::string& name : sides[side]) {
      const std::size_t k = spec->joint(name);
      const Joint* urdf = body.model().joint(name);
      if (!urdf || k == spec->joints.size() ||
          spec->joints[k].kind == world::ArticulatedJoint::Kind::prismatic) {
        body.error(attribute(drive, key), "differential_drive: '" + name +
                                              "' is not a continuous or revolute joint of this model");
        continue;
      }
      world::ArticulatedJoint& joint = spec->joints[k];
      const world::ArticulatedLink& wheel = spec->links[joint.child];
      const Eigen::Isometry3d frame = spec->links[joint.parent].at_rest * joint.in_parent;
      const Vec3 axis = frame.rotation() * joint.axis;
      // Turning about +y rolls a wheel forwards (+x).
      if (std::abs(axis.y()) < 0.7) {
        body.error(body.joint(name), "wheel joint '" + name +
                                         "' does not turn about the robot's left-right axis (y): its axis is " +
                                         formatNumber(axis.x()) + " " + formatNumber(axis.y()) + " " +
                                         formatNumber(axis.z()) + " in the root link's frame");
        continue;
      }
      const auto tyre = wheel.collisions.size() == 1 ? world::tyreOf(wheel.collisions.front(), joint.axis)
                                                     : std::nullopt;
      if (!tyre) {
        body.error(body.link(wheel.name), "wheel link '" + wheel.name +
                                              "' needs one collision that rolls about its joint's axis: a "
                                              "cylinder about it, a sphere or a mesh centred on it");
        continue;
      }
      const double rim = tyre->rim;
      auto& wheels = side == 0 ? spec->left_wheels : spec->right_wheels;
      wheels.push_back({k, axis.y() > 0 ? 1.0 : -1.0, rim});
      radius_sum += rim;
      y_sum[side] += frame.translation().y();
      ++count;
    }
  }
  if (!body.errors().empty()) return;
  const double wheel_count = static_cast<double>(count);
  const double default_torque = kDefaultTraction * out.mass * kGravity * (radius_sum / wheel_count) / wheel_count;
  for (auto* wheels : {&spec->left_wheels, &spec->right_wheels})
    for (const world::DrivenWheel& w : *wheels)
      if (!(spec->joints[w.joint].effort > 0)) spec->joints[w.joint].effort = default_torque;
  out.wheel_radius = radius_sum / wheel_count;
  out.wheel_separation = y_sum[0] / static_cast<double>(sides[0].size()) -
                         y_sum[1] / static_cast<double>(sides[1].size());
  out.max_wheel_torque = spec->joints[spec->left_wheels.front().joint].effort;
  if (const auto max_speed = parseNumber(body.actuatorParam(drive, "max_speed")))
    out.max_wheel_speed = *max_speed;
  if (out.wheel_separation < 1e-3)
    body.error(attribute(drive, "right_joint"),
               "differential_drive: the left wheels are not left of the right ones (+y is left)");
}

void deriveWheels(BodyDerivation& body, const DeviceDeclaration& drive, const Geometry* footprint) {
  const std::string kind = body.actuatorParam(drive, "body");
  if (kind == "treels") return deriveTreels(body, drive, footprint);
  if (kind == "links") return deriveLinks(body, drive);
  body.error(attribute(drive, "body"), "differential_drive: body is 'links' (the URDF's links and joints) or "
                                       "'treels' (the foot-bot's tuned body), not '" + kind + "'");
}

}  // namespace

extern const Locomotion kWheeledBody{.actuator = device_types::kDifferentialDrive,
                                     .moves = "drives",
                                     .body = "a wheeled body",
                                     .parts = {},
                                     .readers = {},
                                     .derive = deriveWheels};

}  // namespace swarmsim::robots
