// A plugin as a user writes one: a controller and an observer of its own.
#include <swarmsim/control/plugin.h>

#include <cmath>

namespace {

using namespace swarmsim;

// Drives straight, turning by a random angle now and then: its random
// stream and its parameters show in its commands.
struct WandererParams {
  double speed = 0.05;  // m/s
  double turn_every = 2;  // s
  static ParamSchema<WandererParams> schema() {
    return ParamSchema<WandererParams>()
        .number("speed", &WandererParams::speed, "wheel speed (m/s)", 0, 0.3)
        .number("turn_every", &WandererParams::turn_every, "s between turns", 0.1, 100);
  }
};

class Wanderer : public Controller {
 public:
  Wanderer(const WandererParams& p, const ControllerContext& context)
      : p_(p), random_(*context.random), every_(std::lround(p.turn_every / context.control_step)) {}
  void step(const Readings& in, Commands& out) override {
    ++steps_;
    double obstacle = 0;
    for (const auto& r : in.proximity) obstacle = std::max(obstacle, r.value);
    if (steps_ % every_ == 0) turn_ = random_.uniform(-1, 1);
    out.left_wheel_speed = p_.speed * (1 - turn_ - obstacle);
    out.right_wheel_speed = p_.speed * (1 + turn_ + obstacle);
    out.leds = obstacle > 0 ? colours::red : colours::green;
  }
  ControllerStatus status() const override { return {"wander"}; }
  void reconfigure(const WandererParams& p) { p_ = p; }
  static constexpr std::array<std::string_view, 1> kSubtasks{"wander"};

 private:
  WandererParams p_;
  RandomStream& random_;
  long every_;
  long steps_ = 0;
  double turn_ = 0;
};

// The robots' mean distance from a point, each step and over the run; ends
// the run once it has changed by `stop_change` from the start (0: never).
struct SpreadParams {
  double x = 0, y = 0;
  double stop_change = 0;  // m
  static ParamSchema<SpreadParams> schema() {
    return ParamSchema<SpreadParams>()
        .number("x", &SpreadParams::x, "the point (m)", -100, 100)
        .number("y", &SpreadParams::y, "the point (m)", -100, 100)
        .number("stop_change", &SpreadParams::stop_change,
                "end the run once the mean distance changed by this (m); 0: never", 0, 100);
  }
};

class Spread : public Observer {
 public:
  Spread(const SpreadParams& p, const ObserverContext&) : p_(p) {}
  std::vector<std::string> columns() const override { return {"mean_distance", "working"}; }
  void observe(const RunView& run, std::span<double> row) override {
    double sum = 0;
    long working = 0;
    for (const RobotView& robot : run.robots) {
      if (robot.presence != RobotPresence::working) continue;
      sum += std::hypot(robot.x - p_.x, robot.y - p_.y);
      ++working;
    }
    now_ = working ? sum / working : 0;
    if (samples_ == 0) start_ = now_;
    total_ += now_;
    ++samples_;
    row[0] = now_;
    row[1] = static_cast<double>(working);
  }
  std::optional<std::string> stopReason() const override {
    if (p_.stop_change > 0 && std::abs(now_ - start_) > p_.stop_change) return "the robots moved";
    return std::nullopt;
  }
  std::vector<ObserverMetric> metrics() const override {
    return {{"mean_distance", total_ / static_cast<double>(samples_)}, {"final_distance", now_}};
  }

 private:
  SpreadParams p_;
  double start_ = 0, now_ = 0, total_ = 0;
  long samples_ = 0;
};

}  // namespace

SWARMSIM_PLUGIN(registry) {
#ifdef REBUILT
  const char* description = "wanders at random (test plugin, rebuilt)";
#else
  const char* description = "wanders at random (test plugin)";
#endif
  registry.add<Wanderer, WandererParams>("test_wanderer", description, WandererParams::schema());
  registry.add<Spread, SpreadParams>("test_spread", "mean distance of the robots from a point",
                                     SpreadParams::schema());
}
