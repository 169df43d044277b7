#pragma once
// Controllers for robots we never modelled (docs/models.md, "Any robot"):
// joint_poses takes a robot's joint_motor through a list of poses, each
// held for a while, and reads where its joints are; drive turns its
// differential drive's wheels at set rim speeds.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller.h"
#include "control/device_types.h"
#include "control/params.h"
#include "control/surroundings.h"

namespace swarmsim::behaviours {

struct JointPosesParams {
  std::string poses = "0";  // poses separated by ';', a pose's joint positions by spaces (rad or m)
  double hold = 3;          // s each pose is held before the next; after the last, the first again
  static ParamSchema<JointPosesParams> schema();
};

class JointPoses final : public Controller {
 public:
  static constexpr std::array<std::string_view, 2> kDevices{device_types::kJointMotor,
                                                            device_types::kJointState};
  static constexpr std::array<std::string_view, 2> kSubtasks{"moving", "holding"};
  JointPoses(const JointPosesParams& params, const ControllerContext& context);
  // Each pose names a number for every joint, at most kMaxMotorJoints.
  static std::vector<MisfitParam> misfits(const JointPosesParams& params, const Surroundings&);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

 private:
  std::vector<std::vector<double>> poses_;
  long steps_per_pose_;
  long step_ = 0;
  bool holding_ = false;
};

struct DriveParams {
  double left = 0.1, right = 0.1;  // m/s at the rims
  static ParamSchema<DriveParams> schema();
};

class Drive final : public Controller {
 public:
  static constexpr std::array<std::string_view, 1> kDevices{device_types::kDifferentialDrive};
  static constexpr std::array<std::string_view, 1> kSubtasks{"drive"};
  Drive(const DriveParams& params, const ControllerContext&) : p_(params) {}
  void step(const Readings&, Commands& out) override {
    out.left_wheel_speed = p_.left;
    out.right_wheel_speed = p_.right;
  }
  ControllerStatus status() const override { return {kSubtasks[0]}; }

 private:
  DriveParams p_;
};

}  // namespace swarmsim::behaviours
