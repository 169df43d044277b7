#pragma once
// The names of swarmsim's sensor and actuator types, as robot models declare
// them (<sensor type="...">) and controllers name them in T::kDevices: one
// spelling for the device file that registers the type, the model loader
// that derives bodies from it and the controllers that need it. In the order
// builtin_devices.cpp registers them; a sensor and an actuator that work
// together may share a name (the gripper's).
#include <string_view>

namespace swarmsim::device_types {

inline constexpr std::string_view kProximityRing = "proximity_ring";
inline constexpr std::string_view kLightRing = "light_ring";
inline constexpr std::string_view kGroundSensors = "ground_sensors";
inline constexpr std::string_view kOmnidirectionalCamera = "omnidirectional_camera";
inline constexpr std::string_view kRangeAndBearing = "range_and_bearing";
inline constexpr std::string_view kDifferentialDrive = "differential_drive";
inline constexpr std::string_view kLedRing = "led_ring";
inline constexpr std::string_view kPreyHolder = "prey_holder";
inline constexpr std::string_view kGripper = "gripper";
inline constexpr std::string_view kTraction = "traction";
inline constexpr std::string_view kGrippableRing = "grippable_ring";
inline constexpr std::string_view kGroundProximity = "ground_proximity";
inline constexpr std::string_view kFlight = "flight";
inline constexpr std::string_view kCeilingMagnet = "ceiling_magnet";
inline constexpr std::string_view kAltimeter = "altimeter";
inline constexpr std::string_view kOpticalFlow = "optical_flow";
inline constexpr std::string_view kBattery = "battery";
inline constexpr std::string_view kRopeLauncher = "rope_launcher";
inline constexpr std::string_view kFans = "fans";
inline constexpr std::string_view kRope = "rope";
inline constexpr std::string_view kArms = "arms";
inline constexpr std::string_view kArmEncoders = "arm_encoders";
inline constexpr std::string_view kDownwardCamera = "downward_camera";
inline constexpr std::string_view kCameraPanTilt = "camera_pan_tilt";
inline constexpr std::string_view kUpwardCamera = "upward_camera";
inline constexpr std::string_view kDistanceScanner = "distance_scanner";
inline constexpr std::string_view kArmCamera = "arm_camera";
inline constexpr std::string_view kJointMotor = "joint_motor";
inline constexpr std::string_view kJointState = "joint_state";

}  // namespace swarmsim::device_types
