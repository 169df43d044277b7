// A climbing body: the rope_launcher, fans and arms declarations, the root
// link's inertia about its centre of mass, and its shape: a round base (the
// footprint) from the floor up, under a box-shaped upper body; the arms from
// the joints their declaration names.
#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>

#include "control/device_types.h"
#include "robots/body_derivation.h"
#include "robots/device_declarations.h"

namespace swarmsim::robots {
namespace {

namespace types = device_types;

// Devices that read or drive a climbing body's parts.
constexpr std::array kParts = {types::kRope, types::kFans, types::kArms, types::kArmEncoders};
constexpr std::array kReaders = {SensorOfActuator{types::kArmEncoders, types::kArms},
                                 SensorOfActuator{types::kArmCamera, types::kArms}};

// A unit vector as "(x y z)", to a millionth: a turned axis reads (0 1 0),
// not (6.123233996e-17 1 0).
std::string formatDirection(const Vec3& v) {
  const auto rounded = [](double x) { return formatNumber(std::round(x * 1e6) / 1e6 + 0.0); };
  return "(" + rounded(v.x()) + " " + rounded(v.y()) + " " + rounded(v.z()) + ")";
}

// What the arms model needs from one arm; both arms must agree, mirrored.
struct ArmSide {
  Vec3 hand;                       // the hand's centre in the root frame, the arm at 0
  double lower, upper;             // m, the arm joint's limits
  double speed, force;             // the arm joint's motor: m/s, N
  double hand_speed, hand_torque;  // the hand joint's motor: rad/s, N m
  double hand_mass;
  Vec3 hand_size;
  friend bool operator==(const ArmSide&, const ArmSide&) = default;
};

class Arms {
 public:
  Arms(BodyDerivation& body, const DeviceDeclaration& arms) : body_(body), arms_(arms) {}

  // The arms: the claws from the declaration, the rest from the joints it
  // names: a revolute nose, prismatic arms on the nose's link, revolute or
  // continuous hands on the arms' links, all about or along the body's
  // forward axis (x). Their limits are the motors' ranges, speeds and forces.
  void derive() {
    using Kind = Joint::Kind;
    const Joint* nose = armJoint("nose_joint", {Kind::revolute}, "revolute");
    const Joint* left_arm = armJoint("left_arm_joint", {Kind::prismatic}, "prismatic");
    const Joint* right_arm = armJoint("right_arm_joint", {Kind::prismatic}, "prismatic");
    const Joint* left_hand =
        armJoint("left_hand_joint", {Kind::revolute, Kind::continuous}, "revolute or continuous");
    const Joint* right_hand =
        armJoint("right_hand_joint", {Kind::revolute, Kind::continuous}, "revolute or continuous");
    if (!nose || !left_arm || !right_arm || !left_hand || !right_hand) return;
    // All four are checked, so that every joint out of place is reported.
    const bool hung[] = {hangsFrom(*left_arm, *nose, "the nose's"),
                         hangsFrom(*right_arm, *nose, "the nose's"),
                         hangsFrom(*left_hand, *left_arm, "its arm's"),
                         hangsFrom(*right_hand, *right_arm, "its arm's")};
    if (!std::ranges::all_of(hung, [](bool h) { return h; })) return;
    if (!(nose->upper > 0) || nose->lower != -nose->upper)
      return body_.error(body_.joint(nose->name),
                         "arms: the nose joint '" + nose->name +
                             "' needs limits lower = -upper: the nose turns as far either way");
    const auto left = armSide(*left_arm, *left_hand);
    const auto right = armSide(*right_arm, *right_hand);
    if (!left || !right) return;
    ArmSide mirrored = *right;
    mirrored.hand.y() = -mirrored.hand.y();
    if (!(*left == mirrored))
      return body_.error(attribute(arms_, "right_arm_joint"),
                         "arms: the two arms differ (joint limits, hand mass or collision box, or "
                         "places not mirrored about the body's axis); the arms model needs "
                         "identical arms");
    if (!(left->hand.y() > 0))
      return body_.error(attribute(arms_, "left_arm_joint"),
                         "arms: the left hand is at y = " + formatNumber(left->hand.y()) +
                             " m; it must be on the body's left (y > 0)");
    const double nose_height = body_.poseInRoot(*nose).translation().z();
    if (std::abs(left->hand.z() - nose_height) > 1e-6)
      return body_.error(body_.joint(left_hand->name),
                         "arms: the hands' centres are at " + formatNumber(left->hand.z()) +
                             " m; the arms model puts them at the nose's height, " +
                             formatNumber(nose_height) + " m");
    RobotModel& model = body_.model();
    world::ArmsSpec& spec = model.body.climbing.arms;
    spec = armsSpec(arms_.params);
    spec.nose_height = nose_height;
    spec.arm_spacing = 2 * left->hand.y();
    spec.min_reach = left->hand.x() + left->lower;
    spec.max_reach = left->hand.x() + left->upper;
    spec.nose_range = nose->upper;
    spec.nose_speed = nose->velocity;
    spec.nose_torque = nose->effort;
    spec.arm_speed = left->speed;
    spec.arm_force = left->force;
    spec.hand_speed = left->hand_speed;
    spec.hand_torque = left->hand_torque;
    spec.hand_mass = left->hand_mass;
    spec.hand_size = left->hand_size;
    // The arms model mounts the nose's axis at the upper body's front face
    // and moves the hands by their centres, all with the body's axes.
    const double front = model.body.climbing.body_depth / 2;
    model.moving_links = {movingLink(*nose, Vec3(front, 0, nose_height)),
                          movingLink(*left_hand, left->hand), movingLink(*right_hand, right->hand)};
  }

