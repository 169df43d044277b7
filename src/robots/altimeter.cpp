// The eye-bot's altimeter: a range finder looking down at the ground below
// and a barometer.
#include <algorithm>
#include <cmath>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

// An isothermal atmosphere at 15 C with the floor at sea level:
// p = p0 exp(-z / H), H = R T / (M g).
constexpr double kSeaLevelPressure = 101325;  // Pa
constexpr double kScaleHeight = 8434;         // m

struct AltimeterParams {
  double range = 4.0;  // m
};

class Altimeter : public Sensor {
 public:
  explicit Altimeter(const AltimeterParams& p) : p_(p) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const auto* flight = context.world.part<world::FlightControl>(context.body);
    const double altitude = withNoise(flight ? flight->state().altitude : 0.0, context);
    // The noise is on the height the pressure tells, not on the pressure:
    // 10 % of 101 kPa would be 850 m.
    const double height = withNoise(context.world.position(context.body).z(), context);
    out.altimeter = AltimeterReading{std::clamp(altitude, 0.0, p_.range),
                                     kSeaLevelPressure * std::exp(-height / kScaleHeight)};
  }

  double bodyReach() const override { return 0; }

 private:
  AltimeterParams p_;
};

}  // namespace

void registerAltimeter(SensorRegistry& registry) {
  registry.add<Altimeter, AltimeterParams>(
      std::string(device_types::kAltimeter),
      "range finder to the ground below (m, capped at range) and barometer (Pa)",
      ParamSchema<AltimeterParams>().number(
          "range", &AltimeterParams::range,
          "the range finder's reach; farther ground reads as range (m)", 0.01, 100));
}

}  // namespace swarmsim::robots
