#include "world/climbing_robot.h"

#include <algorithm>
#include <cmath>

#include "world/bullet_conversions.h"

namespace swarmsim::world {

namespace {

// The winch cannot wind the rope shorter than this (m).
constexpr double kShortestRope = 0.02;
// The launcher shoots along the body's axis; tilted further than this from
// the vertical (cos 20 degrees) its rope would not stick.
constexpr double kLaunchLevel = 0.94;
// A rope hanging from a ceiling sways in still air: damping (1/s, Bullet's
// linear and angular) so that a hanging robot comes to rest in seconds.
constexpr double kAirDamping = 0.1, kAirAngularDamping = 0.3;

// The ray of a launch: whatever it meets first, except the robot itself.
struct LaunchRay : btCollisionWorld::ClosestRayResultCallback {
  LaunchRay(const btVector3& from, const btVector3& to, const btCollisionObject* self)
      : ClosestRayResultCallback(from, to), self(self) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    return proxy->m_clientObject != self && ClosestRayResultCallback::needsCollision(proxy);
  }
  const btCollisionObject* self;
};

}  // namespace

ClimbingRobot::ClimbingRobot(const BodyContext& context, const BodySpec& spec, const Pose2& start, BodyId id)
    : RigidRobot(context.bullet, spec.climbing.centre_height),
      spec_(spec.climbing),
      top_(spec.height),
      base_(btVector3(spec.radius, spec.radius, spec.climbing.base_height / 2)),
      upper_(btVector3(spec.climbing.body_depth / 2, spec.climbing.body_width / 2,
                       (spec.height - spec.climbing.base_height) / 2)) {
  const double c = spec_.centre_height;
  shape_.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, spec_.base_height / 2 - c)),
                       &base_);
  shape_.addChildShape(
      btTransform(btQuaternion::getIdentity(),
                  btVector3(0, 0, (spec_.base_height + spec.height) / 2 - c)),
      &upper_);
  // spec.mass is the whole robot's; the arms' links are bodies of their own.
  const double arms = spec_.arms.present ? 2 * spec_.arms.hand_mass + HandBotArms::kNoseMass : 0;
  addBody(context, spec, spec.mass - arms, spec_.inertia, start, id);
  body().setDamping(kAirDamping, kAirAngularDamping);
  if (spec_.arms.present) arms_ = std::make_unique<HandBotArms>(context, body(), spec, spec_.centre_height);
}

ClimbingRobot::~ClimbingRobot() = default;

void* ClimbingRobot::part(PartKind kind) {
  if (kind == PartKind::rope) return static_cast<RopeControl*>(this);
  if (kind == PartKind::arms && arms_) return static_cast<ArmsControl*>(arms_.get());
  return nullptr;
}

LinkPose ClimbingRobot::link(std::size_t k) const {
  const btTransform& t = (k == 0 ? arms_->nose() : arms_->handBody(static_cast<int>(k) - 1)).getWorldTransform();
  return {fromBullet(t.getOrigin()), fromBullet(t.getRotation())};
}

void ClimbingRobot::command(const RopeCommand& asked) {
  RopeCommand command = asked;
  if (std::isnan(command.length)) command.length = state().length;
  if (!std::isfinite(command.fans)) command.fans = 0;
  if (command.launched && !command_.launched) launch_pending_ = true;
  if (!command.launched) {
    end_.reset();
    launch_pending_ = false;
    length_ = 0;
  }
  command_ = command;
  command_.fans = std::clamp(command.fans, -1.0, 1.0);
}

void ClimbingRobot::startControlStep() {
  if (arms_) arms_->startControlStep();
  tension_ = time_sum_ > 0 ? tension_sum_ / time_sum_ : 0;
  tension_sum_ = time_sum_ = 0;
  winch_work_ = 0;
}

btVector3 ClimbingRobot::launcher() const {
  return body().getCenterOfMassTransform() * btVector3(0, 0, top_ - centreHeight());
}

void ClimbingRobot::beforeSubStep(const SubStep& step) {
  const double dt = step.dt;
  const btVector3 axis = body().getCenterOfMassTransform().getBasis().getColumn(2);
  body().applyTorque(axis * (command_.fans * spec_.fan_torque));
  time_sum_ += dt;
  pull_ = 0;
  if (!end_) return;
  const btVector3 at = launcher();
  const btVector3 arm = at - body().getCenterOfMassPosition();
  const btVector3 to_end = *end_ - at;
  const double distance = to_end.length();
  if (distance <= length_ || distance <= 0) return;  // slack
  const btVector3 along = to_end / distance;
  const btVector3 velocity = body().getLinearVelocity() + body().getAngularVelocity().cross(arm);
  double tension = spec_.rope_stiffness * (distance - length_) - spec_.rope_damping * velocity.dot(along);
  tension = std::max(0.0, tension);
  if (tension > spec_.max_tension) {
    // The winch slips: rope pays out until it pulls no harder than its limit.
    length_ += (tension - spec_.max_tension) / spec_.rope_stiffness;
    tension = spec_.max_tension;
  }
  body().applyForce(along * tension, arm);
  tension_sum_ += tension * dt;
  pull_ = tension;
}

void ClimbingRobot::afterSubStep(const SubStep& sub_step) {
  const double dt = sub_step.dt;
  const CeilingDefinition& ceiling = sub_step.ceiling;
  if (arms_) arms_->afterStep(dt);
  if (launch_pending_) launch(ceiling);
  if (!end_) return;
  const double target = std::clamp(command_.length, kShortestRope, spec_.rope_length);
  const double step = spec_.winch_speed * dt;
  // Paying out lengthens only a taut rope: a slack one would pile up.
  const double distance = (*end_ - launcher()).length();
  const double before = length_;
  length_ = std::min(length_ + std::clamp(target - length_, -step, step), std::max(length_, distance));
  winch_work_ += pull_ * std::max(0.0, before - length_);  // winding in against the pull
}

// The rope flies straight up along the body's axis: it sticks where it
// meets a ferromagnetic ceiling within its length, with nothing in the way.
void ClimbingRobot::launch(const CeilingDefinition& ceiling) {
  launch_pending_ = false;
  missed_ = true;
  const btVector3 from = launcher();
  const btVector3 axis = body().getCenterOfMassTransform().getBasis().getColumn(2);
  if (!ceiling.present || axis.z() < kLaunchLevel) return;
  const double reach = (ceiling.height - from.z()) / axis.z();
  if (reach <= 0 || reach > spec_.rope_length) return;
  const btVector3 end = from + axis * reach;
  if (!ceiling.ferromagneticAt(Vec2(end.x(), end.y()))) return;
  // Stop short of the ceiling's own slab: anything the ray meets is in the way.
  LaunchRay ray(from, from + axis * (reach - 0.001), &body());
  world_.rayTest(ray.m_rayFromWorld, ray.m_rayToWorld, ray);
  if (ray.hasHit()) return;
  missed_ = false;
  end_ = end;
  length_ = reach;
}

RopeState ClimbingRobot::state() const {
  return {end_.has_value(), missed_, end_ ? length_ : 0, tension_};
}

}  // namespace swarmsim::world
