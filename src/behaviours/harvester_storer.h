#pragma once
// The harvester/storer foraging state machine of the sequential-task
// experiments (docs/controllers.md): harvesters fetch prey from the source
// and hand it over in the exchange zone, storers take it from there to the
// nest, and a switching rule moves a waiting robot to the other subtask.
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "behaviours/avoidance.h"
#include "behaviours/ground_zones.h"
#include "behaviours/self_assembly.h"
#include "behaviours/switching_rule.h"
#include "control/controller.h"
#include "control/params.h"
#include "control/sequential_task.h"

namespace swarmsim::behaviours {

struct HarvesterStorerParams {
  double speed = 0.1;                // m/s, travelling between zones
  double seek_speed = 0.05;          // m/s, a storer in the exchange zone
  double offer_speed = 0;            // m/s, an offering harvester in the zone; 0 stands still
  double avoidance_threshold = 0.1;  // proximity value above which an obstacle is perceived
  long theta_max = 1000;             // control steps, bound of the drawn switching threshold
  std::string strategy = "partitioned";  // or "non_partitioned": theta = 0
  std::string switching = "deterministic";  // or "sigmoid" (E2; SigmoidParams), "reinforced" (E4)
  double a = SigmoidParams{}.a;
  double c = SigmoidParams{}.c;
  std::string onset = "own_average";  // fixed | own_average | ratio
  double onset_steps = SigmoidParams{}.onset_steps;
  double window = SigmoidParams{}.window;
  double ratio_exponent = SigmoidParams{}.ratio_exponent;
  // The reinforced rule (ReinforcedParams); its average waits use onset_steps and window.
  std::string learning = "time";  // time | success
  double xi = ReinforcedParams{}.xi;
  double phi = ReinforcedParams{}.phi;
  double xi_success = ReinforcedParams{}.xi_success;
  double phi_success = ReinforcedParams{}.phi_success;
  double theta_initial = ReinforcedParams{}.theta_initial;
  double theta_spread = ReinforcedParams{}.theta_spread;
  double theta_min = ReinforcedParams{}.theta_min;
  double theta_max_reinforced = ReinforcedParams{}.theta_max;
  double response_steps = ReinforcedParams{}.response_steps;
  double floor_level = ZoneLevels{}.floor;
  double exchange_level = ZoneLevels{}.exchange;
  double nest_level = ZoneLevels{}.nest;
  double source_level = ZoneLevels{}.source;

  // Self-assembly (E3): the subtask whose robots travel as gripped pairs.
  std::string assemble_for = "none";  // none | harvest | store
  double pair_speed = 0.07;           // m/s, a leader with its follower
  SelfAssemblyParams assembly;
  // Stalls (E4): a wheel torque at or above stall_torque (N m; 0: never) for
  // stall_steps while driving, and the robot backs off for escape_steps.
  double stall_torque = 0;
  long stall_steps = 25;
  long escape_steps = 10;

  static ParamSchema<HarvesterStorerParams> schema();
};

// LED colours that show the robot's state. `offering` is the hand-over
// protocol: storers approach only robots that show it.
namespace signal {
inline constexpr Colour harvesting = colours::yellow;
inline constexpr Colour offering = colours::red;
inline constexpr Colour storing_empty = colours::blue;
inline constexpr Colour storing_loaded = colours::green;
// A pair's leader carrying prey to the exchange zone: its follower heads for
// the light (a leader fetching shows `harvesting`, and the follower heads away).
inline constexpr Colour leading_back{255, 160, 0};
}  // namespace signal

// The switching rule `params` ask for. A sigmoid or reinforced rule that
// replaces `previous` of its kind (a parameter change during the run) keeps
// what it learnt.
std::unique_ptr<SwitchingRule> makeSwitchingRule(const HarvesterStorerParams& params,
                                                 RandomStream& random,
                                                 const SwitchingRule* previous = nullptr);

// Whether `after` asks for another switching rule than `before` (a
// parameter change during the run): otherwise the rule, its drawn threshold
// and what it learnt stay.
bool switchingRuleChanges(const HarvesterStorerParams& before, const HarvesterStorerParams& after);

// The subtasks' names in ControllerStatus, in their order in the sequence.
using sequential_task::kHarvest;
using sequential_task::kStore;

class HarvesterStorer final : public Controller {
 public:
  static constexpr std::array<std::string_view, 2> kSubtasks{kHarvest, kStore};
  HarvesterStorer(const HarvesterStorerParams& params, const ControllerContext& context);
  // New parameters during a run (a scenario event); the robot keeps its
  // state, load and learnt waits.
  void reconfigure(const HarvesterStorerParams& params);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

