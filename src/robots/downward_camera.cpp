// The eye-bot's pan-and-tilt fish-eye camera looking down: robots with their
// LEDs on, objects and shelves' boards below, each seen at one point (a
// robot's or object's top centre, a board's top centre); walls and fixed
// obstacles (shelves) hide what lies behind them, robots and loose objects
// hide nothing. The head is an actuator, its angles this robot's Signals.
#include <algorithm>
#include <cmath>
#include <limits>

#include "robots/device.h"

namespace swarmsim::robots {

namespace {

// An equidistant fish-eye: the image's distance from its centre is the
// angle off the optical axis over half the field of view.
class FishEye {
 public:
  // Axes of a head turned by `pan` about the body's axis and tilted by
  // `tilt` from straight down towards the pan direction, in the world frame.
  FishEye(const Eigen::Quaterniond& body, double pan, double tilt, double field_of_view)
      : half_field_(field_of_view / 2) {
    const Eigen::Quaterniond head = body * Eigen::AngleAxisd(pan, world::Vec3::UnitZ()) *
                                    Eigen::AngleAxisd(-tilt, world::Vec3::UnitY());
    axis_ = head * world::Vec3(0, 0, -1);
    top_ = head * world::Vec3(1, 0, 0);
    right_ = head * world::Vec3(0, -1, 0);
  }

  // Where the direction `ray` (world frame) shows in the image; none
  // outside the field of view.
  std::optional<Eigen::Vector2d> project(const world::Vec3& ray) const {
    const double x = ray.dot(right_), y = ray.dot(top_);
    const double across = std::hypot(x, y);
    const double off_axis = std::atan2(across, ray.dot(axis_));
    if (off_axis > half_field_) return std::nullopt;
    if (across == 0) return Eigen::Vector2d(0, 0);
    return Eigen::Vector2d(x, y) * (off_axis / half_field_ / across);
  }

 private:
  double half_field_;
  world::Vec3 axis_, top_, right_;
};

struct DownwardCameraParams {
  double range = 3.0;           // m over the ground, from the point under the camera
  double field_of_view = M_PI;  // rad, the image circle's full angle
  double height = 0.02;         // m, the lens above the body's bottom
};

class DownwardCamera : public Sensor {
 public:
  explicit DownwardCamera(const DownwardCameraParams& p) : p_(p) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const world::World& world = context.world;
    const Signals& own = context.signals[context.body];
    const Eigen::Quaterniond body = world.orientation(context.body);
    const world::Vec3 lens = onAxis(world, context.body, p_.height);
    const FishEye fish_eye(body, own.camera_pan, own.camera_tilt, p_.field_of_view);
    const double above_ground = lens.z() - world.groundHeight(lens.head<2>());
    out.camera_pan_tilt = PanTiltReading{own.camera_pan, own.camera_tilt};
    out.downward_camera.clear();
    const auto see = [&](SeenKind kind, Colour colour, const world::Vec3& point) {
      const world::Vec3 ray = point - lens;
      if (ray.head<2>().squaredNorm() > p_.range * p_.range) return;
      const auto image = fish_eye.project(ray);
      if (!image || !world.inLineOfSight(lens, point)) return;
      // The robot's own estimate: the line of sight down to the ground plane.
      double forward = std::numeric_limits<double>::quiet_NaN(), left = forward;
      if (ray.z() < 0) {
        const world::Vec2 ground = ray.head<2>() * (above_ground / -ray.z());
        forward = withNoise(context.heading.dot(ground), context);
        left = withNoise(world::cross(context.heading, ground), context);
      }
      out.downward_camera.push_back({kind, colour, image->x(), image->y(), forward, left});
    };
    for (world::BodyId other : context.nearby)
      if (const Colour leds = context.signals[other].leds; !leds.isOff())
        see(SeenKind::robot, leds, onAxis(world, other, world.spec(other).height));
    const auto& obstacles = world.definition().obstacles;
    for (std::size_t index = 0; index < obstacles.size(); ++index) {
      const world::ObstacleRole role = world.obstacleRole(index);
      if (role == world::ObstacleRole::post) continue;  // a shelf shows as its boards
      const world::Vec3 top =
          world.obstaclePosition(index) +
          world.obstacleOrientation(index) * world::Vec3(0, 0, obstacles[index].size.z() / 2);
      see(role == world::ObstacleRole::board ? SeenKind::shelf : SeenKind::object,
          paint(obstacles[index].shownColour()), top);
    }
  }

  double bodyReach() const override { return p_.range; }

 private:
  DownwardCameraParams p_;
};

struct PanTiltParams {
  double pan_range = M_PI;       // rad either way
  double tilt_range = M_PI / 2;  // rad either way
  double speed = 2.0;            // rad/s, each joint
};

// Drives the head towards Commands::camera_pan and camera_tilt.
class PanTilt : public Actuator {
 public:
  explicit PanTilt(const PanTiltParams& p) : p_(p) {}

  void apply(const Commands& commands, ActuationContext& context) const override {
    const double step = p_.speed * context.world.definition().physics.control_step;
    // A controller's NaN holds the joint where it is.
    const auto turn = [&](double now, double target, double range) {
      if (!std::isfinite(target)) return now;
      return now + std::clamp(std::clamp(target, -range, range) - now, -step, step);
    };
    context.signals.camera_pan =
        turn(context.signals.camera_pan, commands.camera_pan, p_.pan_range);
    context.signals.camera_tilt =
        turn(context.signals.camera_tilt, commands.camera_tilt, p_.tilt_range);
  }

 private:
  PanTiltParams p_;
};

}  // namespace

void registerDownwardCamera(SensorRegistry& sensors, ActuatorRegistry& actuators) {
  using P = DownwardCameraParams;
  sensors.add<DownwardCamera, P>(
      std::string(device_types::kDownwardCamera),
      "fish-eye camera looking down: lit robots, objects and shelves' boards below, their colour, "
      "image position and ground offset; walls and shelves hide",
      ParamSchema<P>()
          .number("range", &P::range,
                  "how far things are seen, over the ground from the point under the camera (m)",
                  0.01, 50)
          .number("field_of_view", &P::field_of_view, "the image circle's full angle (rad)", 0.01,
                  2 * M_PI)
          .number("height", &P::height, "the lens above the body's bottom (m)", 0, 3));
  using Q = PanTiltParams;
  actuators.add<PanTilt, Q>(
      std::string(device_types::kCameraPanTilt),
      "the downward camera's pan-and-tilt head: Commands::camera_pan and camera_tilt, within its "
      "limits, at its speed",
      ParamSchema<Q>()
          .number("pan_range", &Q::pan_range, "pan either way from the front (rad)", 0, 2 * M_PI)
          .number("tilt_range", &Q::tilt_range, "tilt either way from straight down (rad)", 0, M_PI)
          .number("speed", &Q::speed, "each joint's speed (rad/s)", 0.01, 100));
}

}  // namespace swarmsim::robots
