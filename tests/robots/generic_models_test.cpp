// Robots we did not model: URDFs in the shapes common in the wild
// (models/urdf/generic), loaded as their links and joints say and checked
// against physical facts.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <algorithm>
#include <iterator>

#include "robots/device.h"
#include "robots/model_loader.h"
#include "robots/sensor_bench.h"
#include "world/world_test_support.h"

namespace swarmsim::robots {
namespace {

using world::JointControl;
using world::JointDrive;
using world::LevelOfDetail;
using world::Vec3;

std::string generic(const std::string& name) {
  return std::string(SWARMSIM_SOURCE_DIR) + "/models/urdf/generic/" + name;
}

RobotModel load(const std::string& name) {
  auto model = loadRobotModel(generic(name), builtinDevices());
  if (!model) {
    for (const auto& e : model.errors()) ADD_FAILURE() << e.where.file << ":" << e.where.line << ": " << e.message;
    return {};
  }
  return *model;
}

// A world with one robot of `model` at the dynamic level of detail.
struct OneRobot {
  explicit OneRobot(const RobotModel& model, world::Pose2 start = {2, 2, 0}) : w(definition()) {
    world::BodySpec spec = model.body;
    spec.level_of_detail = LevelOfDetail::dynamic;
    id = w.addRobot(spec, start);
  }
  static world::WorldDefinition definition() {
    world::WorldDefinition d = world::testing::squareArena(4);
    d.physics.two_friction_directions = true;
    return d;
  }
  JointControl& joints() { return *w.part<JointControl>(id); }
  world::World w;
  world::BodyId id;
};

TEST(GenericModels, EachLoadsAsItsLinksAndJoints) {
  for (const auto* name : {"rover.urdf", "round_caster.urdf", "arm5.urdf", "mesh_wheels.urdf"}) {
    SCOPED_TRACE(name);
    const RobotModel model = load(name);
    ASSERT_TRUE(model.body.articulated);
    std::size_t movable = 0;
    for (const Joint& j : model.joints) movable += j.kind != Joint::Kind::fixed;
    // Fixed joints merge their links into one rigid part.
    EXPECT_EQ(model.body.articulated->joints.size(), movable);
    EXPECT_EQ(model.body.articulated->links.size(), movable + 1);
  }
}

TEST(GenericModels, TheRoverOnAFootprintRootWithABoxChassisGetsItsFourWheelsAndDefaultTorques) {
  const RobotModel rover = load("rover.urdf");
  ASSERT_TRUE(rover.body.articulated);
  const auto& spec = *rover.body.articulated;
  EXPECT_EQ(spec.left_wheels.size(), 2u);
  EXPECT_EQ(spec.right_wheels.size(), 2u);
  // What the kinematic level of detail drives: the wheels' rims and track.
  EXPECT_NEAR(rover.body.wheel_radius, 0.06, 1e-6);
  EXPECT_NEAR(rover.body.wheel_separation, 0.38, 1e-6);
  EXPECT_NEAR(spec.root_height, 0, 1e-6);  // base_footprint is on the floor
  // No <limit effort>: together the wheels push with half the robot's weight.
  const double torque = 0.5 * rover.body.mass * 9.81 * 0.06 / 4;
  for (const auto* wheels : {&spec.left_wheels, &spec.right_wheels})
    for (const auto& wheel : *wheels) {
      EXPECT_NEAR(spec.joints[wheel.joint].effort, torque, 1e-9);
      EXPECT_EQ(wheel.sign, 1.0);  // axis +y: turning forwards rolls it forwards
    }
}

TEST(GenericModels, TheRoverDrivesOneMetreStraightOnFourWheelsAtItsCommandedSpeed) {
  const RobotModel rover = load("rover.urdf");
  ASSERT_TRUE(rover.body.articulated);
  OneRobot r(rover, {1, 2, 0});
  world::testing::stepFor(r.w, 1.0);  // settles on its wheels
  const Vec3 start = r.w.position(r.id);
  EXPECT_NEAR(start.z(), 0, 0.002);  // base_footprint on the floor
  constexpr double kSpeed = 0.3;
  r.w.setWheelSpeeds(r.id, kSpeed, kSpeed);
  double t = 0;
  while ((r.w.position(r.id) - start).head<2>().norm() < 1.0 && t < 10) {
    r.w.step();
    t += r.w.definition().physics.control_step;
  }
  EXPECT_NEAR(1.0 / t, kSpeed, 0.05 * kSpeed) << "took " << t << " s";
  EXPECT_NEAR(r.w.position(r.id).y(), start.y(), 0.01);  // straight
  EXPECT_NEAR(r.w.pose(r.id).yaw, 0, 0.01);
  // Every wheel turns, the left and right ones alike, at the rim speed asked.
  const auto& spec = *rover.body.articulated;
  for (const auto* wheels : {&spec.left_wheels, &spec.right_wheels})
    for (const auto& wheel : *wheels)
      EXPECT_NEAR(r.joints().state(wheel.joint).velocity * wheel.sign * wheel.radius, kSpeed, 0.01 * kSpeed);
}

TEST(GenericModels, ARoverAndAMeshWheeledRobotToldToStandStillStayWhereTheyAre) {
  for (const auto* name : {"rover.urdf", "mesh_wheels.urdf"}) {
    SCOPED_TRACE(name);
    OneRobot r(load(name));
    r.w.setWheelSpeeds(r.id, 0, 0);
    world::testing::stepFor(r.w, 1.0);
    const world::Pose2 start = r.w.pose(r.id);
    world::testing::stepFor(r.w, 10.0);
    // (Bullet's wheel motors alone let them creep 14 and 17 mm in these 10 s.)
    EXPECT_NEAR(r.w.pose(r.id).x, start.x, 0.001);
    EXPECT_NEAR(r.w.pose(r.id).y, start.y, 0.001);
    EXPECT_NEAR(r.w.pose(r.id).yaw, start.yaw, 0.002);
  }
}

TEST(GenericModels, TheRoverTurnsOnTheSpotBySkidSteering) {
  OneRobot r(load("rover.urdf"));
  world::testing::stepFor(r.w, 0.5);
  const Vec3 start = r.w.position(r.id);
  r.w.setWheelSpeeds(r.id, -0.2, 0.2);
  world::testing::stepFor(r.w, 2.0);
  // Its wheels skid sideways as it turns: slower than its rims, but on the spot.
  EXPECT_GT(r.w.pose(r.id).yaw, 0.5);
  EXPECT_LT(r.w.pose(r.id).yaw, 2.0 * 0.2 / 0.19);
  EXPECT_LT((r.w.position(r.id) - start).head<2>().norm(), 0.05);
}

TEST(GenericModels, TheRoundRobotOnCastersAndTheMeshWheeledOneDriveStraight) {
  for (const auto* name : {"round_caster.urdf", "mesh_wheels.urdf"}) {
    SCOPED_TRACE(name);
    OneRobot r(load(name), {1, 2, 0});
    world::testing::stepFor(r.w, 1.0);
    const Vec3 start = r.w.position(r.id);
    const double yaw = r.w.pose(r.id).yaw;
    constexpr double kSpeed = 0.2;
    r.w.setWheelSpeeds(r.id, kSpeed, kSpeed);
    world::testing::stepFor(r.w, 5.0);
    const Vec3 moved = r.w.position(r.id) - start;
    EXPECT_NEAR(moved.head<2>().norm(), kSpeed * 5, 0.05 * kSpeed * 5);
    EXPECT_NEAR(r.w.pose(r.id).yaw, yaw, 0.05);
    EXPECT_NEAR(r.w.position(r.id).z(), 0, 0.002);  // on its wheels, not its chassis
  }
}

constexpr int kArmJoints = 5;

TEST(GenericModels, AnArmWithItsMotorsOffFallsUnderGravity) {
  const RobotModel arm = load("arm5.urdf");
  ASSERT_TRUE(arm.body.articulated);
  EXPECT_TRUE(arm.body.articulated->fixed_base);
  OneRobot r(arm);
  world::testing::stepFor(r.w, 1.0);
  // Out straight at 0, it swings down (a positive pitch lowers it) and its base stays.
  const std::size_t shoulder = r.joints().joint("shoulder_pitch");
  EXPECT_GT(r.joints().state(shoulder).position, 0.3);
  EXPECT_NEAR(r.w.position(r.id).x(), 2, 1e-6);
}

const char* const kArmJointNames[kArmJoints] = {"shoulder_yaw", "shoulder_pitch", "elbow", "wrist_pitch",
                                                "wrist_roll"};

// Drives the arm to a pose for `seconds`: every joint there and still,
// within its effort limit.
void reachesAndHolds(OneRobot& r, const world::ArticulatedSpec& arm, double seconds) {
  const double pose[kArmJoints] = {0.6, -0.4, 0.7, -0.3, 0.5};
  for (int k = 0; k < kArmJoints; ++k)
    r.joints().drive(r.joints().joint(kArmJointNames[k]), JointDrive::position, pose[k]);
  world::testing::stepFor(r.w, seconds);
  for (int k = 0; k < kArmJoints; ++k) {
    SCOPED_TRACE(kArmJointNames[k]);
    const std::size_t j = r.joints().joint(kArmJointNames[k]);
    const world::JointState s = r.joints().state(j);
    EXPECT_NEAR(s.position, pose[k], 0.01);
    EXPECT_NEAR(s.velocity, 0, 0.01);
    EXPECT_LE(std::abs(s.effort), arm.joints[j].effort * 1.001);
  }
}

TEST(GenericModels, TheArmReachesACommandedPoseWithinItsEffortLimits) {
  const RobotModel arm = load("arm5.urdf");
  ASSERT_TRUE(arm.body.articulated);
  OneRobot r(arm);
  reachesAndHolds(r, *arm.body.articulated, 4.0);
  // The shoulder carries the arm held out: its weight times its reach, about 1 N m.
  EXPECT_NEAR(std::abs(r.joints().state(r.joints().joint("shoulder_pitch")).effort), 1.1, 0.3);
}

// The arm of arm5.urdf with `payload` kg fixed at its tool.
RobotModel armWithPayload(double payload) {
  std::ifstream in(generic("arm5.urdf"));
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string payload_link = R"(
  <link name="payload"><inertial><mass value=")" + std::to_string(payload) +
                                   R"("/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="tool_to_payload" type="fixed"><parent link="tool"/><child link="payload"/></joint>
</robot>)";
  urdf.replace(urdf.rfind("</robot>"), 8, payload_link);
  auto model = loadRobotModelText(urdf, generic("arm5_payload.urdf"), builtinDevices());
  EXPECT_TRUE(model) << (model ? "" : model.errors().front().message);
  return model ? *model : RobotModel{};
}

TEST(GenericModels, TheArmHoldsHalfAKilogramAtItsToolWithinItsEffortLimits) {
  const RobotModel arm = armWithPayload(0.5);
  ASSERT_TRUE(arm.body.articulated);
  OneRobot r(arm);
  reachesAndHolds(r, *arm.body.articulated, 6.0);
  // The shoulder now carries the payload too: about 3 N m.
  EXPECT_NEAR(std::abs(r.joints().state(r.joints().joint("shoulder_pitch")).effort), 3.2, 0.6);
}

TEST(GenericModels, AJointPushedPastItsLimitStopsThere) {
  const RobotModel arm = load("arm5.urdf");
  ASSERT_TRUE(arm.body.articulated);
  OneRobot r(arm);
  // Held up off the floor.
  r.joints().drive(r.joints().joint("shoulder_pitch"), JointDrive::position, -0.8);
  const std::size_t yaw = r.joints().joint("shoulder_yaw");
  const double upper = arm.body.articulated->joints[yaw].upper;
  r.joints().drive(yaw, JointDrive::effort, 1e3);  // capped at its effort limit
  world::testing::stepFor(r.w, 4.0);
  EXPECT_NEAR(r.joints().state(yaw).position, upper, 0.02);
  EXPECT_NEAR(r.joints().state(yaw).velocity, 0, 0.05);  // the limit's own give, no more
  r.joints().drive(yaw, JointDrive::velocity, -5);  // capped at its velocity limit
  world::testing::stepFor(r.w, 1.0);
  EXPECT_NEAR(r.joints().state(yaw).velocity, -arm.body.articulated->joints[yaw].velocity, 0.05);
}

// A model text whose one link is `inertia` and whose joint is `joint`.
std::string twoLinks(const std::string& inertia, const std::string& joint_type = "revolute") {
  return R"(<robot name="two">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="bar"><inertial><mass value="0.2"/>)" + inertia + R"(</inertial>
    <collision><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="hinge" type=")" + joint_type + R"("><parent link="base"/><child link="bar"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
}

TEST(GenericModels, ANonPhysicalInertiaIsALocatedError) {
  const auto model = loadRobotModelText(
      twoLinks(R"(<inertia ixx="0.001" iyy="0.001" izz="0.01" ixy="0" ixz="0" iyz="0"/>)"), "/tmp/two.urdf",
      builtinDevices());
  ASSERT_FALSE(model);
  EXPECT_EQ(model.errors().front().where.line, 4);
  EXPECT_NE(model.errors().front().message.find("inertia is not a rigid body's"), std::string::npos)
      << model.errors().front().message;
  const auto negative = loadRobotModelText(
      twoLinks(R"(<inertia ixx="-0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/>)"), "/tmp/two.urdf",
      builtinDevices());
  ASSERT_FALSE(negative);
  EXPECT_NE(negative.errors().front().message.find("not positive"), std::string::npos);
}

TEST(GenericModels, AJointSwarmsimCannotSimulateIsRefusedNotIgnored) {
  const auto model = loadRobotModelText(
      twoLinks(R"(<inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/>)", "floating"),
      "/tmp/two.urdf", builtinDevices());
  ASSERT_FALSE(model);
  EXPECT_EQ(model.errors().front().where.line, 6);
  EXPECT_NE(model.errors().front().message.find("is floating"), std::string::npos);
}

// A 0.2 kg carriage on a vertical rail fixed to the world: a prismatic
// joint along +z from 0 to 0.3 m.
std::string lift(const std::string& damping = "") {
  return R"(<robot name="lift">
  <link name="world"/>
  <link name="rail"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.2"/><geometry><box size="0.02 0.02 0.4"/></geometry></collision></link>
  <joint name="base" type="fixed"><parent link="world"/><child link="rail"/></joint>
  <link name="carriage"><inertial><mass value="0.2"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.05 0.05 0.02"/></geometry></collision></link>
  <joint name="slide" type="prismatic"><parent link="rail"/><child link="carriage"/><origin xyz="0.04 0 0.05"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="0.3" effort="10" velocity="0.2"/>)" + damping + R"(</joint>
</robot>)";
}

