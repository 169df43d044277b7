#pragma once
// A body of links and joints as its URDF gives them (ArticulatedSpec): a
// Bullet rigid body per link, a hinge per revolute or continuous joint, a
// slider per prismatic one, each with a motor capped at the joint's effort
// and velocity limits. docs/physics.md, "Articulated bodies". Internal to
// src/world (includes Bullet).
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "world/body.h"
#include "world/joint_feedback.h"
#include "world/rolling_contacts.h"

namespace swarmsim::world {

class ArticulatedBody final : public Body, public JointControl {
 public:
  // Adds the links and joints to `context.bullet`, every joint at 0, the
  // lowest point on the ground at `start` (or, with a fixed base, the root
  // there). The root link gets `id` as its user index, the others -1.
  ArticulatedBody(const BodyContext& context, const BodySpec& spec, const Pose2& start, BodyId id);
  ~ArticulatedBody() override;  // removes everything it added

  // The driven wheels' joints turn at these rim speeds (m/s).
  void setWheelSpeeds(double left, double right) override;
  void startControlStep() override;
  void beforeSubStep(const SubStep& step) override;
  void afterSubStep(const SubStep& step) override;
  void endControlStep(double dt) override;

  Vec3 position() const override;  // below the root's frame by ArticulatedSpec::root_height
  Eigen::Quaterniond orientation() const override;  // the root link's
  btRigidBody* rigidBody() override { return links_.front().body.get(); }
  double motorWork() const override { return work_; }
  std::size_t linkCount() const override { return links_.size() - 1; }
  LinkPose link(std::size_t k) const override;  // the frame of links[k + 1]
  void* part(PartKind kind) override;

  // The world's solver calls this with every contact manifold it is about
  // to solve: the contacts of links that roll roll with them
  // (rolling_contacts.h).
  static void prepareContacts(btPersistentManifold** manifolds, int count);

  std::size_t jointCount() const override { return joints_.size(); }
  std::size_t joint(std::string_view name) const override;
  void drive(std::size_t joint, JointDrive mode, double target) override;
  JointState state(std::size_t joint) const override;

 private:
  struct Link {
    std::unique_ptr<btCompoundShape> shape;
    std::vector<std::unique_ptr<btCollisionShape>> parts;
    std::unique_ptr<btRigidBody> body;
    btTransform inertial = btTransform::getIdentity();  // the centre of mass frame in the link's frame
    std::unique_ptr<RoundTyre> tyre;  // a link that rolls: its tyre, in its frame
  };
  struct Joint {
    const ArticulatedJoint* spec = nullptr;
    std::unique_ptr<btTypedConstraint> constraint;  // a btHingeConstraint or btSliderConstraint
    JointFeedback feedback;
    JointDrive mode = JointDrive::off;
    double target = 0;
    double integral = 0;     // rad s or m s: the position servo's
    double reference = 0;    // rad or m: where the speed servo would have the joint
    double position = 0;     // unwrapped (continuous joints turn on past pi)
    double last_angle = 0;   // the hinge's, wrapped, after the last sub-step
    double effort_sum = 0;   // N m s or N s over this control step
    double effort = 0;       // averaged over the last control step
  };
  static LinkPose frameOf(const Link& link);
  void addLink(const ArticulatedLink& spec, const btTransform& frame, int user_index);
  void addJoint(const ArticulatedJoint& spec);
  btVector3 worldAxis(const Joint& j) const;
  double velocity(const Joint& j) const;
  double rawPosition(const Joint& j) const;
  void applyMotor(Joint& j, double dt);

  btDiscreteDynamicsWorld& world_;
  std::shared_ptr<const ArticulatedSpec> spec_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  bool in_chain_ = false;  // some joint hangs below another
  double work_ = 0;  // J the motors did this control step
};

}  // namespace swarmsim::world
