// A flying body: the flight and ceiling_magnet declarations, and the root
// link's inertia about its centre of mass (the flight model is one rigid
// body; other links add their mass only).
#include <array>

#include "control/device_types.h"
#include "robots/body_derivation.h"

namespace swarmsim::robots {
namespace {

namespace types = device_types;

// Devices that read or drive a flying body's parts.
constexpr std::array kParts = {types::kAltimeter, types::kOpticalFlow, types::kBattery,
                               types::kCeilingMagnet};
constexpr std::array kReaders = {SensorOfActuator{types::kCeilingMagnet, types::kCeilingMagnet}};

void deriveFlight(BodyDerivation& body, const DeviceDeclaration& flight, const Geometry*) {
  world::FlightSpec& spec = body.model().body.flight;
  spec = flightSpec(flight.params);
  if (const auto* magnet = body.actuator(types::kCeilingMagnet))
    ceilingMagnet(magnet->params, spec);
  if (const auto mass = body.rigidMass(types::kFlight, "flying body")) {
    spec.inertia = mass->inertia;
    spec.centre_height = mass->centre_height;
  }
}

}  // namespace

extern const Locomotion kFlyingBody{.actuator = types::kFlight,
                                    .moves = "flies",
                                    .body = "a flying body",
                                    .parts = kParts,
                                    .readers = kReaders,
                                    .derive = deriveFlight};

}  // namespace swarmsim::robots
