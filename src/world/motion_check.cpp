#include "world/motion_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarmsim::world {
namespace {

bool finite(const btVector3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

std::string measured(double value, const char* unit) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %s", value, unit);
  return text;
}

}  // namespace

std::optional<std::string> bodyFault(const btRigidBody& body, const std::string& what) {
  const btTransform& t = body.getCenterOfMassTransform();
  const btQuaternion q = t.getRotation();
  if (!finite(t.getOrigin()) || !std::isfinite(q.w()) || !finite(q.getAxis()) ||
      !finite(body.getLinearVelocity()) || !finite(body.getAngularVelocity()))
    return what + "'s state is not a number";
  if (const double v = body.getLinearVelocity().length(); v > kRunawaySpeed)
    return what + " moves at " + measured(v, "m/s");
  if (const double w = body.getAngularVelocity().length(); w > kRunawaySpin)
    return what + " spins at " + measured(w, "rad/s");
  return std::nullopt;
}

double jointStretch(btTypedConstraint& joint) {
  btTransform in_a, in_b;
  btVector3 lower(0, 0, 0), upper(0, 0, 0);
  switch (joint.getConstraintType()) {
    case HINGE_CONSTRAINT_TYPE: {
      const auto& hinge = static_cast<const btHingeConstraint&>(joint);
      in_a = hinge.getAFrame();
      in_b = hinge.getBFrame();
      break;
    }
    case D6_SPRING_2_CONSTRAINT_TYPE: {
      auto& d6 = static_cast<btGeneric6DofSpring2Constraint&>(joint);
      in_a = d6.getFrameOffsetA();
      in_b = d6.getFrameOffsetB();
      d6.getLinearLowerLimit(lower);
      d6.getLinearUpperLimit(upper);
      break;
    }
    default:
      return 0;
  }
  const btTransform a = joint.getRigidBodyA().getCenterOfMassTransform() * in_a;
  const btTransform b = joint.getRigidBodyB().getCenterOfMassTransform() * in_b;
  const btVector3 offset = a.getBasis().transpose() * (b.getOrigin() - a.getOrigin());
  double squared = 0;
  for (int i = 0; i < 3; ++i) {
    if (lower[i] > upper[i]) continue;  // a free axis
    const double beyond = std::max({lower[i] - offset[i], offset[i] - upper[i], 0.0});
    squared += beyond * beyond;
  }
  return std::sqrt(squared);
}

}  // namespace swarmsim::world
