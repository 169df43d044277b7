#pragma once
// What changes during a run, at one control step. Stored already quantised
// (0.1 mm, 2^16 steps per turn), so that a frame read back from a recording
// is identical to the one captured during the run and both render the same.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "control/colour.h"

namespace swarmsim::recording {

inline constexpr double kPositionUnit = 1e-4;  // m per position step

// A rigid body's pose: a robot's body frame, an obstacle's centre.
struct BodyPose {
  std::int32_t x = 0, y = 0, z = 0;           // position, kPositionUnit
  std::uint16_t yaw = 0, pitch = 0, roll = 0;  // Z-Y-X Euler angles, 2^16 per turn

  Eigen::Vector3f position() const {
    return Eigen::Vector3f(x, y, z) * static_cast<float>(kPositionUnit);
  }
  Eigen::Quaternionf orientation() const;
  friend bool operator==(const BodyPose&, const BodyPose&) = default;
};

struct RobotState : BodyPose {
  RobotState() = default;
  // Implicit: a robot at `pose`, its other fields at their defaults.
  RobotState(const BodyPose& pose) : BodyPose(pose) {}

  Colour leds;
  bool carrying = false;
  // The source zone (Scene::zones) whose type of prey it carries, drawn in
  // that zone's colour; -1: none, or untyped prey.
  std::int16_t prey_zone = -1;
  std::int16_t subtask = -1;  // index into Frame::subtasks, -1 = none reported
  // False before an event adds the robot and after one removes it.
  bool present = true;
  // Where the world has the links of BodyKind::moving_links, in its order,
  // in the world frame like the robot's pose; one per link of its kind (at 0
  // while the world has none: the robot not present).
  std::vector<BodyPose> moving_links;

  friend bool operator==(const RobotState&, const RobotState&) = default;
};

// Rounds a pose to the units above.
BodyPose quantise(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation);
// The same for a body on the floor, level, heading `yaw`: no trigonometry.
BodyPose quantisePlanar(double x, double y, double yaw);

struct Frame {
  long step = 0;  // control steps done; time = step * Scene::control_step
  long delivered = 0;  // prey delivered so far
  std::vector<std::string> subtasks;  // names seen so far, in order of first appearance
  std::vector<RobotState> robots;     // indexed by robot id
  std::vector<BodyPose> obstacles;    // indexed as Scene::obstacles
  friend bool operator==(const Frame&, const Frame&) = default;
};

}  // namespace swarmsim::recording
