// The upward camera on top of the body: robots above it (eye-bots), each
// seen at the centre of its bottom, in a cone about the body's axis; walls
// and shelves hide them, robots do not.
#include <cmath>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct UpwardCameraParams {
  double range = 3.0;           // m, camera to the robot's bottom
  double field_of_view = M_PI;  // rad, the cone's full angle about the body's axis
};

class UpwardCamera : public Sensor {
 public:
  explicit UpwardCamera(const UpwardCameraParams& p)
      : p_(p), cos_half_field_(std::cos(p.field_of_view / 2)) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    out.upward_camera.clear();
    const world::World& world = context.world;
    const Eigen::Quaterniond body = world.orientation(context.body);
    const world::Vec3 up = body * world::Vec3::UnitZ();
    const world::Vec3 lens = onAxis(world, context.body, world.spec(context.body).height);
    forEachRobotInView(
        context, lens,
        [&](world::BodyId other) -> std::optional<world::Vec3> {
          const world::Vec3 bottom = world.position(other);
          const world::Vec3 offset = bottom - lens;
          const double along = offset.dot(up);
          // Above the lens, within range and within the cone.
          if (along <= 0 || offset.squaredNorm() > p_.range * p_.range ||
              along < cos_half_field_ * offset.norm())
            return std::nullopt;
          return bottom;
        },
        [&](world::BodyId other, const world::Vec3& offset) {
          const auto [bearing, elevation] = bearingElevation(body.conjugate() * offset);
          out.upward_camera.push_back({context.signals[other].leds, bearing, elevation});
        });
  }

  double bodyReach() const override { return p_.range; }

 private:
  UpwardCameraParams p_;
  double cos_half_field_;
};

}  // namespace

void registerUpwardCamera(SensorRegistry& registry) {
  using P = UpwardCameraParams;
  registry.add<UpwardCamera, P>(
      std::string(device_types::kUpwardCamera),
      "camera on top looking up: LED colour, bearing and elevation of robots above in range; walls "
      "and shelves hide",
      ParamSchema<P>()
          .number("range", &P::range, "how far robots are seen, camera to their bottom (m)", 0.01,
                  50)
          .number("field_of_view", &P::field_of_view,
                  "the cone's full angle about the body's axis; only what is above the lens "
                  "counts (rad)",
                  0.01, 2 * M_PI));
}

}  // namespace swarmsim::robots