TEST(GenericModels, APrismaticJointLiftsToItsTargetFallsWhenOffAndStopsAtItsLimits) {
  const auto model = loadRobotModelText(lift(), "/tmp/lift.urdf", builtinDevices());
  ASSERT_TRUE(model) << model.errors().front().message;
  OneRobot r(*model);
  JointControl& j = r.joints();
  j.drive(0, JointDrive::position, 0.2);
  world::testing::stepFor(r.w, 3.0);
  EXPECT_NEAR(j.state(0).position, 0.2, 0.002);  // up: along +z
  EXPECT_NEAR(r.w.movingLink(r.id, 0).position.z(), 0.05 + 0.2, 0.002);
  EXPECT_NEAR(j.state(0).effort, 0.2 * 9.81, 0.1);  // it carries the carriage's weight
  j.drive(0, JointDrive::velocity, 1.0);  // capped at 0.2 m/s
  r.w.step();
  r.w.step();
  EXPECT_NEAR(j.state(0).velocity, 0.2, 0.01);
  world::testing::stepFor(r.w, 1.0);
  EXPECT_NEAR(j.state(0).position, 0.3, 0.005);  // at its upper limit
  j.drive(0, JointDrive::off, 0);
  world::testing::stepFor(r.w, 1.0);
  EXPECT_NEAR(j.state(0).position, 0.0, 0.005);  // fallen to its lower limit
  j.drive(0, JointDrive::effort, 3.0);  // more than its weight: it rises
  world::testing::stepFor(r.w, 0.4);
  EXPECT_GT(j.state(0).position, 0.05);
}

