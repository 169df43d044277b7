#pragma once
// Deriving a robot's body (world::BodySpec and the links the world moves)
// from what its model file gives: what every body has (mass, footprint,
// gripper and ring), then what its kind of locomotion makes of it. Each kind
// is a Locomotion in a file of its own (wheeled_body.cpp, flying_body.cpp,
// climbing_body.cpp), listed once in body_derivation.cpp.
#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "common/diagnostic.h"
#include "robots/device.h"
#include "robots/model_file.h"

namespace swarmsim::robots {

class BodyDerivation;

// A sensor that reads what another actuator of its body drives.
struct SensorOfActuator {
  std::string_view sensor, actuator;
};

// A way a robot moves: declaring its actuator makes the robot's body one of
// this kind. A robot has one at most.
struct Locomotion {
  std::string_view actuator;  // e.g. flight
  std::string_view moves;     // the verb, e.g. "flies": "a robot either drives, flies or climbs"
  std::string_view body;      // e.g. "a flying body"
  // Devices that read or drive parts of this body: each needs `actuator`.
  std::span<const std::string_view> parts;
  // Sensors of this body that read another of its actuators: each needs it.
  std::span<const SensorOfActuator> readers;
  // Completes the body from `actuator`'s declaration; `footprint` is the
  // root link's largest collision cylinder, or nullptr.
  void (*derive)(BodyDerivation& body, const DeviceDeclaration& actuator,
                 const Geometry* footprint);
};

// Fills file.model.body and file.model.moving_links; the errors, none when
// the model makes a sound body.
Diagnostics deriveBody(ModelFile& file, const DeviceRegistries& devices);

// What a one-body model (flying, climbing) takes from the root link's
// <inertial>: the centre of mass's height and the principal moments.
struct RigidMass {
  double centre_height;
  Vec3 inertia;  // kg m^2, about the centre of mass, along the body's axes
};

// The model being derived, where its parts are written, and its errors.
class BodyDerivation {
 public:
  BodyDerivation(ModelFile& file, const DeviceRegistries& devices)
      : file_(file), devices_(devices) {}

  RobotModel& model() { return file_.model; }
  const RobotModel& model() const { return file_.model; }
  // Where the file writes the link or joint of that name.
  const SourceLocation& link(const std::string& name) const { return file_.links.at(name); }
  const SourceLocation& joint(const std::string& name) const { return file_.joints.at(name); }
  // Where the file writes the link's <inertial>, or the link when it has none.
  const SourceLocation& inertial(const std::string& name) const {
    const auto it = file_.inertials.find(name);
    return it != file_.inertials.end() ? it->second : link(name);
  }

  void error(SourceLocation where, std::string message) {
    errors_.push_back(Diagnostic{std::move(where), std::move(message)});
  }
  Diagnostics& errors() { return errors_; }

  // The declaration of that type, or nullptr.
  const DeviceDeclaration* sensor(std::string_view type) const;
  const DeviceDeclaration* actuator(std::string_view type) const;
  // The actuator's attribute as written, or the registry's default for it.
  std::string actuatorParam(const DeviceDeclaration& actuator, const std::string& name) const;
  std::string sensorParam(const DeviceDeclaration& sensor, const std::string& name) const;

  // The joint's frame in the root link frame, through any intermediate
  // links (every joint at 0).
  Eigen::Isometry3d poseInRoot(const Joint& joint) const;
  // The root link's <inertial> turned into the body's axes, for the one
  // rigid body that `device` makes the robot (`body` names it in errors);
  // nullopt after an error.
  std::optional<RigidMass> rigidMass(std::string_view device, std::string_view body);

 private:
  ModelFile& file_;
  const DeviceRegistries& devices_;
  Diagnostics errors_;
};

// The cylinder or box among `geometries` with the largest volume, or nullptr.
const Geometry* largest(const std::vector<Geometry>& geometries, Shape::Kind kind);

}  // namespace swarmsim::robots
