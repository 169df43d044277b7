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
#include <string_view>

#include "behaviours/handbot_climb.h"
#include "control/controller.h"
#include "control/params.h"
#include "control/surroundings.h"

namespace swarmsim::behaviours {

// What the line's robots show with their LEDs.
namespace line_signal {
inline constexpr Colour carry_me = colours::magenta;  // a hand-bot holding an object, on the floor
inline constexpr Colour gripping = colours::cyan;     // a porter holding the hand-bot's ring
inline constexpr Colour aligned = colours::green;     // a porter facing the light under the ring, or carrying
inline constexpr Colour arrived = colours::yellow;    // a porter in the storage, or told so by one
}  // namespace line_signal

struct HandbotCollectorParams {
  HandbotClimbParams climb;  // its `keep` is always on: it holds the object for the porters
  long team = 3;             // porters that must hold its ring before it rides

  static ParamSchema<HandbotCollectorParams> schema();
};

class HandbotCollector final : public Controller {
 public:
  static constexpr std::array<std::string_view, 6> kDevices{"rope_launcher", "rope", "arms",
                                                            "arm_encoders", "grippable_ring",
                                                            "led_ring"};
  static constexpr std::array<std::string_view, 4> kSubtasks{"collect", "wait_for_porters", "ride",
                                                             "done"};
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
};

struct HandbotPorterParams {
  double approach_speed = 0.04;  // m/s
  double creep_speed = 0.01;     // m/s, the last centimetres to the ring
  double creep_distance = 0.35;  // m, centre to centre, from which it creeps
  double grip_proximity = 0.7;   // front IR reading at which its jaw is at the ring
  double contact_proximity = 0.93;  // front IR reading above which it backs off
  long team = 3;                 // porters, itself included, that lift the hand-bot together
  double aligned_within = 0.05;  // rad off the light's bearing that counts as facing it
  double align_time = 40;        // s turning to the light at most, when team-mates do not show aligned
  double speed = 0.1;            // m/s carrying
  // s it carries on once it, or a team-mate it sees, is over the storage,
  // so that the whole team and its load are in before they let go.
  double into_storage = 8;
  double storage_level = 0.3;    // grey level of the storage
  double floor_level = 1.0;      // grey level of the floor around it

  static ParamSchema<HandbotPorterParams> schema();
};

class HandbotPorter final : public Controller {
 public:
  static constexpr std::array<std::string_view, 6> kDevices{
      "gripper",  "differential_drive", "light_ring", "omnidirectional_camera", "ground_sensors",
      "traction"};
  static constexpr std::array<std::string_view, 8> kSubtasks{
      "wait", "approach", "grip", "wait_for_team", "align", "transport", "arrive", "done"};
  HandbotPorter(const HandbotPorterParams& params, const ControllerContext& context);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

 private:
  enum class Phase { wait, approach, grip, wait_for_team, align, transport, arrive, done };
  void approach(const Readings& in, Commands& out);
  bool onStorage(const Readings& in) const;
  // Porters seen near it showing `showing`.
  static long teamMates(const Readings& in, Colour showing);

  HandbotPorterParams params_;
  double control_step_;
  Phase phase_ = Phase::wait;
  long steps_in_phase_ = 0;
  std::string_view finished_;
};

}  // namespace swarmsim::behaviours
