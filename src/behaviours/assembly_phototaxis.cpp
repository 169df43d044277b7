#include "behaviours/assembly_phototaxis.h"

#include <cmath>

#include "behaviours/steering.h"

namespace swarmsim::behaviours {

namespace {
// Ground readings this close to disband_ground are on the disbanding zone.
constexpr double kGroundTolerance = 0.05;
// Half-width of the sector where a leader's follower echoes on its IR (rad).
constexpr double kFollowerHalfWidth = 0.6;
}  // namespace

ParamSchema<AssemblyPhototaxisParams> AssemblyPhototaxisParams::schema() {
  using P = AssemblyPhototaxisParams;
  ParamSchema<P> schema;
  schema.number("speed", &P::speed, "a leader's speed towards the light (m/s)", 0.001, 1)
      .number("disband_ground", &P::disband_ground,
              "floor grey level where pairs disband; negative: never (1)", -1, 1)
      .number("search_bearing", &P::search_bearing,
              "bearing from the light where robots look for partners (rad)", -4, 4)
      .include(SelfAssemblyParams::schema(), &P::assembly);
  return schema;
}

AssemblyPhototaxis::AssemblyPhototaxis(const AssemblyPhototaxisParams& params,
                                       const ControllerContext& context)
    : params_(params),
      assembly_(params.assembly, *context.random),
      avoidance_(0.1, *context.random) {}

void AssemblyPhototaxis::step(const Readings& in, Commands& out) {
  assembly_.sense(in);
  const double light = lightBearing(in.light).value_or(0);
  if (assembly_.role() != SelfAssembly::Role::leader) {
    disbanding_ = false;
    return assembly_.act(in, wrapBearing(light + params_.search_bearing), light, out);
  }
  const bool on_zone = params_.disband_ground >= 0 && !in.ground.empty() &&
                       std::abs(in.ground.front().value - params_.disband_ground) < kGroundTolerance;
  disbanding_ = disbanding_ || on_zone;
  if (disbanding_) return SelfAssembly::disband(out);
  out.leds = colours::yellow;
  std::optional<Sector> follower;
  if (const auto bearing = SelfAssembly::followerBearing(in))
    follower = Sector{*bearing, kFollowerHalfWidth};
  assembly_.lead(in, avoidance_.bearing(light, in.proximity, follower), params_.speed, out);
}

ControllerStatus AssemblyPhototaxis::status() const {
  return {assembly_.assembled() ? "assembled" : "alone", false, false};
}

}  // namespace swarmsim::behaviours
