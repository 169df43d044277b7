#include "robots/device.h"

namespace swarmsim::robots {

// Each device file defines its type's registration, declared only here
// beside the call: a new device is its own file and these two lines.
void registerProximityRing(SensorRegistry& registry);
void registerLightRing(SensorRegistry& registry);
void registerGroundSensors(SensorRegistry& registry);
void registerOmnidirectionalCamera(SensorRegistry& registry);
void registerRangeAndBearing(SensorRegistry& sensors, ActuatorRegistry& actuators);
void registerDifferentialDrive(ActuatorRegistry& registry);
void registerLedRing(ActuatorRegistry& registry);
void registerPreyHolder(ActuatorRegistry& registry);
void registerGripper(SensorRegistry& sensors, ActuatorRegistry& actuators);
void registerTraction(SensorRegistry& registry);
void registerGrippableRing(SensorRegistry& registry);
void registerGroundProximity(SensorRegistry& registry);
void registerFlight(ActuatorRegistry& registry);
void registerCeilingMagnet(SensorRegistry& sensors, ActuatorRegistry& actuators);
void registerAltimeter(SensorRegistry& registry);
void registerOpticalFlow(SensorRegistry& registry);
void registerBattery(SensorRegistry& registry);
void registerRopeLauncher(SensorRegistry& sensors, ActuatorRegistry& actuators);
void registerArms(SensorRegistry& sensors, ActuatorRegistry& actuators);
void registerDownwardCamera(SensorRegistry& sensors, ActuatorRegistry& actuators);
void registerUpwardCamera(SensorRegistry& registry);
void registerDistanceScanner(SensorRegistry& registry);
void registerArmCamera(SensorRegistry& registry);
void registerJointMotor(ActuatorRegistry& registry);
void registerJointState(SensorRegistry& registry);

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
    registerJointMotor(actuators);
    registerJointState(sensors);
    return both;
  }();
  return {registries.first, registries.second};
}

}  // namespace swarmsim::robots
