#pragma once
// Signs that Bullet has lost a body: a state that is not a number, a speed
// or spin no robot reaches, a joint torn apart. Internal to src/world
// (includes Bullet); World::motionFaults() reports them.
#include <btBulletDynamicsCommon.h>

#include <optional>
#include <string>

namespace swarmsim::world {

// No robot moves faster (m/s) or spins faster (rad/s): a body that does was
// thrown by the solver. The scenarios reach 1.0 m/s and 24 rad/s (wheels).
inline constexpr double kRunawaySpeed = 20;
inline constexpr double kRunawaySpin = 300;
// A joint whose frames are this far (m) beyond what it allows has torn: more
// than a foot-bot's width. Foot-bots straining to carry a hand-bot stretch
// their grips by up to 4.3 cm (E6), 2.7 cm in the reduced warehouse.
inline constexpr double kTornJoint = 0.25;

// Why `body`'s state cannot be trusted, or nullopt; `what` names it.
std::optional<std::string> bodyFault(const btRigidBody& body, const std::string& what);

// m by which a hinge's or a 6-dof joint's frames have left what it allows
// (0 for other joints): the distance between a hinge's pivots, or a 6-dof
// joint's offset beyond its linear limits along its locked or limited axes.
double jointStretch(btTypedConstraint& joint);

}  // namespace swarmsim::world
