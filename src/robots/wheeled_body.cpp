// A wheeled body: the differential_drive declaration and the two wheels it
// names, the body itself the root link's collision cylinder (the footprint).
#include <optional>
#include <string>

#include "control/device_types.h"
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

void deriveWheels(BodyDerivation& body, const DeviceDeclaration& drive, const Geometry* footprint) {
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

}  // namespace

extern const Locomotion kWheeledBody{.actuator = device_types::kDifferentialDrive,
                                     .moves = "drives",
                                     .body = "a wheeled body",
                                     .parts = {},
                                     .readers = {},
                                     .derive = deriveWheels};

}  // namespace swarmsim::robots