TEST(GenericModels, JointDevicesNameMovableJointsAndAMotorNeedsAnEffortLimit) {
  const auto devices = [](const std::string& block) {
    std::string text = twoLinks(R"(<inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/>)",
                                "continuous");
    const auto limit = text.find("<limit");
    text.erase(limit, text.find("/>", limit) + 2 - limit);  // a continuous joint needs none: nor an effort
    text.replace(text.rfind("</robot>"), 8,
                 R"(  <link name="tip"/><joint name="weld" type="fixed"><parent link="bar"/><child link="tip"/></joint>
  <swarmsim>)" + block + "</swarmsim>\n</robot>");
    return loadRobotModelText(text, "/tmp/two.urdf", builtinDevices());
  };
  const auto welded = devices(R"(<sensor type="joint_state" joints="hinge weld"/>)");
  ASSERT_FALSE(welded);
  EXPECT_NE(welded.errors().front().message.find("no movable joint named 'weld' (it is fixed"), std::string::npos)
      << welded.errors().front().message;
  const auto weak = devices(R"(<actuator type="joint_motor" joints="hinge"/>)");
  ASSERT_FALSE(weak);
  EXPECT_EQ(weak.errors().front().where.line, 6);  // the joint
  EXPECT_NE(weak.errors().front().message.find("needs <limit effort"), std::string::npos);
  EXPECT_TRUE(devices(R"(<sensor type="joint_state" joints="hinge"/>)"));
}

