// The hand-bot's cameras: one in the nose looking forward between the arms,
// turning with the nose, and one in each hand's palm looking along the arm,
// turning with the hand. Blob detection as on the real robot: lit robots,
// objects and shelf parts in a square pinhole image, with their colour, image
// position and apparent size. Walls and shelves hide what lies behind them.
#include <algorithm>
#include <cmath>
#include <string>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

enum class Mount { nose, left_hand, right_hand };

struct ArmCameraParams {
  std::string mount = "nose";     // nose, left_hand or right_hand
  double range = 1.5;             // m, lens to what it sees
  double field_of_view = 1.0;     // rad, the square image's full angle side to side
};

class ArmCamera : public Sensor {
 public:
  static constexpr const char* kOnePer = "mount";  // each mount's image is a reading of its own
  explicit ArmCamera(const ArmCameraParams& p)
      : p_(p),
        mount_(p.mount == "left_hand"    ? Mount::left_hand
               : p.mount == "right_hand" ? Mount::right_hand
                                         : Mount::nose),
        tan_half_field_(std::tan(p.field_of_view / 2)) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    std::vector<ViewBlob>& seen = mount_ == Mount::nose ? out.nose_camera
                                  : mount_ == Mount::left_hand ? out.hand_cameras[0]
                                                               : out.hand_cameras[1];
    seen.clear();
    const world::World& world = context.world;
    if (world.movingLinkCount(context.body) == 0) return;  // at a level of detail without arms
    const world::LinkPose link = world.movingLink(context.body, static_cast<std::size_t>(mount_));
    const world::Vec3 forward = link.orientation * world::Vec3::UnitX();
    const world::Vec3 right = link.orientation * -world::Vec3::UnitY();
    const world::Vec3 up = link.orientation * world::Vec3::UnitZ();
    // A palm camera looks out of the hand's front face.
    const double palm =
        mount_ == Mount::nose ? 0 : world.spec(context.body).climbing.arms.hand_size.x() / 2;
    const world::Vec3 lens = link.position + palm * forward;
    // `point` shows in the image; `surface`, its point nearest the lens,
    // must be in sight.
    const auto see = [&](SeenKind kind, Colour colour, const world::Vec3& point,
                         const world::Vec3& surface, double radius) {
      const world::Vec3 ray = point - lens;
      const double depth = ray.dot(forward), distance = ray.norm();
      if (depth <= 0 || distance > p_.range) return;
      const double x = ray.dot(right) / depth / tan_half_field_;
      const double y = ray.dot(up) / depth / tan_half_field_;
      if (std::abs(x) > 1 || std::abs(y) > 1 || !world.inLineOfSight(lens, surface)) return;
      const double size = 2 * std::asin(std::min(1.0, radius / distance)) / p_.field_of_view;
      seen.push_back({kind, colour, x, y, withNoise(size, context)});
    };
    for (world::BodyId other : context.nearby)
      if (const Colour leds = context.signals[other].leds; !leds.isOff()) {
        const world::Vec3 centre = onAxis(world, other, world.spec(other).height / 2);
        see(SeenKind::robot, leds, centre, centre, world.spec(other).radius);
      }
    const auto& obstacles = world.definition().obstacles;
    for (std::size_t index = 0; index < obstacles.size(); ++index) {
      const world::Vec3 centre = world.obstaclePosition(index);
      const world::Vec3 half = obstacles[index].size / 2;
      const Eigen::Quaterniond turn = world.obstacleOrientation(index);
      const world::Vec3 nearest =
          centre + turn * (turn.conjugate() * (lens - centre)).cwiseMax(-half).cwiseMin(half);
      const Colour colour = paint(obstacles[index].shownColour());
      // An object shows at its centre, as big as its largest side; a
      // shelf's board or post, large, at its point nearest the lens, as
      // thick as it is.
      if (world.obstacleRole(index) == world::ObstacleRole::object)
        see(SeenKind::object, colour, centre, nearest, half.maxCoeff());
      else
        see(SeenKind::shelf, colour, nearest, nearest, half.minCoeff());
    }
  }

  double bodyReach() const override { return p_.range; }

 private:
  ArmCameraParams p_;
  Mount mount_;
  double tan_half_field_;
};

}  // namespace

void registerArmCamera(SensorRegistry& registry) {
  using P = ArmCameraParams;
  registry.add<ArmCamera, P>(
      std::string(device_types::kArmCamera),
      "hand-bot camera in the nose or a hand's palm: lit robots, objects and shelf parts ahead, "
      "their colour, image position and apparent size; walls and shelves hide",
      ParamSchema<P>()
          .choice("mount", &P::mount, {"nose", "left_hand", "right_hand"},
                  "where it is: in the nose, looking forward, or in a hand's palm, along the arm")
          .number("range", &P::range, "how far things are seen, from the lens (m)", 0.01, 20)
          .number("field_of_view", &P::field_of_view,
                  "the square image's full angle side to side (rad)", 0.01, 3));
}

}  // namespace swarmsim::robots
