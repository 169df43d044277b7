#include "robots/body_derivation.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "control/device_types.h"
#include "robots/articulated_derivation.h"
#include "robots/device_declarations.h"
#include "robots/sensor_mounts.h"

namespace swarmsim::robots {

// Every kind of locomotion, each defined in its own file: a new kind is its
// file and its name on these two lines. In this order the kinds' checks run
// and errors list them.
extern const Locomotion kWheeledBody, kFlyingBody, kClimbingBody;
constexpr const Locomotion* kLocomotions[] = {&kWheeledBody, &kFlyingBody, &kClimbingBody};

namespace {

namespace types = device_types;

class Derivation : public BodyDerivation {
 public:
  using BodyDerivation::BodyDerivation;

  void run() {
    world::BodySpec& body = model().body;
    body.mass = 0;
    for (const auto& link : model().links) body.mass += link.mass;
    const Geometry* footprint =
        largest(model().link(model().root_link)->collisions, Shape::Kind::cylinder);
    if (footprint) {
      body.radius = footprint->shape.radius;
      // The root frame is on the floor, so the cylinder's top is the height.
      body.height = footprint->origin.position.z() + footprint->shape.length / 2;
    }
    deriveGripping();
    for (const Locomotion* kind : kLocomotions) requireBody(*kind);
    for (const Locomotion* kind : kLocomotions)
      for (const SensorOfActuator& reader : kind->readers)
        needsActuator(reader.sensor, reader.actuator);
    const auto [kind, declaration] = locomotion();
    if (kind) kind->derive(*this, *declaration, footprint);
    // A model that neither drives, flies nor climbs but has joints is what
    // its links and joints make: never one rigid body whose joints stay put.
    else if (std::ranges::any_of(model().joints, [](const Joint& j) { return j.kind != Joint::Kind::fixed; }))
      deriveArticulated(*this);
    checkJointDevices(*this);
    mountSensors(*this);
    if (model().body.articulated)
      for (const auto* part : {sensor(types::kGrippableRing), actuator(types::kGripper)})
        if (part)
          error(part->where, part->type + " is part of the foot-bot's tuned body: it needs "
                             "<actuator type=\"differential_drive\" body=\"treels\">");
  }

 private:
  // The gripper and the ring are parts of the body: the world makes the
  // grips, the devices only drive and read them.
  void deriveGripping() {
    world::BodySpec& body = model().body;
    if (const auto* ring = sensor(types::kGrippableRing)) body.ring = grippableRing(ring->params);
    needsActuator(types::kGripper, types::kGripper);
    const auto* gripper = actuator(types::kGripper);
    if (!gripper) return;
    body.gripper = gripperSpec(gripper->params);
    if (body.gripper.reach <= body.radius)
      error(attribute(*gripper, "reach"),
            "gripper: the jaw at " + formatNumber(body.gripper.reach) +
                " m from the axis is inside the body's " + formatNumber(body.radius) + " m radius");
    if (body.gripper.height > body.height)
      error(attribute(*gripper, "height"),
            "gripper: the jaw at " + formatNumber(body.gripper.height) +
                " m is above the body's top at " + formatNumber(body.height) + " m");
  }

  // Parts of a body of that kind need the actuator that makes the body one.
  void requireBody(const Locomotion& kind) {
    if (actuator(kind.actuator)) return;
    for (const auto* devices : {&model().sensors, &model().actuators})
      for (const auto& device : *devices)
        if (std::ranges::find(kind.parts, device.type) != kind.parts.end())
          error(device.where, device.type + " needs <actuator type=\"" +
                                  std::string(kind.actuator) + "\">: it is part of " +
                                  std::string(kind.body));
  }

  // A sensor that reads what an actuator declares.
  void needsActuator(std::string_view sensor_type, std::string_view actuator_type) {
    if (const auto* reader = sensor(sensor_type); reader && !actuator(actuator_type))
      error(reader->where, "the " + std::string(sensor_type) + " sensor needs <actuator type=\"" +
                               std::string(actuator_type) + "\"> to read");
  }

