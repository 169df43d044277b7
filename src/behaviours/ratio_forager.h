#pragma once
// E5's forager (scenarios/parallel/ratio.yaml, docs/controllers.md): foot-bots
// fetch blue or red prey from sources at the two ends of the arena and bring
// it to the nest under the light between them, T = blue || red, and the swarm
// must deliver the two in a target ratio. Each robot works on one type at a
// time and, after each delivery, may switch to the other with a threshold
// rule whose stimulus is the other type's deficit as the robot estimates it
// locally: from the loads it sees other robots carry (their LEDs show the
// type they carry) and, in the communicating variant, from its neighbours'
// estimates by range and bearing. No robot knows what the swarm delivered.
#include <array>
#include <string_view>

#include "behaviours/avoidance.h"
#include "behaviours/ground_zones.h"
#include "control/controller.h"
#include "control/device_types.h"
#include "control/params.h"
#include "control/surroundings.h"

namespace swarmsim::behaviours {

inline constexpr std::string_view kBlue = "blue";
inline constexpr std::string_view kRed = "red";

// What the floor says: the two sources at the ends, the nest between them,
// and the floor of each half, painted apart so that a robot knows which
// side it is on.
enum class RatioZone { blue_source, red_source, nest, blue_side, red_side };

struct RatioForagerParams {
  double blue_share = 2.0 / 3;  // the target share of blue in what is delivered: 2 : 1
  std::string start = "random";  // blue, red, or random (half each)
  // The threshold rule: after a delivery, switch to the other type with
  // probability s^n / (s^n + theta^n), s the other type's estimated deficit.
  double threshold = 0.1;
  double steepness = 2;
  // How much each load seen (or delivered) moves the estimate of the blue
  // share: an exponential average over observations.
  double learning_rate = 0.02;
  // Range-and-bearing: broadcast the estimate and move it towards the
  // neighbours' by this share each step (0: no messages).
  double consensus_rate = 0;
  double speed = 0.1;  // m/s
  double avoidance_threshold = 0.1;
  double blue_source_level = 0.0, red_source_level = 0.15, nest_level = 0.35;
  double blue_side_level = 0.7, red_side_level = 1.0;

  static ParamSchema<RatioForagerParams> schema();
};

class RatioForager final : public Controller {
 public:
  static constexpr std::array<std::string_view, 2> kSubtasks{kBlue, kRed};
  static constexpr std::array<std::string_view, 5> kDevices{
      device_types::kDifferentialDrive, device_types::kLightRing, device_types::kGroundSensors,
      device_types::kOmnidirectionalCamera, device_types::kPreyHolder};
  RatioForager(const RatioForagerParams& params, const ControllerContext& context);
  // Messages need a range-and-bearing device.
  static std::vector<MisfitParam> misfits(const RatioForagerParams& params, const Surroundings& around);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

  // Its estimate of the blue share of deliveries, in [0, 1].
  double blueEstimate() const { return blue_estimate_; }

 private:
  enum class State { outbound, crossing, passing, inbound };
  bool blue() const { return type_ == kBlue; }
  void observe(const Readings& in, RatioZone zone);
  void delivered();
  double bearing(const Readings& in, RatioZone zone);

  RatioForagerParams params_;
  RandomStream* random_;
  Avoidance avoidance_;
  GroundRecogniser<RatioZone, 5> zones_;
  std::string_view type_;
  State state_ = State::outbound;
  bool carrying_ = false;
  std::string_view carried_;  // the type of what it carries (its source's prey)
  double blue_estimate_ = 0.5;
  std::string_view finished_;
  bool perceives_obstacle_ = false;
};

}  // namespace swarmsim::behaviours
