// The rotating long-range distance scanner: a range finder that turns about
// the body's axis in its horizontal plane, taking `count` readings a turn.
// Each control step reports the readings it swept in the step before: its
// angle follows the run's clock, so it needs no state of its own.
#include <algorithm>
#include <cmath>
#include <limits>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct DistanceScannerParams {
  long count = 24;                   // readings per turn, evenly spaced from the front
  double range = 1.5;                // m, from the body's rim (on a link: from the link)
  double height = 0.1;               // m above the body's bottom (on a link: above its origin)
  double rotation_speed = 2 * M_PI;  // rad/s, counter-clockwise
  std::string link;                  // the URDF link it sits on; empty: the body's axis
};

class DistanceScanner : public Sensor {
 public:
  explicit DistanceScanner(const DistanceScannerParams& p) : p_(p), ring_(p.count, 0) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    // The readings passed between t - dt and t: those after the one passed
    // at t - dt, up to the one passed at t, at most a turn.
    const double t = context.world.time(), dt = context.world.definition().physics.control_step;
    // Turns first: at a whole number of turns a second, whole seconds pass
    // whole numbers of readings exactly.
    const double per_second = p_.rotation_speed / (2 * M_PI) * static_cast<double>(p_.count);
    const auto passed = [&](double at) { return static_cast<long>(std::floor(per_second * at)); };
    const long last = passed(t);
    const long swept = std::min(p_.count, last - passed(t - dt));
    const auto first =
        static_cast<std::size_t>(((last - swept + 1) % p_.count + p_.count) % p_.count);
    auto& distances = out.scratch_distances;
    distances.resize(static_cast<std::size_t>(swept));
    // The swept readings in ring order, wrapping past the last at most once.
    const std::span<const world::Vec2> directions(ring_.directions);
    const std::size_t before_wrap = std::min(distances.size(), directions.size() - first);
    const auto measure = [&](std::span<const world::Vec2> rays, std::span<double> into) {
      if (rays.empty()) return;
      if (!context.mount)
        return context.world.rimRayDistances(context.body, p_.height, rays, p_.range, context.nearby, into);
      // On a link: from `height` above its origin, in its horizontal plane.
      const world::LinkPose& at = *context.mount;
      const world::Vec3 ahead = at.orientation * world::Vec3::UnitX();
      context.world.rayDistances(context.body, at.position + world::Vec3(0, 0, p_.height),
                                 std::atan2(ahead.y(), ahead.x()), rays, p_.range, context.nearby, into);
    };
    measure(directions.subspan(first, before_wrap), std::span(distances).first(before_wrap));
    measure(directions.first(distances.size() - before_wrap),
            std::span(distances).subspan(before_wrap));
    out.distance_scanner.resize(distances.size());
    for (std::size_t i = 0; i < distances.size(); ++i)
      out.distance_scanner[i] = {ring_.angles[(first + i) % ring_.angles.size()],
                                 distances[i] >= p_.range ? std::numeric_limits<double>::infinity()
                                                          : withNoise(distances[i], context)};
  }

  double bodyReach() const override { return p_.range; }

 private:
  DistanceScannerParams p_;
  SensorRing ring_;
};

}  // namespace

void registerDistanceScanner(SensorRegistry& registry) {
  using P = DistanceScannerParams;
  registry.add<DistanceScanner, P>(
      std::string(device_types::kDistanceScanner),
      "rotating distance scanner: the distance from the rim to the first wall, robot or obstacle "
      "at the angles swept in the last control step",
      ParamSchema<P>()
          .integer("count", &P::count, "readings per turn, evenly spaced from the front", 1, 3600)
          .number("range", &P::range, "how far it measures, from the body's rim (m)", 0.01, 50)
          .number("height", &P::height, "the scanner above the body's bottom (m)", 0, 3)
          .number("rotation_speed", &P::rotation_speed,
                  "how fast it turns, counter-clockwise (rad/s); a turn a step or faster reads "
                  "every angle every step",
                  0.01, 1000)
          .text("link", &P::link,
                "the URDF link it sits on (none: the body's axis, distances from the rim); its height "
                "then above that link's origin, its distances from there"));
}

}  // namespace swarmsim::robots
