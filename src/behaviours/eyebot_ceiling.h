#pragma once
// The eye-bot's ceiling routine: take off, fly forward, attach to the
// ceiling above, hang there with the rotors off, detach and land. If the
// ceiling does not take the magnet it lands where it is.
#include <array>
#include <string_view>

#include "behaviours/flight.h"
#include "control/controller.h"
#include "control/device_types.h"
#include "control/surroundings.h"

namespace swarmsim::behaviours {

struct EyebotCeilingParams {
  double altitude = 1.0;        // m, cruising height
  double distance = 3.0;        // m forward of the start, odometry x
  double climb_speed = 0.1;     // m/s, up to the ceiling
  double hang_time = 20;        // s on the ceiling
  double drop = 0.5;            // m below the ceiling after letting go
  double descent_speed = 0.2;   // m/s, landing

  static ParamSchema<EyebotCeilingParams> schema();
};

class EyebotCeiling final : public Controller {
 public:
  static constexpr std::array<std::string_view, 4> kDevices{
      device_types::kFlight, device_types::kOpticalFlow, device_types::kAltimeter,
      device_types::kCeilingMagnet};
  // Its flight plan's manoeuvres (flight.h), then how the plan ended.
  static constexpr std::array<std::string_view, 8> kSubtasks{
      "take_off", "go_to_point", "attach_to_ceiling", "hang_from_ceiling", "detach_from_ceiling",
      "land", "done", "failed"};
  EyebotCeiling(const EyebotCeilingParams& params, const ControllerContext& context);
  // Its cruise under the ceiling; its goal inside the arena when the group
  // sets the robots' heading.
  static std::vector<MisfitParam> misfits(const EyebotCeilingParams& params,
                                          const Surroundings& around);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

 private:
  FlightPlan plan_;
};

}  // namespace swarmsim::behaviours
