#include "robots/device.h"

namespace swarmsim::robots {

Readings ReadingBuffers::view(const Signals& own) const {
  return Readings{proximity, light, ground, camera, range_and_bearing, ground_proximity, gripper,
                  forces, gripped_by, own.carrying_prey, own.prey_type, altimeter, optical_flow, battery, attached,
                  rope, arms, downward_camera, camera_pan_tilt, upward_camera, distance_scanner,
                  nose_camera, {hand_cameras[0], hand_cameras[1]}};
}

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