 private:
  // `joint`'s child link, which the world moves with a frame whose origin
  // is `origin` (root frame, every joint at 0), its axes the body's.
  MovingLink movingLink(const Joint& joint, const Vec3& origin) const {
    const Eigen::Isometry3d frame =
        body_.poseInRoot(joint).inverse() * Eigen::Translation3d(origin);
    return {joint.child, {frame.translation(), Eigen::Quaterniond(frame.linear())}};
  }

  // The joint the arms declaration names under `key`, of one of `kinds`, with
  // its axis along the body's x and its motor's limits; nullptr after an
  // error.
  const Joint* armJoint(const std::string& key, std::initializer_list<Joint::Kind> kinds,
                        const std::string& kind_names) {
    const std::string name = body_.actuatorParam(arms_, key);
    const Joint* joint = body_.model().joint(name);
    if (!joint) {
      body_.error(attribute(arms_, key), name.empty()
                                             ? "arms needs " + key + ": the URDF joint it drives"
                                             : "arms: no joint named '" + name + "' (" + key + ")");
      return nullptr;
    }
    const SourceLocation& element = body_.joint(name);
    if (std::find(kinds.begin(), kinds.end(), joint->kind) == kinds.end()) {
      body_.error(element, "arms: joint '" + name + "' (" + key + ") must be " + kind_names);
      return nullptr;
    }
    const Vec3 axis = body_.poseInRoot(*joint).linear() * joint->axis.normalized();
    if (!(axis.dot(Vec3::UnitX()) > 1 - 1e-6)) {
      body_.error(element, "arms: joint '" + name + "' has its axis along " +
                               formatDirection(axis) +
                               " in the body's frame; the arms model needs it along x (1 0 0)");
      return nullptr;
    }
    if (!(joint->effort > 0 && joint->velocity > 0)) {
      body_.error(element, "arms: joint '" + name +
                               "' needs <limit effort=\"...\" velocity=\"...\">: its motor's force "
                               "or torque, and speed");
      return nullptr;
    }
    return joint;
  }

  // True when `joint` hangs from `parent`'s child link (`whose` names it).
  bool hangsFrom(const Joint& joint, const Joint& parent, const std::string& whose) {
    if (joint.parent == parent.child) return true;
    body_.error(body_.joint(joint.name), "arms: joint '" + joint.name + "' must hang from " +
                                             whose + " link '" + parent.child + "', not '" +
                                             joint.parent + "'");
    return false;
  }

  // One arm's joints and hand, to compare with the other's; nullopt after an
  // error.
  std::optional<ArmSide> armSide(const Joint& arm, const Joint& hand) {
    const Link& link = *body_.model().link(hand.child);
    const Geometry* box = largest(link.collisions, Shape::Kind::box);
    if (!box || !(link.mass > 0)) {
      body_.error(body_.link(link.name),
                  "arms: hand link '" + link.name + "' needs a collision box and a mass: the hand");
      return std::nullopt;
    }
    return ArmSide{body_.poseInRoot(hand) * box->origin.position,
                   arm.lower,
                   arm.upper,
                   arm.velocity,
                   arm.effort,
                   hand.velocity,
                   hand.effort,
                   link.mass,
                   box->shape.box_size};
  }

  BodyDerivation& body_;
  const DeviceDeclaration& arms_;
};

void deriveClimbing(BodyDerivation& derivation, const DeviceDeclaration& launcher,
                    const Geometry* base) {
  RobotModel& model = derivation.model();
  world::BodySpec& body = model.body;
  world::ClimbingSpec& spec = body.climbing;
  spec = climbingSpec(launcher.params);
  if (const auto* fans = derivation.actuator(types::kFans))
    climbingFans(fans->params, spec);
  else
    spec.fan_torque = 0;  // no fans turn it
  if (const auto mass = derivation.rigidMass(types::kRopeLauncher, "climbing body")) {
    spec.inertia = mass->inertia;
    spec.centre_height = mass->centre_height;
  }
  const Geometry* upper = largest(model.link(model.root_link)->collisions, Shape::Kind::box);
  constexpr double kFit = 1e-3;  // m
  if (!base || !upper || std::abs(base->origin.position.z() - base->shape.length / 2) > kFit ||
      upper->origin.position.head<2>().norm() > kFit ||
      !upper->origin.orientation.isApprox(Eigen::Quaterniond::Identity()) ||
      std::abs(upper->origin.position.z() - upper->shape.box_size.z() / 2 - body.height) > kFit)
    return derivation.error(
        derivation.link(model.root_link),
        "rope_launcher: root link '" + model.root_link +
            "' needs the climbing body's collision shapes: a cylinder from the floor up (the base) "
            "and an upright box centred on its axis standing on it (the upper body)");
  spec.base_height = body.height;  // the base's top, from the footprint
  spec.body_depth = upper->shape.box_size.x();
  spec.body_width = upper->shape.box_size.y();
  body.height = upper->origin.position.z() + upper->shape.box_size.z() / 2;
  if (const auto* arms = derivation.actuator(types::kArms)) Arms(derivation, *arms).derive();
}

}  // namespace

extern const Locomotion kClimbingBody{.actuator = types::kRopeLauncher,
                                      .moves = "climbs",
                                      .body = "a climbing body",
                                      .parts = kParts,
                                      .readers = kReaders,
                                      .derive = deriveClimbing};

}  // namespace swarmsim::robots