TEST(GenericModels, ALimitWithoutItsEffortIsALocatedError) {
  std::string text = twoLinks(R"(<inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/>)");
  text.replace(text.find("effort=\"1\" "), 11, "");
  const auto model = loadRobotModelText(text, "/tmp/two.urdf", builtinDevices());
  ASSERT_FALSE(model);
  EXPECT_EQ(model.errors().front().where.line, 7);
  EXPECT_EQ(model.errors().front().message,
            "joint 'hinge': <limit> needs effort=\"...\" (N m or N, the motor's force; URDF requires it)");
}

// `urdf` from models/urdf/generic with `block` added to its <swarmsim>.
Result<RobotModel> withDevices(const std::string& urdf, const std::string& block) {
  std::ifstream in(generic(urdf));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("<swarmsim>") + 10, 0, block);
  return loadRobotModelText(text, generic(urdf), builtinDevices());
}

// The scanner's reading straight ahead of where it sits.
double ahead(testing::Bench& bench, const Sensor& scanner, world::BodyId who, const SensorMount* mount) {
  const world::LinkPose at = mount ? mountPose(bench.world, who, *mount) : world::LinkPose{};
  const auto out = bench.read(scanner, who, mount ? &at : nullptr);
  for (const auto& r : out.distance_scanner)
    if (std::abs(r.angle) < 1e-9) return r.distance;
  ADD_FAILURE() << "no reading straight ahead";
  return 0;
}

