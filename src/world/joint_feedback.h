#pragma once
// btJointFeedback leaves its vectors uninitialised (btVector3's constructor
// does nothing) until the solver first writes them: a joint made during a
// step and read before the next solve would read whatever the heap held.
#include <BulletDynamics/ConstraintSolver/btTypedConstraint.h>

namespace swarmsim::world {

struct JointFeedback : btJointFeedback {
  JointFeedback() {
    m_appliedForceBodyA.setZero();
    m_appliedTorqueBodyA.setZero();
    m_appliedForceBodyB.setZero();
    m_appliedTorqueBodyB.setZero();
  }
};

}  // namespace swarmsim::world
