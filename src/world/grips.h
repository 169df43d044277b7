#pragma once
// Holds between bodies and of bodies to the world: grippers' grips on other
// bodies' rings, and a magnet's hold to the ceiling. Internal to src/world
// (includes Bullet).
#include <btBulletDynamicsCommon.h>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "world/body.h"
#include "world/joint_feedback.h"

namespace swarmsim::world {

class Grips;

// While a body's ring is held: its turret as a body of its own on a hinge
// about the body's axis, so the ring turns with the turret when the turret
// is free or driven, as on the robot (one turret carries gripper and ring).
struct HeldRing {
  std::unique_ptr<btRigidBody> turret;
  std::unique_ptr<btGeneric6DofSpring2Constraint> hinge;  // chassis (A) to turret (B)
  JointFeedback feedback;
  double base_angle;  // the body's turret angle when the ring was first gripped
  int grips = 0;      // grippers that hold it
};

// A body's turret, which carries its gripper (if it has one) and its ring.
// Its GripperControl is the body's gripper part (dynamic wheeled bodies
// with a GripperSpec).
class Turret final : public GripperControl {
 public:
  Turret(Grips& grips, BodyId id, const BodySpec& spec, Body& body)
      : grips_(grips), id_(id), gripper(spec.gripper), ring(spec.ring), body(&body) {}
  ~Turret() override = default;

  void setClosed(bool closed) override;
  void setTurret(TurretMode mode, double speed) override;
  GripperState state() const override;
  std::optional<BodyId> held() const override;

 private:
  Grips& grips_;
  BodyId id_;

 public:
  GripperSpec gripper;
  GrippableRing ring;
  Body* body;  // nullptr once it has left the world
  bool closed = false;
  bool broke = false;  // in the current control step
  TurretMode mode = TurretMode::locked;
  double speed = 0;  // rad/s, TurretMode::speed
  double angle = 0;  // rad, while neither gripping nor held
  std::unique_ptr<HeldRing> held_ring;
  // Sums over the control step's sub-steps (s), for DriveForces.
  Vec2 traction_sum{0, 0};
  double torque_sum = 0;
};

// Every grip in the world: a joint from a gripper's turret axis to the
// turret of the body whose ring it holds.
class Grips {
 public:
  explicit Grips(btDiscreteDynamicsWorld& bullet) : bullet_(bullet) {}
  ~Grips() = default;  // after releaseAll(), while the bodies are still there
  Grips(const Grips&) = delete;
  Grips& operator=(const Grips&) = delete;

  // Every body gets a turret, in the order of their ids.
  void add(BodyId id, const BodySpec& spec, Body& body);
  // The body leaves the world: every grip by it or on it is released.
  void remove(BodyId id);
  void releaseAll();
  Turret& turret(BodyId id) { return turrets_[id]; }
  const Turret& turret(BodyId id) const { return turrets_[id]; }
  int grippedBy(BodyId id) const;

  // Around a control step's sub-steps, as Body's hooks.
  void startControlStep();
  // Grip forces feed the traction sensors; a grip pulled beyond its
  // gripper's limit breaks.
  void afterSubStep(double dt);
  void endControlStep(double dt);

  // As GripperControl, for the gripper on `id`'s turret.
  void setClosed(BodyId id, bool closed);
  void setTurret(BodyId id, TurretMode mode, double speed);
  GripperState state(BodyId id) const;
  std::optional<BodyId> held(BodyId id) const;

 private:
  struct Grip {
    BodyId gripper, held;
    double base_angle;  // turret angle when it closed
    std::unique_ptr<btGeneric6DofSpring2Constraint> joint;
    std::unique_ptr<JointFeedback> feedback;
  };

  const Grip* gripOf(BodyId gripper) const;
  double turretAngle(BodyId id) const;
  void release(std::size_t index);
  btVector3 jawPoint(const Turret& t) const;
  std::optional<BodyId> ringAtJaw(BodyId id) const;
  void grip(BodyId id, BodyId other);
  void ignoreContacts(BodyId a, BodyId b, bool ignore);
  btRigidBody& holdRing(BodyId id);

  btDiscreteDynamicsWorld& bullet_;
  btSphereShape turret_shape_{0.01};  // held rings' turrets, which touch nothing
  std::deque<Turret> turrets_;        // by BodyId; a deque keeps them in place as it grows
  std::vector<Grip> grips_;
};

// A body held to the world by a fixed joint where it is: a flying body's
// magnet on the ceiling.
class MagnetHold {
 public:
  explicit MagnetHold(btDiscreteDynamicsWorld& bullet) : bullet_(bullet) {}
  ~MagnetHold() { release(); }
  MagnetHold(const MagnetHold&) = delete;
  MagnetHold& operator=(const MagnetHold&) = delete;

  void hold(btRigidBody& body);
  void release();
  bool holding() const { return joint_ != nullptr; }
  // N the joint pulled the body with in the last sub-step.
  double force() const { return feedback_.m_appliedForceBodyB.length(); }

 private:
  btDiscreteDynamicsWorld& bullet_;
  std::unique_ptr<btGeneric6DofSpring2Constraint> joint_;
  JointFeedback feedback_;
};

}  // namespace swarmsim::world