  // How the robot moves and the declaration that says so; none when it
  // does not. A robot drives, flies or climbs: the second of those declared
  // is an error (and none is returned).
  std::pair<const Locomotion*, const DeviceDeclaration*> locomotion() {
    std::pair<const Locomotion*, const DeviceDeclaration*> first{};
    for (const auto& device : model().actuators) {
      const auto kind = std::ranges::find(kLocomotions, device.type, &Locomotion::actuator);
      if (kind == std::end(kLocomotions)) continue;
      if (first.first) {
        error(device.where, device.type + ": a robot either " + ways() +
                                "; this one also declares " + first.second->type);
        return {};
      }
      first = {*kind, &device};
    }
    return first;
  }

  // "drives, flies or climbs"
  static std::string ways() {
    std::string out(kLocomotions[0]->moves);
    for (std::size_t k = 1; k < std::size(kLocomotions); ++k)
      out += std::string(k + 1 < std::size(kLocomotions) ? ", " : " or ") +
             std::string(kLocomotions[k]->moves);
    return out;
  }
};

const DeviceDeclaration* declared(const std::vector<DeviceDeclaration>& devices,
                                  std::string_view type) {
  const auto it = std::ranges::find(devices, type, &DeviceDeclaration::type);
  return it == devices.end() ? nullptr : &*it;
}

}  // namespace

Diagnostics deriveBody(ModelFile& file, const DeviceRegistries& devices) {
  Derivation derivation(file, devices);
  derivation.run();
  return std::move(derivation.errors());
}

const DeviceDeclaration* BodyDerivation::sensor(std::string_view type) const {
  return declared(model().sensors, type);
}

const DeviceDeclaration* BodyDerivation::actuator(std::string_view type) const {
  return declared(model().actuators, type);
}

std::string BodyDerivation::actuatorParam(const DeviceDeclaration& actuator,
                                          const std::string& name) const {
  return declaredValue(actuator, *devices_.actuators.find(actuator.type), name);
}

std::string BodyDerivation::sensorParam(const DeviceDeclaration& sensor, const std::string& name) const {
  return declaredValue(sensor, *devices_.sensors.find(sensor.type), name);
}

Eigen::Isometry3d BodyDerivation::poseInRoot(const Joint& joint) const {
  Eigen::Isometry3d pose = joint.origin.isometry();
  for (std::string link = joint.parent; link != model().root_link;) {
    const auto up = std::ranges::find(model().joints, link, &Joint::child);
    assert(up != model().joints.end());  // urdfdom built the tree
    pose = up->origin.isometry() * pose;
    link = up->parent;
  }
  return pose;
}

std::optional<RigidMass> BodyDerivation::rigidMass(std::string_view device, std::string_view body) {
  const Link& root = *model().link(model().root_link);
  const Eigen::Matrix3d turn = root.inertial_origin.orientation.toRotationMatrix();
  const Eigen::Matrix3d inertia = turn * root.inertia * turn.transpose();  // in the body's axes
  const SourceLocation& where = inertial(root.name);
  if (!(inertia.diagonal().minCoeff() > 0)) {
    error(where, std::string(device) + ": root link '" + root.name +
                     "' needs an <inertial> with positive moments: the " + std::string(body) +
                     "'s");
    return std::nullopt;
  }
  const double product =
      std::max({std::abs(inertia(0, 1)), std::abs(inertia(0, 2)), std::abs(inertia(1, 2))});
  if (product > 0.01 * inertia.diagonal().maxCoeff()) {
    error(where, std::string(device) + ": root link '" + root.name +
                     "' has a product of inertia of " + formatNumber(product) + " kg m^2; the " +
                     std::string(body) + " needs its principal axes along the body's axes");
    return std::nullopt;
  }
  return RigidMass{root.inertial_origin.position.z(), inertia.diagonal()};
}

const Geometry* largest(const std::vector<Geometry>& geometries, Shape::Kind kind) {
  assert(kind == Shape::Kind::cylinder || kind == Shape::Kind::box);
  const Geometry* best = nullptr;
  const auto volume = [](const Geometry& g) {
    return g.shape.kind == Shape::Kind::box ? g.shape.box_size.prod()
                                            : g.shape.radius * g.shape.radius * g.shape.length;
  };
  for (const auto& g : geometries)
    if (g.shape.kind == kind && (!best || volume(g) > volume(*best))) best = &g;
  return best;
}

}  // namespace swarmsim::robots
