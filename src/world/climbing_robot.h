#pragma once
// A climbing robot (hand-bot) as one Bullet rigid body: a round base under
// a box-shaped upper body; a rope from the launcher on its top to the
// ceiling, a stiff spring that pulls only when taut, wound by a winch that
// slips above its tension limit; fans that turn it. Internal to src/world
// (includes Bullet).
#include <optional>

#include "world/hand_bot_arms.h"
#include "world/rigid_robot.h"

namespace swarmsim::world {

class ClimbingRobot final : public RigidRobot, public RopeControl {
 public:
  // Adds the body to `context.bullet`, standing on the ground at `start`.
  ClimbingRobot(const BodyContext& context, const BodySpec& spec, const Pose2& start, BodyId id);
  ~ClimbingRobot() override;

  // A length that is not a number holds the rope where it is, fans that
  // are not stop, rather than breaking the world.
  void command(const RopeCommand& command) override;
  RopeState state() const override;
  void startControlStep() override;
  // The rope pulls the launcher towards its end; the fans turn the body.
  void beforeSubStep(const SubStep& step) override;
  // A launch finds its end on the ceiling; the winch winds towards its target.
  void afterSubStep(const SubStep& step) override;

  double motorWork() const override { return winch_work_; }
  // With arms: the nose, the left hand and the right hand.
  std::size_t linkCount() const override { return arms_ ? 3 : 0; }
  LinkPose link(std::size_t k) const override;
  // Its rope, and its arms if it has them.
  void* part(PartKind kind) override;

 private:
  btVector3 launcher() const;  // the rope's start, on the body's top
  void launch(const CeilingDefinition& ceiling);

  ClimbingSpec spec_;
  double top_;  // m, the launcher above the body's bottom
  btCylinderShapeZ base_;
  btBoxShape upper_;
  RopeCommand command_;
  bool launch_pending_ = false;
  bool missed_ = false;
  std::optional<btVector3> end_;  // where the rope holds to the ceiling
  double length_ = 0;             // m paid out
  double tension_sum_ = 0, time_sum_ = 0, tension_ = 0;  // N s, s, N of the last control step
  double pull_ = 0;        // N, the rope's tension in the last sub-step
  double winch_work_ = 0;  // J winding it in, this control step
  std::unique_ptr<HandBotArms> arms_;  // after the body it is mounted on
};

}  // namespace swarmsim::world