TEST(SensorsOnLinks, AScannerOnTheRoversRailMeasuresFromTheRail) {
  const RobotModel rover = load("rover.urdf");  // its scanner: on the rail, 2 cm above it
  const auto declared = std::ranges::find(rover.sensors, "distance_scanner", &DeviceDeclaration::type);
  ASSERT_NE(declared, rover.sensors.end());
  const auto& mount = declared->mount;
  ASSERT_TRUE(mount);
  EXPECT_EQ(mount->part, 0u);  // fixed to the chassis
  EXPECT_LT((mount->in_part.position - Vec3(0.12, 0, 0.17)).norm(), 1e-6) << mount->in_part.position.transpose();
  const auto scanner = builtinDevices().sensors.find("distance_scanner")->create(declared->params);
  world::WorldDefinition d = world::testing::squareArena(4);
  testing::Bench bench(d);
  const auto id = bench.add(rover.body, {1, 2, 0});  // kinematic: it stands where it is put
  bench.world.step();
  EXPECT_NEAR(ahead(bench, *scanner, id, &*mount), 4 - 1.12, 1e-6);  // the wall at x = 4, from the rail
  EXPECT_NEAR(ahead(bench, *scanner, id, nullptr), 4 - 1 - rover.body.radius, 1e-6);  // from the rim
}

