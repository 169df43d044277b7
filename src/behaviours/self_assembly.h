#pragma once
// Self-assembly of foot-bot pairs (docs/controllers.md, "Self-assembly"):
// robots that need a partner look for one; one becomes a seed and waits,
// another approaches it by camera and grips its ring. The gripper becomes
// the follower, which goes where the pull it feels through its traction
// sensors takes it; the gripped robot becomes the leader, driven by the
// controller that uses this building block. Only the robot's own sensors
// are read: LED colours, camera, IR, gripper, ring and traction.
#include <optional>
#include <span>
#include <vector>

#include "behaviours/avoidance.h"
#include "control/colour.h"
#include "control/params.h"
#include "control/random.h"
#include "control/readings.h"

namespace swarmsim::behaviours {

struct SelfAssemblyParams {
  double search_speed = 0.05;     // m/s, looking for a partner
  double approach_speed = 0.04;   // m/s, towards a seed
  double creep_speed = 0.01;      // m/s, the last centimetres to the ring
  double grip_proximity = 0.88;   // front IR value from which the jaw can reach the ring
  double contact_proximity = 0.97;  // front IR value above which it backs off
  long seed_patience = 50;        // control steps: seeking lasts U[1, this] before seeding
  long seed_wait = 150;           // control steps a seed waits to be gripped
  long grip_steps = 5;            // control steps the gripper takes to close
  double follow_speed = 0.1;      // m/s, a follower pulled at follow_force or more
  double follow_force = 1.0;      // N
  double still_force = 0.2;       // N: a follower pulled less stands still
  double hole_threshold = 0.5;    // downward IR value below which a hole is seen

  // Included in the schemas of the controllers that assemble.
  static ParamSchema<SelfAssemblyParams> schema();
  friend bool operator==(const SelfAssemblyParams&, const SelfAssemblyParams&) = default;
};

// LED colours of the assembly protocol.
namespace assembly_signal {
inline constexpr Colour seeking = colours::white;  // looks for a partner
inline constexpr Colour seed = colours::magenta;   // waits to be gripped
inline constexpr Colour follower = colours::cyan;  // grips a leader
inline constexpr Colour disband = colours::orange;  // a leader asking its follower to let go
}  // namespace assembly_signal

class SelfAssembly {
 public:
  enum class Role {
    seeking,      // looks for a seed, heading towards the caller's search bearing
    seed,         // stands still, waits to be gripped
    approaching,  // drives to a seed's ring
    closing,      // the gripper closes on the ring
    follower,     // grips a leader and follows its pull
    leader,       // is gripped: the caller drives
  };

  SelfAssembly(const SelfAssemblyParams& params, RandomStream& random);

  // Updates the role from the gripper and ring sensors; call first each step.
  void sense(const Readings& in);
  Role role() const { return role_; }
  bool assembled() const { return role_ == Role::follower || role_ == Role::leader; }

  // Commands wheels, gripper, turret and LEDs for every role but the
  // leader's: search towards `search_bearing` (rad), seed facing the pair's
  // `goal` (rad), approach a seed from behind, close, or follow towards the
  // goal. Without a goal seeds face anywhere and followers go wherever the
  // pull leads. A follower lets go when its leader shows disband.
  void act(const Readings& in, double search_bearing, std::optional<double> goal, Commands& out);
  // A leader drives towards `bearing` (rad) at `speed`, backing towards a
  // bearing behind it (the pair keeps its line and the follower goes first),
  // straight on over a hole; gripper open, turret free, so that it turns
  // under the ring its follower holds.
  void lead(const Readings& in, double bearing, double speed, Commands& out) const;
  // A leader stands, gripper open, and shows disband: its follower lets go.
  static void disband(Commands& out);
  // A follower opens its gripper; any other robot starts looking afresh.
  void letGo(Commands& out);

  // The colour a follower's leader shows (the robot at the turret's bearing).
  static std::optional<Colour> leaderColour(const Readings& in);
  // Where a leader's follower is (rad), from the camera; nullopt if unseen.
  static std::optional<double> followerBearing(const Readings& in);
  // Downward IR readings over holes as obstacles for Avoidance, after `proximity`.
  std::span<const ProximityReading> withHoles(const Readings& in);

 private:
  void search(const Readings& in, double bearing, Commands& out);
  void approach(const Readings& in, const CameraBlob& seed, std::optional<double> goal,
                Commands& out);
  void turnOnTheSpot(double bearing, Commands& out) const;
  void follow(const Readings& in, std::optional<double> goal, Commands& out);

  void drive(double bearing, double speed, Commands& out) const;
  // Whether the downward IR sees a hole: a pair crosses it without turning.
  bool overHole(const Readings& in) const;
  long drawPatience();

  SelfAssemblyParams params_;
  RandomStream* random_;
  Avoidance avoidance_;
  Role role_ = Role::seeking;
  long countdown_;  // steps left seeking, as a seed, or closing
  std::vector<ProximityReading> obstacles_;
};

}  // namespace swarmsim::behaviours
