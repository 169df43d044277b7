#include "behaviours/joint_poses.h"

#include <cmath>
#include <optional>

namespace swarmsim::behaviours {

namespace {

// The poses a text gives; nullopt when one is not a list of numbers.
std::optional<std::vector<std::vector<double>>> parsePoses(const std::string& text) {
  std::vector<std::vector<double>> poses(1);
  std::string word;
  const auto flush = [&]() -> bool {
    if (word.empty()) return true;
    const auto number = parseNumber(word);
    word.clear();
    if (!number) return false;
    poses.back().push_back(*number);
    return true;
  };
  for (const char c : text + ";") {
    if (c == ' ' || c == ';') {
      if (!flush()) return std::nullopt;
      if (c == ';' && !poses.back().empty()) poses.emplace_back();
    } else {
      word += c;
    }
  }
  poses.pop_back();
  if (poses.empty()) return std::nullopt;
  return poses;
}

}  // namespace

ParamSchema<JointPosesParams> JointPosesParams::schema() {
  using P = JointPosesParams;
  ParamSchema<P> schema;
  schema
      .text("poses", &P::poses,
            "poses separated by ';', each the joint_motor's joint positions in its order, by spaces "
            "(rad or m)")
      .number("hold", &P::hold, "time each pose is held (s)", 0.01, 1e6);
  return schema;
}

JointPoses::JointPoses(const JointPosesParams& params, const ControllerContext& context)
    : poses_(parsePoses(params.poses).value_or(std::vector<std::vector<double>>{{}})),
      steps_per_pose_(std::max(1L, std::lround(params.hold / context.control_step))) {}

std::vector<MisfitParam> JointPoses::misfits(const JointPosesParams& params, const Surroundings&) {
  const auto poses = parsePoses(params.poses);
  if (!poses) return {{"poses", "'" + params.poses + "' is not poses of numbers separated by ';'"}};
  for (const auto& pose : *poses)
    if (pose.size() > kMaxMotorJoints)
      return {{"poses", "a pose of " + std::to_string(pose.size()) + " joints; a joint_motor drives at most " +
                            std::to_string(kMaxMotorJoints)}};
  return {};
}

void JointPoses::step(const Readings& in, Commands& out) {
  const auto& pose = poses_[static_cast<std::size_t>(step_ / steps_per_pose_) % poses_.size()];
  ++step_;
  holding_ = !in.joints.empty();
  for (std::size_t k = 0; k < pose.size() && k < kMaxMotorJoints; ++k) {
    out.joints[k] = {JointMode::position, pose[k]};
    if (k < in.joints.size()) holding_ = holding_ && std::abs(in.joints[k].position - pose[k]) < 0.01;
  }
}

ControllerStatus JointPoses::status() const { return {kSubtasks[holding_ ? 1 : 0]}; }

ParamSchema<DriveParams> DriveParams::schema() {
  using P = DriveParams;
  ParamSchema<P> schema;
  schema.number("left", &P::left, "the left wheels' rim speed (m/s)", -10, 10)
      .number("right", &P::right, "the right wheels' rim speed (m/s)", -10, 10);
  return schema;
}

}  // namespace swarmsim::behaviours