TEST(SensorsOnLinks, AScannerOnTheArmsTurntableTurnsWithIt) {
  const auto arm = withDevices("arm5.urdf", R"(<sensor type="distance_scanner" count="4" range="3" height="0" rotation_speed="1000" link="turntable"/>)");
  ASSERT_TRUE(arm) << arm.errors().front().message;
  const auto& mount = arm->sensors.front().mount;
  ASSERT_TRUE(mount);
  EXPECT_EQ(mount->part, 1u);  // on the part the yaw joint turns
  const auto scanner = builtinDevices().sensors.find("distance_scanner")->create(arm->sensors.front().params);
  world::WorldDefinition d = world::testing::squareArena(4);
  testing::Bench bench(d);
  world::BodySpec spec = arm->body;
  spec.level_of_detail = LevelOfDetail::dynamic;
  const auto id = bench.add(spec, {1, 1, 0});
  auto& joints = *bench.world.part<JointControl>(id);
  joints.drive(joints.joint("shoulder_pitch"), JointDrive::position, -1.2);  // the arm up, out of the rays
  joints.drive(joints.joint("shoulder_yaw"), JointDrive::position, M_PI / 2);  // the turntable to face +y
  world::testing::stepFor(bench.world, 4.0);
  EXPECT_NEAR(ahead(bench, *scanner, id, &*mount), 4 - 1, 0.01);  // the wall at y = 4
}

TEST(SensorsOnLinks, ACameraAndARangeAndBearingReceiverOnALinkSeeFromThere) {
  // mesh_wheels.urdf's caster is 0.08 m behind its axle, 0.02 m above the floor.
  const auto robot = withDevices("mesh_wheels.urdf", R"(<sensor type="omnidirectional_camera" range="3" link="caster"/>
    <sensor type="range_and_bearing" range="3" height="0.18" link="caster"/>)");
  ASSERT_TRUE(robot) << robot.errors().front().message;
  world::WorldDefinition d = world::testing::squareArena(4);
  testing::Bench bench(d);
  const auto id = bench.add(robot->body, {1, 2, M_PI / 2});  // facing +y
  const auto other = bench.add(1.8, 2.0, 0);                 // to its right
  bench.signals[other].leds = colours::red;
  bench.signals[other].broadcasting = true;
  bench.signals[other].emitter_height = 0.2;  // level with the receiver: 0.02 + 0.18 m
  bench.world.step();
  const auto sensor = [&](std::size_t k) {
    return builtinDevices().sensors.find(robot->sensors[k].type)->create(robot->sensors[k].params);
  };
  const world::Vec2 seen = world::Vec2(1.8, 2.0) - world::Vec2(1.0, 2.0 - 0.08);
  const world::LinkPose camera_at = mountPose(bench.world, id, *robot->sensors[0].mount);
  const auto camera = bench.read(*sensor(0), id, &camera_at).camera;
  ASSERT_EQ(camera.size(), 1u);
  EXPECT_NEAR(camera[0].distance, seen.norm(), 1e-6);
  EXPECT_NEAR(camera[0].angle, std::atan2(-seen.x(), seen.y()), 1e-6);  // to the right of +y
  const world::LinkPose receiver_at = mountPose(bench.world, id, *robot->sensors[1].mount);
  const auto packets = bench.read(*sensor(1), id, &receiver_at).range_and_bearing;
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_NEAR(packets[0].range, seen.norm(), 1e-6);
  EXPECT_NEAR(packets[0].bearing, std::atan2(-seen.x(), seen.y()), 1e-6);
  EXPECT_NEAR(packets[0].elevation, 0, 1e-6);
}

TEST(SensorsOnLinks, OnlySensorsThatCanSitOnALinkNameOneAndItMustExist) {
  const auto ring = withDevices("rover.urdf", R"(<sensor type="proximity_ring" count="8" link="sensor_rail"/>)");
  ASSERT_FALSE(ring);
  EXPECT_NE(ring.errors().front().message.find("link"), std::string::npos) << ring.errors().front().message;
  const auto nowhere = withDevices("mesh_wheels.urdf", R"(<sensor type="distance_scanner" link="mast"/>)");
  ASSERT_FALSE(nowhere);
  EXPECT_EQ(nowhere.errors().front().message, "distance_scanner: no link named 'mast'");
}

}  // namespace
}  // namespace swarmsim::robots
