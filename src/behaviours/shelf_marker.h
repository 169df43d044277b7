#pragma once
// The eye-bot's part in the warehouse (E6): find a shelf and mark it. It
// takes off from the storage, looks down for objects, picks the nearest of
// a type no other eye-bot has claimed (it hears their claims by range and
// bearing), flies towards it below the shelf's top until its distance
// scanner finds the shelf `stand_off` ahead, and attaches to the ceiling
// there. Hanging, it shows the type's colour and broadcasts it: the beacon
// foot-bots of that line head for. Local sensing only: its downward camera,
// scanner, odometry, magnet and range and bearing.
#include <array>
#include <cmath>
#include <vector>
#include <optional>
#include <span>
#include <string_view>

#include "behaviours/flight.h"
#include "control/controller.h"
#include "control/surroundings.h"

namespace swarmsim::behaviours {

// What an eye-bot marking a shelf broadcasts (range and bearing).
namespace shelf_beacon {
inline constexpr std::uint8_t kTag = 'S';  // message[0]
// message[1]: the type by its colour, the colour channel that dominates
// (objects are painted blue or red).
enum class Type : std::uint8_t { none = 0, blue = 1, red = 2 };
// message[2]: 0 while it goes there, 1 once it hangs over the shelf's foot.
// An eye-bot that has not chosen yet sends type none. message[3]: its rank,
// drawn at random: of two that claim one type, the lower chooses again.
Type typeOf(Colour paint);
Colour colourOf(Type type);
struct Heard {
  Type type;  // none: an eye-bot that has not chosen yet
  bool marking;
  std::uint8_t rank;
  double bearing, horizontal_distance;  // rad, body frame; m
};
// Any eye-bot's message; nullopt for others'.
std::optional<Heard> decode(const RangeAndBearingPacket& packet);
Message encode(Type type, bool marking, std::uint8_t rank);
// The nearest eye-bot heard marking a shelf, of `type` unless that is none.
std::optional<Heard> nearestMarking(std::span<const RangeAndBearingPacket> packets, Type type = Type::none);
}  // namespace shelf_beacon

struct EyebotShelfMarkerParams {
  double altitude = 1.2;     // m, below the shelves' top boards, so the scanner finds them
  double speed = 0.3;        // m/s towards the shelf
  double stand_off = 0.8;    // m from the shelf at which it stops and climbs to the ceiling
  double climb_speed = 0.1;  // m/s, up to the ceiling
  double choose_within = 4;  // s: it picks a shelf at a random time in this, after take-off

  static ParamSchema<EyebotShelfMarkerParams> schema();
};

class EyebotShelfMarker final : public Controller {
 public:
  static constexpr std::array<std::string_view, 7> kDevices{
      "flight", "optical_flow", "altimeter", "ceiling_magnet", "downward_camera",
      "distance_scanner", "range_and_bearing"};
  static constexpr std::array<std::string_view, 6> kSubtasks{"take_off", "choose_shelf", "go_to_shelf",
                                                             "attach", "mark", "failed"};
  EyebotShelfMarker(const EyebotShelfMarkerParams& params, const ControllerContext& context);
  static std::vector<MisfitParam> misfits(const EyebotShelfMarkerParams& params,
                                          const Surroundings& around);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

 private:
  enum class Phase { take_off, choose_shelf, go_to_shelf, attach, mark, failed };
  void enter(Phase phase);
  void choose(const Readings& in);
  void goToShelf(const Readings& in, Commands& out);

  EyebotShelfMarkerParams params_;
  double control_step_;
  Phase phase_ = Phase::take_off;
  long steps_in_phase_ = 0;
  double choose_at_;  // s after take-off
  std::uint8_t rank_;
  FlightPlan plan_;
  shelf_beacon::Type type_ = shelf_beacon::Type::none;
  double bearing_ = 0;  // rad, odometry frame, to the shelf's object
  struct Sweep {
    double angle;     // rad, odometry frame
    double distance;  // m
    double time;      // s into go_to_shelf
  };
  std::vector<Sweep> sweep_;  // the scanner's readings of the last turn
  Point3 hover_;
};

}  // namespace swarmsim::behaviours
