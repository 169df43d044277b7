#include "robots/device.h"

namespace swarmsim::robots {

DeviceRegistries builtinDevices() {
  static const auto registries = [] {
    auto both = std::make_pair(SensorRegistry{}, ActuatorRegistry{});
    auto& [sensors, actuators] = both;
    registerProximityRing(sensors);
    registerLightRing(sensors);
    registerGroundSensors(sensors);
    registerOmnidirectionalCamera(sensors);
    registerRangeAndBearing(sensors, actuators);
    registerDifferentialDrive(actuators);
    registerLedRing(actuators);
    registerPreyHolder(actuators);
    registerGripper(sensors, actuators);
    registerTraction(sensors);
    registerGrippableRing(sensors);
    registerGroundProximity(sensors);
    registerFlight(actuators);
    registerCeilingMagnet(sensors, actuators);
    registerAltimeter(sensors);
    registerOpticalFlow(sensors);
    registerBattery(sensors);
    registerRopeLauncher(sensors, actuators);
    registerArms(sensors, actuators);
    registerDownwardCamera(sensors, actuators);
    registerUpwardCamera(sensors);
    registerDistanceScanner(sensors);
    registerArmCamera(sensors);
    return both;
  }();
  return {registries.first, registries.second};
}

}  // namespace swarmsim::robots
