// The watchdog's view of Bullet bodies and joints: a state that is not a
// number, runaway speeds and spins, joints pulled apart beyond their limits.
#include "world/motion_check.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

namespace swarmsim::world {
namespace {

struct TwoBodies {
  btSphereShape shape{0.05};
  btRigidBody a{1, nullptr, &shape, btVector3(0.001, 0.001, 0.001)};
  btRigidBody b{1, nullptr, &shape, btVector3(0.001, 0.001, 0.001)};
  void place(btRigidBody& body, const btVector3& at) {
    body.setWorldTransform(btTransform(btQuaternion::getIdentity(), at));
  }
};

TEST(MotionCheck, AStillBodyIsFine) {
  TwoBodies t;
  EXPECT_FALSE(bodyFault(t.a, "its body"));
  t.a.setLinearVelocity(btVector3(1, 0, 0));
  t.a.setAngularVelocity(btVector3(0, 0, 24));
  EXPECT_FALSE(bodyFault(t.a, "its body"));
}

TEST(MotionCheck, NotANumberARunawayAndASpinAreFaults) {
  TwoBodies t;
  t.a.setLinearVelocity(btVector3(0, std::numeric_limits<double>::quiet_NaN(), 0));
  EXPECT_EQ(bodyFault(t.a, "its body"), "its body's state is not a number");
  t.a.setLinearVelocity(btVector3(30, 0, 0));
  EXPECT_EQ(bodyFault(t.a, "its body"), "its body moves at 30 m/s");
  t.a.setLinearVelocity(btVector3(0, 0, 0));
  t.a.setAngularVelocity(btVector3(0, 400, 0));
  EXPECT_EQ(bodyFault(t.a, "a wheel"), "a wheel spins at 400 rad/s");
  t.a.setAngularVelocity(btVector3(0, 0, 0));
  t.place(t.a, btVector3(std::numeric_limits<double>::infinity(), 0, 0));
  EXPECT_EQ(bodyFault(t.a, "its body"), "its body's state is not a number");
}

TEST(MotionCheck, AHingeStretchesByTheDistanceBetweenItsPivots) {
  TwoBodies t;
  btHingeConstraint hinge(t.a, t.b, btVector3(0.1, 0, 0), btVector3(-0.1, 0, 0), btVector3(0, 1, 0),
                          btVector3(0, 1, 0));
  t.place(t.b, btVector3(0.2, 0, 0));  // pivots meet
  EXPECT_NEAR(jointStretch(hinge), 0, 1e-12);
  t.place(t.b, btVector3(0.5, 0.4, 0));  // pivot of b at (0.4, 0.4): 0.3 x, 0.4 y off
  EXPECT_NEAR(jointStretch(hinge), 0.5, 1e-12);
}

TEST(MotionCheck, ASixDofJointStretchesOnlyBeyondItsLinearLimits) {
  TwoBodies t;
  btGeneric6DofSpring2Constraint joint(t.a, t.b, btTransform::getIdentity(),
                                       btTransform::getIdentity());
  joint.setLinearLowerLimit(btVector3(0, 0, 0));  // x slides in [0, 0.3]; y locked; z free
  joint.setLinearUpperLimit(btVector3(0.3, 0, 0));
  joint.setLimit(2, 1, -1);
  t.place(t.b, btVector3(0.2, 0, 5));  // within x's range; z is free
  EXPECT_NEAR(jointStretch(joint), 0, 1e-12);
  t.place(t.b, btVector3(0.7, 0.3, 5));  // 0.4 beyond x's upper limit, 0.3 off in y
  EXPECT_NEAR(jointStretch(joint), 0.5, 1e-12);
  t.place(t.b, btVector3(-0.1, 0, 0));  // below x's lower limit
  EXPECT_NEAR(jointStretch(joint), 0.1, 1e-12);
}

}  // namespace
}  // namespace swarmsim::world
