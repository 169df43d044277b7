#pragma once
// A climbing body's arms (ArmsSpec) in Bullet: the nose and the two hands
// are rigid bodies of their own, on 6-DoF joints whose servo motors drive
// each joint to its target at the joint's speed and force limits; a closed
// claw holds the first body its hand touches (an object, a shelf) with a
// fixed joint, which breaks above the claw's force. Internal to
// src/world (includes Bullet).
#include <btBulletDynamicsCommon.h>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "world/body.h"
#include "world/joint_feedback.h"

namespace swarmsim::world {

class HandBotArms final : public ArmsControl {
 public:
  // Mass of the nose, which carries both arms (kg).
  static constexpr double kNoseMass = 0.1;

  // Mounts the arms on `chassis`, whose frame is at the centre of mass,
  // `centre_height` above the body's bottom; hands at their shortest reach.
  HandBotArms(const BodyContext& context, btRigidBody& chassis, const BodySpec& spec, double centre_height);
  ~HandBotArms() override;
  HandBotArms(const HandBotArms&) = delete;
  HandBotArms& operator=(const HandBotArms&) = delete;

  // A target that is not a number holds its joint where it is, rather
  // than breaking the world.
  void command(const ArmsCommand& command) override;
  ArmsState state() const override;
  std::optional<std::size_t> heldObstacle() const override;
  LinkPose hand(int k) const override;
  void startControlStep();
  // After every sub-step: a closed claw grips what its hand touches; the
  // joints' and holds' loads add up (a hold pulled harder than the claw's
  // force over a control step breaks at the next one's start).
  void afterStep(double dt);
  const btRigidBody& nose() const { return *nose_; }
  const btRigidBody& handBody(int k) const { return *hands_[k].body; }

 private:
  struct Hand {
    btBoxShape shape;
    std::unique_ptr<btRigidBody> body;
    std::unique_ptr<btGeneric6DofSpring2Constraint> arm;  // nose (A) to hand (B)
    JointFeedback arm_feedback;
    std::unique_ptr<btGeneric6DofSpring2Constraint> hold;  // hand (A) to what the claw holds (B)
    JointFeedback hold_feedback;
    bool claw_closed = false, closing = false, broke = false;
    double force_sum = 0, torque_sum = 0, hold_force_sum = 0;  // N s, N m s, N s over the control step
    double force = 0, torque = 0;          // N, N m of the last control step
    explicit Hand(const btVector3& half) : shape(half) {}
  };

  btRigidBody* touching(const Hand& hand) const;
  void grip(Hand& hand, btRigidBody& other);
  void letGo(Hand& hand);

  btDiscreteDynamicsWorld& world_;
  const std::vector<std::unique_ptr<LooseObject>>& obstacles_;  // the world's, which claws may hold
  btRigidBody& chassis_;
  ArmsSpec spec_;
  double front_;  // m, the nose's axis ahead of the body's axis
  btBoxShape nose_shape_;
  std::unique_ptr<btRigidBody> nose_;
  std::unique_ptr<btGeneric6DofSpring2Constraint> nose_joint_;  // chassis (A) to nose (B)
  JointFeedback nose_feedback_;
  std::array<Hand, 2> hands_;
  double nose_torque_sum_ = 0, time_sum_ = 0, nose_torque_ = 0;
};

}  // namespace swarmsim::world
