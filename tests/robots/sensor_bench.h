#pragma once
// A world with its robots' signals, to read one sensor of one robot at a
// time against known geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "robots/device.h"
#include "world/world.h"
#include "world/world_test_support.h"

namespace swarmsim::robots::testing {

inline std::unique_ptr<Sensor> makeSensor(const std::string& type, std::vector<ParamEntry> params) {
  const auto* t = builtinDevices().sensors.find(type);
  EXPECT_NE(t, nullptr) << type;
  EXPECT_TRUE(t->check(params).empty());
  return t->create(params);
}

inline std::unique_ptr<Actuator> makeActuator(const std::string& type,
                                              std::vector<ParamEntry> params) {
  const auto* t = builtinDevices().actuators.find(type);
  EXPECT_NE(t, nullptr) << type;
  EXPECT_TRUE(t->check(params).empty());
  return t->create(params);
}

struct Bench {
  world::World world;
  std::vector<Signals> signals;  // by BodyId: every body is added here
  RandomStream random{7};
  double noise = 0;

  explicit Bench(const world::WorldDefinition& d) : world(d) {}
  world::BodyId add(double x, double y, double yaw) {
    return add(world::testing::sbotBody(), {x, y, yaw});
  }
  world::BodyId add(const world::BodySpec& spec, const world::Pose2& at) {
    signals.emplace_back();
    return world.addRobot(spec, at);
  }
  // `mount`: a sensor on a link (SensingContext::mount).
  ReadingBuffers read(const Sensor& sensor, world::BodyId who, const world::LinkPose* mount = nullptr) {
    ReadingBuffers out;
    const world::Pose2 p = world.pose(who);
    world.bodiesNear({p.x, p.y}, 10, who, out.nearby);
    const world::Vec2 heading(std::cos(p.yaw), std::sin(p.yaw));
    const SensingContext context{world, who, p, heading, signals, out.nearby, random, noise, mount};
    sensor.read(context, out);
    return out;
  }
  void apply(const Actuator& actuator, world::BodyId who, const Commands& commands) {
    ActuationContext context{world, who, signals[who]};
    actuator.apply(commands, context);
  }
};

}  // namespace swarmsim::robots::testing
