#include "world/flying_robot.h"

#include <algorithm>
#include <cmath>

#include "world/bullet_conversions.h"
#include "world/terrain.h"

namespace swarmsim::world {

namespace {

// The flight controller's cascade: a position error asks for a speed, a
// speed error for an acceleration. These two gains give the position a
// damping ratio of 0.7 at 1.4 rad/s: it settles in about 3 s, overshooting
// by under 5 %.
constexpr double kPositionGain = 1.0;  // (m/s) per m
constexpr double kVelocityGain = 2.0;  // (m/s^2) per m/s
// Heading and level are held by critically damped loops, the level one
// fast: a bump from a wall or another robot must not tip it over.
constexpr double kYawFrequency = 2.0;    // rad/s
constexpr double kLevelFrequency = 6.0;  // rad/s
// The magnet's plate holds only when it lies nearly flat on the ceiling.
constexpr double kMagnetLevel = 0.94;  // cos of 20 degrees between the body's axis and the vertical

double clampMagnitude(double value, double limit) { return std::clamp(value, -limit, limit); }

btVector3 clampNorm(const btVector3& v, double limit) {
  const double n = v.length();
  return n > limit ? v * (limit / n) : v;
}

}  // namespace

FlyingRobot::FlyingRobot(const BodyContext& context, const BodySpec& spec, const Pose2& start, BodyId id)
    : RigidRobot(context.bullet, spec.flight.centre_height),
      terrain_(context.definition.terrain),
      spec_(spec),
      hull_(btVector3(spec.radius, spec.radius, spec.height / 2)),
      battery_(spec.flight.battery),
      magnet_(context.bullet) {
  shape_.addChildShape(btTransform(btQuaternion::getIdentity(),
                                   btVector3(0, 0, spec.height / 2 - spec.flight.centre_height)),
                       &hull_);
  addBody(context, spec, spec.mass, spec.flight.inertia, start, id);
}

void FlyingRobot::setTarget(const FlightTarget& target) {
  const bool finite = target.position.allFinite() && target.velocity.allFinite() && std::isfinite(target.yaw);
  target_ = finite ? target : FlightTarget{};
}

void FlyingRobot::emptyBattery() {
  battery_ = 0;
  magnet_on_ = may_attach_ = false;
  magnet_.release();
}

void FlyingRobot::setMagnet(bool on) {
  if (battery_ <= 0 || on == magnet_on_) return;  // switching the magnet takes power
  magnet_on_ = on;
  may_attach_ = on;
  if (!on) magnet_.release();
}

FlightState FlyingRobot::state() const {
  const Vec3 p = position();
  return {velocity(), p.z() - groundHeight(terrain_, {p.x(), p.y()}), magnet_.holding(), battery_, actual_.thrust};
}

double FlyingRobot::energyUsed(double, double, const PowerSpec&) const { return spec_.flight.battery - battery_; }

FlyingRobot::Forces FlyingRobot::commanded(double gravity) const {
  Forces out;
  if (target_.mode == FlightTarget::Mode::off || battery_ <= 0) return out;
  const FlightSpec& f = spec_.flight;
  const btTransform& t = body().getCenterOfMassTransform();
  const btMatrix3x3& basis = t.getBasis();
  const btVector3 axis = basis.getColumn(2);
  const btVector3 v = body().getLinearVelocity(), w = body().getAngularVelocity();

  btVector3 wanted = toBullet(target_.velocity);
  if (target_.mode == FlightTarget::Mode::position)
    wanted = (toBullet(target_.position) - toBullet(position())) * kPositionGain;
  btVector3 horizontal(wanted.x(), wanted.y(), 0);
  horizontal = clampNorm(horizontal, f.max_speed);
  wanted = btVector3(horizontal.x(), horizontal.y(), clampMagnitude(wanted.z(), f.max_climb));
  // The force that gives the wanted acceleration against gravity and drag.
  const btVector3 force =
      (wanted - v) * (kVelocityGain * spec_.mass) + v * f.drag + btVector3(0, 0, spec_.mass * gravity);

  out.thrust = std::clamp(force.z() / std::max(axis.z(), 0.5), 0.0, f.max_thrust);
  const btVector3 fans_world = force - axis * out.thrust;
  const btVector3 fans_body = basis.transpose() * fans_world;  // their x and y lie in the fans' plane

  const double yaw = std::atan2(basis[1][0], basis[0][0]);
  const double yaw_error = std::remainder(target_.yaw - yaw, 2 * M_PI);
  const double yaw_torque = f.inertia.z() * (kYawFrequency * kYawFrequency * yaw_error -
                                             2 * kYawFrequency * w.dot(axis));
  // Fan k sits at angle k pi/2 from the front and pushes counter-clockwise:
  // x = f3 - f1, y = f0 - f2, torque = r (f0 + f1 + f2 + f3).
  const double spin = yaw_torque / (4 * f.fan_radius);
  out.fans = {fans_body.y() / 2 + spin, -fans_body.x() / 2 + spin, -fans_body.y() / 2 + spin,
              fans_body.x() / 2 + spin};
  double strongest = 0;
  for (double fan : out.fans) strongest = std::max(strongest, std::abs(fan));
  if (strongest > f.fan_force)
    for (double& fan : out.fans) fan *= f.fan_force / strongest;

  // Roll and pitch: turn the axis back to the vertical, damping the tilt rate.
  const btVector3 tilt = axis.cross(btVector3(0, 0, 1));
  const btVector3 tilt_rate = w - axis * w.dot(axis);
  const btVector3 level = (tilt * (kLevelFrequency * kLevelFrequency) - tilt_rate * (2 * kLevelFrequency)) *
                          f.inertia.x();
  out.tilt_torque = clampNorm(level, f.tilt_torque);
  return out;
}

void FlyingRobot::beforeSubStep(const SubStep& step) {
  const double dt = step.dt;
  const FlightSpec& f = spec_.flight;
  const Forces wanted = commanded(step.gravity);
  const double lag = dt / (f.time_constant + dt);
  actual_.thrust += (wanted.thrust - actual_.thrust) * lag;
  for (std::size_t k = 0; k < 4; ++k) actual_.fans[k] += (wanted.fans[k] - actual_.fans[k]) * lag;
  actual_.tilt_torque += (wanted.tilt_torque - actual_.tilt_torque) * lag;

  const btMatrix3x3& basis = body().getCenterOfMassTransform().getBasis();
  const btVector3 axis = basis.getColumn(2);
  const auto& fan = actual_.fans;
  const btVector3 fans_body(fan[3] - fan[1], fan[0] - fan[2], 0);
  const double fan_torque = f.fan_radius * (fan[0] + fan[1] + fan[2] + fan[3]);
  body().applyCentralForce(axis * actual_.thrust + basis * fans_body - body().getLinearVelocity() * f.drag);
  body().applyTorque(axis * fan_torque + actual_.tilt_torque - body().getAngularVelocity() * f.angular_drag);
}

void FlyingRobot::afterSubStep(const SubStep& step) {
  const double dt = step.dt;
  const CeilingDefinition& ceiling = step.ceiling;
  const FlightSpec& f = spec_.flight;
  if (battery_ > 0) {
    const double hover = spec_.mass * step.gravity;
    const double rotors = f.hover_power * std::pow(actual_.thrust / hover, 1.5);
    battery_ = std::max(0.0, battery_ - (f.idle_power + rotors) * dt);
  }
  if (magnet_.holding()) {
    if (magnet_.force() > f.magnet_force) {
      magnet_.release();
      may_attach_ = false;  // until it has left the ceiling
    }
    return;
  }
  if (!ceiling.present) return;
  const btTransform& t = body().getCenterOfMassTransform();
  const btVector3 axis = t.getBasis().getColumn(2);
  const btVector3 top = t.getOrigin() + axis * (spec_.height - f.centre_height);
  const bool touching = ceiling.height - top.z() <= f.magnet_reach;
  if (!touching) may_attach_ = magnet_on_;
  if (magnet_on_ && may_attach_ && touching && axis.z() >= kMagnetLevel &&
      ceiling.ferromagneticAt(Vec2(top.x(), top.y())))
    magnet_.hold(body());
}

}  // namespace swarmsim::world
