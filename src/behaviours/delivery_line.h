#pragma once
// One delivery line of the warehouse (E6): collect (+) transport. The
// hand-bot collects: it climbs the shelf, takes the object and comes down
// holding it, then lights its LEDs to be carried. Foot-bots transport: each
// waits near the shelf's foot until it sees the lit hand-bot, drives to it
// and grips its ring; with the team gripped they lift it, turn to the light
// over the storage and carry it there, each giving way to the pull it feels;
// each lets go on the storage, and the hand-bot, held by no one any more,
// opens its claw: the object drops into the storage. Local sensing only: the hand-bot feels the grips on its ring,
// the foot-bots see its LEDs and each other's.
#include <array>
#include <span>
#include <string>
#include <string_view>

#include "behaviours/avoidance.h"
#include "behaviours/handbot_climb.h"
#include "behaviours/shelf_marker.h"
#include "control/controller.h"
#include "control/device_types.h"
#include "control/params.h"
#include "control/surroundings.h"

namespace swarmsim::behaviours {

// What the line's robots show with their LEDs.
namespace line_signal {
inline constexpr Colour collecting = colours::orange;  // a hand-bot at its shelf, climbing for an object
inline constexpr Colour carry_me = colours::magenta;  // a hand-bot holding an object, on the floor
inline constexpr Colour marking = colours::white;     // a porter waiting at a shelf's foot
inline constexpr Colour gripping = colours::cyan;     // a porter holding the hand-bot's ring
inline constexpr Colour aligned = colours::green;     // a porter facing the light under the ring, or carrying
inline constexpr Colour arrived = colours::yellow;    // a porter in the storage, or told so by one
}  // namespace line_signal

// What a hand-bot of a line broadcasts (range and bearing): its line, so
// that the porters round it know which line they work, whatever beacon
// brought them there.
namespace line_beacon {
inline constexpr std::uint8_t kTag = 'H';  // message[0]; message[1]: shelf_beacon::Type
Message encode(shelf_beacon::Type line);
// The line of the nearest hand-bot heard within `within` m horizontally;
// none if none.
shelf_beacon::Type nearestLine(std::span<const RangeAndBearingPacket> packets, double within);
}  // namespace line_beacon

struct HandbotCollectorParams {
  HandbotClimbParams climb;  // its `keep` is always on: it holds the object for the porters
  long team = 3;             // porters that must hold its ring before it rides
  // The line it works in, that of the shelf it stands at: its status names
  // it (collect_blue); "none" for a scenario of one line (collect).
  std::string line = "none";

  static ParamSchema<HandbotCollectorParams> schema();
};

class HandbotCollector final : public Controller {
 public:
  static constexpr std::array<std::string_view, 7> kDevices{
      device_types::kRopeLauncher,   device_types::kRope,          device_types::kArms,
      device_types::kArmEncoders,    device_types::kGrippableRing, device_types::kLedRing,
      device_types::kRangeAndBearing};
  static constexpr std::array<std::string_view, 6> kSubtasks{
      "collect", "wait_for_porters", "ride", "done", "collect_blue", "collect_red"};
  HandbotCollector(const HandbotCollectorParams& params, const ControllerContext& context);
  static std::vector<MisfitParam> misfits(const HandbotCollectorParams& params,
                                          const Surroundings& around);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

 private:
  enum class Phase { collect, wait_for_porters, ride, done };
  HandbotCollectorParams params_;
  HandbotClimb climb_;
  Phase phase_ = Phase::collect;
  std::string_view finished_;
  shelf_beacon::Type line_;  // that of its shelf; none for a scenario of one line
  // collect_blue or collect_red on a line, else collect.
  std::string_view collectSubtask() const;
};

struct HandbotPorterParams {
  double approach_speed = 0.04;  // m/s
  double creep_speed = 0.01;     // m/s, the last centimetres to the ring
  double creep_distance = 0.35;  // m, centre to centre, from which it creeps
  double grip_proximity = 0.7;   // front IR reading at which its jaw is at the ring
  double contact_proximity = 0.86;  // front IR reading above which it backs off
  long team = 3;                 // porters, itself included, that lift the hand-bot together
  double aligned_within = 0.05;  // rad off the light's bearing that counts as facing it
  double align_time = 40;        // s turning to the light at most, when team-mates do not show aligned
  double speed = 0.1;            // m/s carrying
  // s it carries on once it, or a team-mate it sees, is over the storage,
  // so that the whole team and its load are in before they let go.
  double into_storage = 8;
  double storage_level = 0.3;    // grey level of the storage
  double floor_level = 1.0;      // grey level of the floor around it
  // E6: it picks a line whose shelf an eye-bot marks and heads for that
  // beacon; else (one line) it waits where it stands.
  bool find_line = false;
  double blue_share = 0.5;       // chance it picks the blue line when it hears both
  double go_speed = 0.15;        // m/s to a shelf
  double mark_distance = 0.5;    // m from the hand-bot at which it waits, centre to centre
  double settle_time = 15;       // s waiting before it counts the markers closer than itself
  double give_up_after = 90;     // s going to a shelf without seeing its hand-bot

  static ParamSchema<HandbotPorterParams> schema();
};

class HandbotPorter final : public Controller {
 public:
  static constexpr std::array<std::string_view, 6> kDevices{
      device_types::kGripper,       device_types::kDifferentialDrive,
      device_types::kLightRing,     device_types::kOmnidirectionalCamera,
      device_types::kGroundSensors, device_types::kTraction};
  // Its phases; with `find_line`, a porter of a line reports the line's
  // transport subtask instead, and find_line until it has one.
  static constexpr std::array<std::string_view, 11> kSubtasks{
      "wait",   "approach", "grip", "wait_for_team", "align",         "transport",
      "arrive", "done",     "find_line", "transport_blue", "transport_red"};
  static std::vector<MisfitParam> misfits(const HandbotPorterParams& params, const Surroundings& around);
  HandbotPorter(const HandbotPorterParams& params, const ControllerContext& context);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

 private:
  enum class Phase { wait, approach, grip, wait_for_team, align, transport, arrive, done, find_line, go_to_line };
  void approach(const Readings& in, Commands& out);
  void findLine(const Readings& in);
  void goToLine(const Readings& in, Commands& out);
  // Waiting at the shelf's foot: it keeps `mark_distance` from the hand-bot
  // and spreads from the other markers. Once the hand-bot holds its object,
  // the `team` nearest it go for its ring; one with `team` markers nearer
  // than itself after `settle_time` leaves for the other line.
  void mark(const Readings& in, Commands& out);
  double inPhase() const { return static_cast<double>(steps_in_phase_) * control_step_; }  // s
  // transport_blue or transport_red on a line, else transport.
  std::string_view transportSubtask() const;
  bool onStorage(const Readings& in) const;
  // Porters seen near it showing `showing`.
  static long teamMates(const Readings& in, Colour showing);

  HandbotPorterParams params_;
  double control_step_;
  Phase phase_ = Phase::wait;
  long steps_in_phase_ = 0;
  std::string_view finished_;
  RandomStream* random_;
  Avoidance avoidance_;
  shelf_beacon::Type line_ = shelf_beacon::Type::none;
  shelf_beacon::Type leaving_ = shelf_beacon::Type::none;  // the line it left for being one too many
};

}  // namespace swarmsim::behaviours
