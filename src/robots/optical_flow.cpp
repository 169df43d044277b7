// The eye-bot's optical-flow sensor looking down, with the odometry the
// flight controller integrates from it: the ground speed in the body frame
// and the pose in the odometry frame (odometry.h). The odometry is exact: no
// drift is modelled yet.
#include "robots/device.h"
#include "robots/odometry.h"

namespace swarmsim::robots {

namespace {

struct OpticalFlowParams {};

class OpticalFlow : public Sensor {
 public:
  explicit OpticalFlow(const OpticalFlowParams&) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const auto* flight = context.world.part<world::FlightControl>(context.body);
    const world::Vec3 v = (flight ? flight->state() : world::FlightState{}).velocity;
    const world::Vec2& h = context.heading;
    const OdometryFrame odometry(context.world.startPose(context.body));
    const world::Vec3 at = odometry.pointFromWorld(
        {context.pose.x, context.pose.y, context.world.position(context.body).z()});
    out.optical_flow = OpticalFlowReading{withNoise(h.x() * v.x() + h.y() * v.y(), context),
                                          withNoise(h.x() * v.y() - h.y() * v.x(), context),
                                          at.x(),
                                          at.y(),
                                          at.z(),
                                          odometry.yawFromWorld(context.pose.yaw)};
  }

  double bodyReach() const override { return 0; }
};

}  // namespace

void registerOpticalFlow(SensorRegistry& registry) {
  registry.add<OpticalFlow, OpticalFlowParams>(
      std::string(device_types::kOpticalFlow),
      "ground speed forward and left (m/s) and the odometry pose (m, rad) in the frame the robot "
      "started in",
      ParamSchema<OpticalFlowParams>());
}

}  // namespace swarmsim::robots
