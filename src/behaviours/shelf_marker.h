#pragma once
// The eye-bot's part in the warehouse (E6): find a shelf and mark it. It
// takes off from the storage, looks down for objects and picks the nearest
// of the type fewest other eye-bots claim (it hears their claims by range
// and bearing), leaving out shelves it sees marked; it flies towards it
// below the shelf's top until its distance scanner finds the shelf
// `stand_off` ahead, and attaches to the ceiling there unless another
// eye-bot already hangs at that shelf. Hanging, it shows the type's colour
// and broadcasts it: the beacon foot-bots of that line head for. One that
// finds no shelf left rests on the ceiling. Local sensing only: its
// downward camera, scanner, odometry, magnet and range and bearing.
#include <array>
#include <cmath>
#include <vector>
#include <optional>
#include <span>
#include <string_view>

#include "behaviours/flight.h"
#include "control/controller.h"
#include "control/device_types.h"
#include "control/surroundings.h"

namespace swarmsim::behaviours {

// What an eye-bot marking a shelf broadcasts (range and bearing).
namespace shelf_beacon {
inline constexpr std::uint8_t kTag = 'S';  // message[0]
// message[1]: the type by its colour, the colour channel that dominates
// (objects are painted blue or red).
enum class Type : std::uint8_t { none = 0, blue = 1, red = 2 };
// message[2]: 0 while it goes there, 2 while it climbs to the ceiling at
// the shelf, 1 once it hangs there. An eye-bot that has not chosen yet, or
// rests, sends type none. message[3]: its rank, drawn at random: of two
// that set off for one type, the lower may choose again.
Type typeOf(Colour paint);
Colour colourOf(Type type);
struct Heard {
  Type type;  // none: an eye-bot that has not chosen yet
  bool marking;
  bool at_shelf;  // marking, or climbing to the ceiling to mark
  std::uint8_t rank;
  double bearing, horizontal_distance;  // rad, body frame; m
};
// Any eye-bot's message; nullopt for others'.
std::optional<Heard> decode(const RangeAndBearingPacket& packet);
enum class Stage : std::uint8_t { going = 0, marking = 1, attaching = 2 };
Message encode(Type type, Stage stage, std::uint8_t rank);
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
      device_types::kFlight,         device_types::kOpticalFlow,    device_types::kAltimeter,
      device_types::kCeilingMagnet,  device_types::kDownwardCamera, device_types::kDistanceScanner,
      device_types::kRangeAndBearing};
  static constexpr std::array<std::string_view, 7> kSubtasks{"take_off", "choose_shelf", "go_to_shelf",
                                                             "attach", "mark", "rest", "failed"};
  EyebotShelfMarker(const EyebotShelfMarkerParams& params, const ControllerContext& context);
  static std::vector<MisfitParam> misfits(const EyebotShelfMarkerParams& params,
                                          const Surroundings& around);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

 private:
  enum class Phase { take_off, choose_shelf, go_to_shelf, attach, mark, rest, failed };
  struct Choice {
    shelf_beacon::Type type;
    double bearing;  // rad, odometry frame
  };
  void enter(Phase phase);
  // The nearest object of the type fewest others claim, of a shelf it does
  // not know marked.
  std::optional<Choice> choice(const Readings& in) const;
  void goTo(const Choice& choice);
  void chooseAgain(const Readings& in);
  void lookElsewhere(const Readings& in);
  bool secondMarker(const Readings& in) const;
  void leaveShelf(const OpticalFlowReading& at);
  // kBackOff back from where it is, away from the shelf, at its altitude.
  Point3 backedOff(const OpticalFlowReading& at) const;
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
  double last_seen_ = 0;  // s into go_to_shelf it last saw the object
  Point3 progress_{};  // where it last was kStuckDistance from the place before (m, odometry), and when (s)
  // Where it found shelves marked by others, odometry frame (m).
  std::vector<std::array<double, 2>> marked_;
  bool yielded_ = false;  // it went for the other type, on this way, for one of higher rank
  int attach_failures_ = 0;
  int looks_ = 0;  // times it found no shelf to choose and looked elsewhere
  struct Sweep {
    double angle;     // rad, odometry frame
    double distance;  // m
    double time;      // s into go_to_shelf
  };
  std::vector<Sweep> sweep_;  // the scanner's readings of the last turn
  Point3 hover_;
};

}  // namespace swarmsim::behaviours