 private:
  enum class State {
    fetching,    // harvester, empty: to the source
    bringing,    // harvester, carrying: to the exchange zone
    offering,    // harvester, carrying, in the exchange zone: waits for a storer
    seeking,     // storer, empty, in the exchange zone: looks for an offering harvester
    delivering,  // storer, carrying: to the nest
    returning,   // storer, empty: back to the exchange zone
  };
  struct Perception {
    Zone zone;
    bool carrying;
    std::optional<double> light;        // bearing, rad
    std::optional<CameraBlob> offerer;  // nearest robot showing signal::offering
  };
  struct Drive {
    double bearing = 0;             // rad, where to go
    double speed = 0;               // m/s; 0 stands still
    std::optional<double> partner;  // bearing of a robot to touch: not an obstacle
  };
  struct Action {
    Drive drive;
    Colour leds;
    PreyIntent prey;
  };

  Perception sense(const Readings& in);
  State harvesterNext(const Perception& seen) const;
  State storerNext(const Perception& seen) const;
  void applySwitchingRule(State before);
  Action harvesterAction(const Perception& seen) const;
  Action storerAction(const Perception& seen);
  Drive seek(const Perception& seen);
  // Wanders in the exchange zone, turning back into it over an edge (rad).
  double wanderInZone(const Perception& seen);
  double backIntoZone(const Perception& seen) const;
  Drive travel(double bearing) const { return {bearing, params_.speed, std::nullopt}; }
  void setWheels(const Drive& drive, std::span<const ProximityReading> proximity, Commands& out);
  bool harvesting() const;
  bool waiting() const {
    return state_ == State::offering || state_ == State::seeking || pair_waits_;
  }
  // Self-assembly: whether the subtask the robot is in needs a pair.
  bool needsPair() const;
  // Overrides the action's commands where the robot's role in a pair asks
  // for it; returns true when it has written every command.
  bool actInPair(const Readings& in, const Perception& seen, Action& action, Commands& out);
  std::optional<double> pairGoal(const Readings& in) const;
  bool escapeStall(const Readings& in, const Drive& drive, Commands& out);

  HarvesterStorerParams params_;
  RandomStream* random_;
  double control_step_;  // s
  ZoneRecogniser zones_;
  Avoidance avoidance_;
  std::unique_ptr<SwitchingRule> switching_;
  State state_ = State::fetching;
  long waited_ = 0;  // t_w, control steps
  bool own_prey_ = false;  // carries prey it harvested itself (switched while offering)
  bool perceives_obstacle_ = false;
  std::optional<double> light_at_zone_edge_;  // light bearing, last step a seeker was in the zone
  std::optional<SelfAssembly> assembly_;  // when a subtask needs a pair
  bool pair_waits_ = false;    // a follower whose leader waits in the exchange zone
  bool switching_over_ = false;  // switched, not yet able to work (t_TSD)
  std::string_view finished_;    // the subtask it finished a unit of this step
  long straining_ = 0;           // steps at stall_torque or above, in a row
  long escaping_ = 0;            // steps of backing off left
  bool escape_left_ = false;     // the side it turns to while backing off
};

}  // namespace swarmsim::behaviours
