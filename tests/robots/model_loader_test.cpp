#include "robots/model_loader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

namespace swarmsim::robots {
namespace {

namespace fs = std::filesystem;

const std::string kModels = SWARMSIM_SOURCE_DIR "/models/urdf/";
const std::string kFixtures = SWARMSIM_TEST_DATA "/models/";

// Small stand-ins for the built-in devices, so that the error tests do not
// depend on their exact schemas.
struct RingParams {
  long count = 8;
  double range = 0.1;
};
struct DriveParams {
  std::string left_joint, right_joint;
  double max_speed = 0.1;
  std::string body = "links";
};
struct NoParams {};
struct MountParams {
  std::string mount = "nose";
};

class NullSensor : public Sensor {
 public:
  template <class P>
  explicit NullSensor(const P&) {}
  void read(const SensingContext&, ReadingBuffers&) const override {}
  double bodyReach() const override { return 0; }
};

// Several may be declared on one robot, one per mount.
class MountedSensor : public NullSensor {
 public:
  static constexpr const char* kOnePer = "mount";
  using NullSensor::NullSensor;
};

class NullActuator : public Actuator {
 public:
  template <class P>
  explicit NullActuator(const P&) {}
  void apply(const Commands&, ActuationContext&) const override {}
};

DeviceRegistries testDevices() {
  static SensorRegistry sensors = [] {
    SensorRegistry r;
    r.add<NullSensor, RingParams>("proximity_ring", "test ring",
                                  ParamSchema<RingParams>()
                                      .integer("count", &RingParams::count, "sensors", 1, 64)
                                      .number("range", &RingParams::range, "m", 0.001, 5));
    r.add<NullSensor, NoParams>("ground_sensors", "test ground", ParamSchema<NoParams>());
    r.add<MountedSensor, MountParams>(
        "camera", "test camera, one per mount",
        ParamSchema<MountParams>().text("mount", &MountParams::mount, "where it sits"));
    return r;
  }();
  static ActuatorRegistry actuators = [] {
    ActuatorRegistry r;
    r.add<NullActuator, DriveParams>(
        "differential_drive", "test drive",
        ParamSchema<DriveParams>()
            .text("left_joint", &DriveParams::left_joint, "joint")
            .text("right_joint", &DriveParams::right_joint, "joint")
            .number("max_speed", &DriveParams::max_speed, "m/s", 0.001, 10)
            .text("body", &DriveParams::body, "links or treels"));
    return r;
  }();
  return {sensors, actuators};
}

// Writes inline URDF text to a file of its own, so that line numbers in
// the expectations can be read off the test.
class InlineModel : public ::testing::Test {
 protected:
  void TearDown() override { fs::remove_all(dir_); }

  Result<RobotModel> load(const std::string& urdf,
                          const DeviceRegistries& devices = testDevices()) {
    fs::create_directories(dir_);
    std::ofstream(path()) << urdf;
    return loadRobotModel(path(), devices);
  }
  std::string path() const { return (dir_ / "robot.urdf").string(); }

  // The only error, which the test expects.
  static Diagnostic onlyError(const Result<RobotModel>& result) {
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.errors().size(), 1u) << formatAll(result.errors());
    return result.errors().empty() ? Diagnostic{} : result.errors().front();
  }

 private:
  fs::path dir_ =
      fs::temp_directory_path() / ("swarmsim_model_" + std::to_string(getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
};

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

// A base with a body cylinder and two wheels; `extra` goes on line 7.
std::string wheeledRobot(const std::string& extra,
                         const std::string& tyre = R"(<cylinder radius="0.02" length="0.01"/>)") {
  std::string text = R"(<robot name="r">
  <link name="base"><collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.05" length="0.08"/></geometry></collision></link>
  <link name="left_wheel">MASS<collision><geometry>TYRE</geometry></collision></link>
  <joint name="left_joint" type="continuous"><parent link="base"/><child link="left_wheel"/><origin xyz="0 0.04 0.02"/>AXLE</joint>
  <link name="right_wheel">MASS<collision><geometry>TYRE</geometry></collision></link>
  <joint name="right_joint" type="continuous"><parent link="base"/><child link="right_wheel"/><origin xyz="0 -0.04 0.02"/>AXLE</joint>
EXTRA</robot>
)";
  replaceAll(
      text, "MASS",
      R"(<inertial><mass value="0.05"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>)");
  replaceAll(text, "TYRE", tyre);
  replaceAll(text, "AXLE", R"(<axis xyz="0 1 0"/><limit effort="0.1" velocity="7.5"/>)");
  replaceAll(text, "EXTRA", extra);
  return text;
}

// --- The shipped models, with the built-in devices ---

std::vector<std::string> types(const std::vector<DeviceDeclaration>& devices) {
  std::vector<std::string> out;
  for (const auto& d : devices) out.push_back(d.type);
  return out;
}

// The attribute `key` of the first sensor, else actuator, of `type`.
std::string declared(const RobotModel& model, const std::string& type, const std::string& key) {
  for (const auto* devices : {&model.sensors, &model.actuators})
    for (const auto& device : *devices)
      if (device.type == type)
        for (const auto& p : device.params)
          if (p.key == key) return p.text;
  return "(absent)";
}

struct ShippedModel {
  std::string file;
  world::BodySpec body;
  std::vector<std::string> sensors, actuators;
  std::map<std::string, std::string> attributes;  // "type.attribute" -> text
};

class ShippedModels : public ::testing::TestWithParam<ShippedModel> {};

TEST_P(ShippedModels, GiveTheirBodyAndDevices) {
  const ShippedModel& expected = GetParam();
  const auto model = loadRobotModel(kModels + expected.file, builtinDevices());
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  const auto& body = model->body;
  EXPECT_DOUBLE_EQ(body.radius, expected.body.radius);
  EXPECT_DOUBLE_EQ(body.height, expected.body.height);
  EXPECT_DOUBLE_EQ(body.mass, expected.body.mass);
  EXPECT_DOUBLE_EQ(body.wheel_radius, expected.body.wheel_radius);
  EXPECT_DOUBLE_EQ(body.wheel_separation, expected.body.wheel_separation);
  EXPECT_DOUBLE_EQ(body.wheel_width, expected.body.wheel_width);
  EXPECT_DOUBLE_EQ(body.wheel_mass, expected.body.wheel_mass);
  EXPECT_DOUBLE_EQ(body.max_wheel_speed, expected.body.max_wheel_speed);
  EXPECT_DOUBLE_EQ(body.max_wheel_torque, expected.body.max_wheel_torque);
  EXPECT_EQ(body.ring.present, expected.body.ring.present);
  EXPECT_DOUBLE_EQ(body.ring.radius, expected.body.ring.radius);
  EXPECT_DOUBLE_EQ(body.ring.height, expected.body.ring.height);
  EXPECT_EQ(body.gripper.present, expected.body.gripper.present);
  EXPECT_DOUBLE_EQ(body.gripper.reach, expected.body.gripper.reach);
  EXPECT_DOUBLE_EQ(body.gripper.height, expected.body.gripper.height);
  EXPECT_DOUBLE_EQ(body.gripper.break_force, expected.body.gripper.break_force);
  EXPECT_EQ(body.flight.present, expected.body.flight.present);
  EXPECT_EQ(body.climbing.present, expected.body.climbing.present);
  EXPECT_EQ(body.climbing.arms.present, expected.body.climbing.arms.present);
  EXPECT_EQ(types(model->sensors), expected.sensors);
  EXPECT_EQ(types(model->actuators), expected.actuators);
  for (const auto& [name, text] : expected.attributes) {
    const auto dot = name.find('.');
    EXPECT_EQ(declared(*model, name.substr(0, dot), name.substr(dot + 1)), text) << name;
  }
}

const std::vector<std::string> kRingSensors = {"proximity_ring", "light_ring", "ground_sensors",
                                               "omnidirectional_camera"};
const std::vector<std::string> kAssemblySensors = {"ground_proximity", "grippable_ring", "gripper",
                                                   "traction"};

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

INSTANTIATE_TEST_SUITE_P(
    , ShippedModels,
    ::testing::Values(ShippedModel{"sbot.urdf",
                                   {.radius = 0.058,
                                    .height = 0.1,
                                    .mass = 0.66,
                                    .wheel_radius = 0.02,
                                    .wheel_separation = 0.1,
                                    .wheel_width = 0.015,
                                    .wheel_mass = 0.05,
                                    .max_wheel_speed = 0.1,
                                    .max_wheel_torque = 0.15,
                                    .ring = {},
                                    .gripper = {},
                                    .flight = {},
                                    .climbing = {},
                                    .power = {},
                                    .articulated = {}},
                                   kRingSensors,
                                   {"differential_drive", "led_ring", "prey_holder"},
                                   {{"proximity_ring.count", "16"},
                                    {"proximity_ring.range", "0.15"},
                                    {"light_ring.range", "5"},
                                    {"omnidirectional_camera.range", "0.6"},
                                    {"led_ring.count", "8"}}},
                      ShippedModel{"footbot_study.urdf",
                                   {.radius = 0.058,
                                    .height = 0.147,
                                    .mass = 0.84,
                                    .wheel_radius = 0.029,
                                    .wheel_separation = 0.095,
                                    .wheel_width = 0.014,
                                    .wheel_mass = 0.05,
                                    .max_wheel_speed = 0.1,
                                    .max_wheel_torque = 0.2,
                                    .ring = {.present = true, .radius = 0.06, .height = 0.141},
                                    .gripper = {.present = true,
                                                .reach = 0.071,
                                                .height = 0.141,
                                                .break_force = 50},
                                    .flight = {},
                                    .climbing = {},
                                    .power = {},
                                    .articulated = {}},
                                   kRingSensors + kAssemblySensors,
                                   {"differential_drive", "led_ring", "prey_holder", "gripper"},
                                   {{"proximity_ring.count", "24"},
                                    {"proximity_ring.range", "0.15"},
                                    {"light_ring.range", "5"},
                                    {"omnidirectional_camera.range", "0.6"},
                                    {"led_ring.count", "12"}}},
                      ShippedModel{
                          "footbot.urdf",
                          {.radius = 0.085,
                           .height = 0.147,
                           .mass = 1.8,
                           .wheel_radius = 0.029,
                           .wheel_separation = 0.14,
                           .wheel_width = 0.02,
                           .wheel_mass = 0.1,
                           .max_wheel_speed = 0.3,
                           .max_wheel_torque = 0.4,
                           .ring = {.present = true, .radius = 0.086, .height = 0.13},
                           .gripper = {.present = true,
                                       .reach = 0.1,
                                       .height = 0.13,
                                       .break_force = 50},
                           .flight = {},
                           .climbing = {},
                           .power = {},
                                    .articulated = {}},
                          std::vector<std::string>{"proximity_ring", "light_ring",
                                                   "ground_sensors", "omnidirectional_camera",
                                                   "range_and_bearing"} +
                              kAssemblySensors,
                          {"differential_drive", "led_ring", "range_and_bearing", "prey_holder",
                           "gripper"},
                          {{"proximity_ring.count", "24"},
                           {"proximity_ring.range", "0.1"},
                           {"proximity_ring.height", "0.06"},
                           {"omnidirectional_camera.height", "0.289"},
                           {"range_and_bearing.range", "3"},
                           {"led_ring.count", "12"}}},
                      ShippedModel{"eyebot.urdf",
                                   {.radius = 0.25,
                                    .height = 0.566,
                                    .mass = 1.0,
                                    .ring = {},
                                    .gripper = {},
                                    .flight = {.present = true},
                                    .climbing = {},
                                    .power = {},
                                    .articulated = {}},
                                   {"altimeter", "optical_flow", "battery", "ceiling_magnet",
                                    "downward_camera", "upward_camera", "range_and_bearing",
                                    "distance_scanner"},
                                   {"flight", "ceiling_magnet", "led_ring", "camera_pan_tilt",
                                    "range_and_bearing"},
                                   {{"altimeter.range", "4"},
                                    {"downward_camera.field_of_view", "3.1416"},
                                    {"distance_scanner.count", "24"},
                                    {"led_ring.count", "16"}}},
                      ShippedModel{"handbot.urdf",
                                   {.radius = 0.14,
                                    .height = 0.36,
                                    .mass = 1.8,
                                    .ring = {.present = true, .radius = 0.15, .height = 0.115},
                                    .gripper = {},
                                    .flight = {},
                                    .climbing = {.present = true, .arms = {.present = true}},
                                    .power = {},
                                    .articulated = {}},
                                   {"rope", "arm_encoders", "arm_camera", "arm_camera",
                                    "arm_camera", "proximity_ring", "grippable_ring",
                                    "range_and_bearing"},
                                   {"rope_launcher", "fans", "arms", "led_ring", "range_and_bearing"},
                                   {{"proximity_ring.count", "12"},
                                    {"proximity_ring.range", "0.1"},
                                    {"range_and_bearing.range", "3"},
                                    {"range_and_bearing.height", "0.36"},
                                    {"led_ring.count", "12"}}}),
    [](const auto& info) { return fs::path(info.param.file).stem().string(); });

TEST(ShippedFootbot, LinksJointsAndMaterials) {
  const auto model = loadRobotModel(kModels + "footbot.urdf", builtinDevices());
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  EXPECT_EQ(model->name, "footbot");
  EXPECT_EQ(model->root_link, "base_link");
  ASSERT_EQ(model->links.size(), 4u);
  EXPECT_EQ(model->links[1].name, "mast");  // file order

  const Joint* wheel = model->joint("left_wheel_joint");
  ASSERT_NE(wheel, nullptr);
  EXPECT_EQ(wheel->kind, Joint::Kind::continuous);
  EXPECT_EQ(wheel->parent, "base_link");
  EXPECT_EQ(wheel->child, "left_wheel");
  EXPECT_TRUE(wheel->axis.isApprox(Vec3(0, 1, 0)));
  EXPECT_TRUE(wheel->origin.position.isApprox(Vec3(0, 0.07, 0.029)));
  EXPECT_DOUBLE_EQ(wheel->effort, 0.4);

  const Link* tyre = model->link("left_wheel");
  ASSERT_NE(tyre, nullptr);
  EXPECT_FLOAT_EQ(tyre->visuals[0].rgba[0], 0.1f);  // the named material "tyre"
  EXPECT_DOUBLE_EQ(tyre->inertia(1, 1), 4.205e-5);
  // The wheel cylinder's axis (local z) lies along the joint axis.
  const Vec3 axis = tyre->collisions[0].origin.orientation * Vec3::UnitZ();
  EXPECT_NEAR(std::abs(axis.y()), 1.0, 1e-6);

  const Link* mast = model->link("mast");
  ASSERT_NE(mast, nullptr);
  const Shape& mirror = mast->visuals[1].shape;
  ASSERT_EQ(mirror.kind, Shape::Kind::mesh);
  ASSERT_NE(mirror.mesh, nullptr);
  EXPECT_EQ(mirror.mesh->vertices.size(), 10u);     // apex, 8 rim, top centre
  EXPECT_EQ(mirror.mesh->indices.size(), 16u * 3);  // 8 sides, 8 top
}

TEST(ShippedEyebot, FliesWithTheFlightItDeclares) {
  const auto model = loadRobotModel(kModels + "eyebot.urdf", builtinDevices());
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  const world::FlightSpec& flight = model->body.flight;
  EXPECT_TRUE(flight.present);
  EXPECT_DOUBLE_EQ(flight.centre_height, 0.28);
  EXPECT_TRUE(flight.inertia.isApprox(world::Vec3(0.037, 0.037, 0.022)));
  EXPECT_DOUBLE_EQ(flight.max_thrust, 20);
  EXPECT_DOUBLE_EQ(flight.fan_force, 1);
  EXPECT_DOUBLE_EQ(flight.fan_radius, 0.2);
  EXPECT_DOUBLE_EQ(flight.tilt_torque, 1);
  EXPECT_DOUBLE_EQ(flight.time_constant, 0.1);
  EXPECT_DOUBLE_EQ(flight.drag, 0.6);
  EXPECT_DOUBLE_EQ(flight.angular_drag, 0.05);
  EXPECT_DOUBLE_EQ(flight.max_speed, 0.5);
  EXPECT_DOUBLE_EQ(flight.max_climb, 0.3);
  EXPECT_DOUBLE_EQ(flight.battery, 144'000);
  EXPECT_DOUBLE_EQ(flight.idle_power, 20);
  EXPECT_DOUBLE_EQ(flight.hover_power, 100);
  EXPECT_DOUBLE_EQ(flight.magnet_force, 30);
  EXPECT_DOUBLE_EQ(flight.magnet_reach, 0.01);
}

// The hand-bot is the body the world's climbing tests simulate: the
// ClimbingSpec and ArmsSpec numbers, from its file.
TEST(ShippedHandbot, ClimbsWithTheRopeFansAndArmsItDeclares) {
  const auto model = loadRobotModel(kModels + "handbot.urdf", builtinDevices());
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  const world::ClimbingSpec& climbing = model->body.climbing;
  EXPECT_TRUE(climbing.present);
  EXPECT_DOUBLE_EQ(climbing.centre_height, 0.15);
  EXPECT_TRUE(climbing.inertia.isApprox(world::Vec3(0.024, 0.022, 0.011)));
  EXPECT_DOUBLE_EQ(climbing.base_height, 0.16);
  EXPECT_DOUBLE_EQ(climbing.body_width, 0.3);
  EXPECT_DOUBLE_EQ(climbing.body_depth, 0.14);
  EXPECT_DOUBLE_EQ(climbing.rope_length, 3);
  EXPECT_DOUBLE_EQ(climbing.max_tension, 40);
  EXPECT_DOUBLE_EQ(climbing.winch_speed, 0.1);
  EXPECT_DOUBLE_EQ(climbing.rope_stiffness, 3000);
  EXPECT_DOUBLE_EQ(climbing.rope_damping, 40);
  EXPECT_DOUBLE_EQ(climbing.fan_torque, 0.05);
  const world::ArmsSpec& arms = climbing.arms;
  EXPECT_TRUE(arms.present);
  EXPECT_NEAR(arms.nose_height, 0.27, 1e-12);
  EXPECT_NEAR(arms.arm_spacing, 0.2, 1e-12);
  EXPECT_NEAR(arms.min_reach, 0.2, 1e-12);
  EXPECT_NEAR(arms.max_reach, 0.35, 1e-12);
  EXPECT_DOUBLE_EQ(arms.nose_range, 1.57);
  EXPECT_DOUBLE_EQ(arms.nose_speed, 1);
  EXPECT_DOUBLE_EQ(arms.nose_torque, 3);
  EXPECT_DOUBLE_EQ(arms.arm_speed, 0.1);
  EXPECT_DOUBLE_EQ(arms.arm_force, 30);
  EXPECT_DOUBLE_EQ(arms.hand_speed, 2);
  EXPECT_DOUBLE_EQ(arms.hand_torque, 0.5);
  EXPECT_DOUBLE_EQ(arms.hand_mass, 0.15);
  EXPECT_TRUE(arms.hand_size.isApprox(world::Vec3(0.06, 0.06, 0.06)));
  EXPECT_DOUBLE_EQ(arms.claw_force, 50);
}

TEST(ShippedCasters, FloatOneMillimetreAboveTheFloor) {
  for (const char* file : {"sbot.urdf", "footbot_study.urdf", "footbot.urdf"}) {
    const auto model = loadRobotModel(kModels + file, builtinDevices());
    ASSERT_TRUE(model.ok()) << formatAll(model.errors());
    int casters = 0;
    for (const auto& g : model->link(model->root_link)->collisions)
      if (g.shape.kind == Shape::Kind::sphere) {
        ++casters;
        EXPECT_NEAR(g.origin.position.z() - g.shape.radius, 0.001, 1e-12) << file;
      }
    EXPECT_EQ(casters, 2) << file;
  }
}

// --- Meshes ---

TEST(Meshes, LoadTriangulatedAndScaled) {
  const auto model = loadRobotModel(kFixtures + "mesh_robot.urdf", testDevices());
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  const Link& base = model->links[0];
  const Shape& plain = base.visuals[0].shape;
  ASSERT_NE(plain.mesh, nullptr);
  EXPECT_EQ(plain.mesh_file, fs::path(kFixtures + "meshes/tetra.stl").lexically_normal().string());
  EXPECT_EQ(plain.mesh->vertices.size(), 4u);
  EXPECT_EQ(plain.mesh->indices.size(), 12u);
  EXPECT_FLOAT_EQ(plain.mesh->vertices[0].norm() + plain.mesh->vertices[1].norm() +
                      plain.mesh->vertices[2].norm() + plain.mesh->vertices[3].norm(),
                  3.0f);  // the origin and three unit points

  const Shape& scaled = base.collisions[0].shape;
  ASSERT_NE(scaled.mesh, nullptr);
  EXPECT_TRUE(scaled.mesh_scale.isApprox(Vec3(2, 2, 2)));
  EXPECT_FLOAT_EQ(scaled.mesh->vertices[1].norm() + scaled.mesh->vertices[2].norm() +
                      scaled.mesh->vertices[3].norm() + scaled.mesh->vertices[0].norm(),
                  6.0f);
}

TEST(Meshes, PackageUriFindsTheDirectoryAboveTheUrdf) {
  const auto model = loadRobotModel(kFixtures + "mesh_robot.urdf", testDevices());
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  const auto& visuals = model->links[0].visuals;
  EXPECT_EQ(visuals[1].shape.mesh_file, visuals[0].shape.mesh_file);
  EXPECT_EQ(visuals[1].shape.mesh, visuals[0].shape.mesh);  // one cached copy
}

TEST(Meshes, LoadingTwiceSharesTheCachedMesh) {
  const auto first = loadRobotModel(kFixtures + "mesh_robot.urdf", testDevices());
  const auto second = loadRobotModel(kFixtures + "mesh_robot.urdf", testDevices());
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_EQ(first->links[0].visuals[0].shape.mesh, second->links[0].visuals[0].shape.mesh);
  EXPECT_NE(first->links[0].visuals[0].shape.mesh, first->links[0].collisions[0].shape.mesh)
      << "another scale is another mesh";
}

// One triangle, (0 0 0) (X 0 0) (0 1 0), as an ASCII STL.
std::string triangleStl(const std::string& x) {
  return "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex " + x +
         " 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
}

// A long-lived process (a Python interpreter, a viewer) reloads its models:
// they must not keep a mesh file's old triangles.
TEST_F(InlineModel, AMeshFileRewrittenIsReadAgainWhenTheModelIsReloaded) {
  const std::string urdf = R"(<robot name="r"><link name="base"><visual><geometry>
    <mesh filename="triangle.stl"/></geometry></visual></link></robot>)";
  const fs::path mesh = fs::path(path()).parent_path() / "triangle.stl";
  const auto xOf = [](const Result<RobotModel>& model) {
    const auto& vertices = model->links[0].visuals[0].shape.mesh->vertices;
    float x = 0;
    for (const auto& v : vertices) x = std::max(x, v.x());
    return x;
  };
  fs::create_directories(mesh.parent_path());
  std::ofstream(mesh) << triangleStl("1");
  const auto first = load(urdf);
  ASSERT_TRUE(first.ok()) << formatAll(first.errors());
  EXPECT_EQ(xOf(first), 1.0f);
  EXPECT_EQ(load(urdf)->links[0].visuals[0].shape.mesh, first->links[0].visuals[0].shape.mesh)
      << "unchanged, the file is shared";

  // The same size, and perhaps the same modification time: the content differs.
  std::ofstream(mesh) << triangleStl("2");
  const auto rewritten = load(urdf);
  ASSERT_TRUE(rewritten.ok()) << formatAll(rewritten.errors());
  EXPECT_EQ(xOf(rewritten), 2.0f);
  EXPECT_EQ(xOf(first), 1.0f) << "a model loaded before keeps the mesh it was loaded with";

  std::ofstream(mesh) << triangleStl("3.5");
  const auto longer = load(urdf);
  ASSERT_TRUE(longer.ok()) << formatAll(longer.errors());
  EXPECT_EQ(xOf(longer), 3.5f);

  std::ofstream(mesh) << "solid t\nendsolid t\n";
  const auto emptied = onlyError(load(urdf));
  EXPECT_EQ(emptied.where.line, 2);
  EXPECT_TRUE(emptied.message.starts_with("cannot load mesh " + mesh.string() + ": "))
      << emptied.message;
}

TEST_F(InlineModel, FileUriTakesAnAbsolutePath) {
  const auto model = load(R"(<robot name="r"><link name="base"><visual><geometry>
    <mesh filename="file://)" +
                          kFixtures + R"(meshes/tetra.stl"/></geometry></visual></link></robot>)");
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  EXPECT_EQ(model->links[0].visuals[0].shape.mesh->vertices.size(), 4u);
}

// --- Errors name the file, line and element ---

TEST_F(InlineModel, MalformedXmlGivesTheLine) {
  const auto error = onlyError(load(R"(<robot name="r">
  <link name="base">
  </visual>
</robot>)"));
  EXPECT_EQ(error.where.file, path());
  EXPECT_EQ(error.where.line, 3);
  EXPECT_EQ(error.where.column, 3);
  EXPECT_NE(error.message.find("XML error"), std::string::npos) << error.message;
}

// Found by fuzzing (tests/fuzz/corpus/robot_model/no_root_element.urdf):
// TinyXML takes a declaration followed by text for a document.
TEST_F(InlineModel, ADocumentWithoutElementsIsRefused) {
  const auto error = onlyError(load("<?xml version=\"1.0\"?> !-- not a comment -->\n"));
  EXPECT_EQ(error.where.file, path());
  EXPECT_EQ(error.message, "expected a <robot> element, found none");
}

// Found by fuzzing (tests/fuzz/corpus/robot_model/utf8_cut_short.urdf): a
// UTF-8 sequence that the end of the text cuts short sent TinyXML reading
// past the end, so the loader refuses any text that is not UTF-8 first.
TEST_F(InlineModel, TextThatIsNotUtf8IsRefusedWhereItStopsBeingUtf8) {
  const std::string robot = "<robot name=\"r\">\n  <link name=\"b\u00e4se\"/>";
  const auto cut = onlyError(load(robot + "\xd4"));
  EXPECT_EQ(cut.where.file, path());
  EXPECT_EQ(cut.where.line, 2);
  EXPECT_EQ(cut.where.column, 22);  // characters, so the two bytes of the a-umlaut are one
  EXPECT_EQ(cut.message, "byte 0xD4 is not UTF-8, which robot models are written in");
  EXPECT_EQ(onlyError(load(robot + "\x80</robot>")).message,
            "byte 0x80 is not UTF-8, which robot models are written in");  // a stray continuation
  EXPECT_EQ(onlyError(load(robot + "\xff</robot>")).where.column, 22);
  EXPECT_EQ(onlyError(load(robot + "\xe2\x82</robot>")).where.column, 22);
  const auto nul = onlyError(load(robot + std::string("\n\0</robot>", 10)));
  EXPECT_EQ(nul.where.line, 3);
  EXPECT_EQ(nul.where.column, 1);
  EXPECT_EQ(nul.message, "a NUL byte: a robot model is XML text");
  const auto model = load(robot + "<!-- \xf0\x9f\xa4\x96 --></robot>");
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  EXPECT_EQ(model->links[0].name, "b\u00e4se");
}

// Found by fuzzing (tests/fuzz/corpus/robot_model/joint_loop.urdf): urdfdom
// leaks the links of a loop, so the loader refuses one before urdfdom sees it.
TEST_F(InlineModel, JointsMustJoinTheLinksIntoATree) {
  const std::string links = R"(<link name="a"/><link name="b"/><link name="c"/>)";
  const auto joint = [](const char* name, const char* parent, const char* child) {
    return std::string("<joint name=\"") + name + "\" type=\"fixed\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/></joint>\n";
  };
  const auto loop = onlyError(load("<robot name=\"r\">" + links + "\n" + joint("ab", "a", "b") +
                                   joint("bc", "b", "c") + joint("ca", "c", "a") + "</robot>"));
  EXPECT_EQ(loop.where.line, 4);
  EXPECT_EQ(loop.message, "joint 'ca' closes a loop of links through 'a'");
  const auto two = onlyError(load("<robot name=\"r\">" + links + "\n" + joint("ab", "a", "b") +
                                  joint("cb", "c", "b") + "</robot>"));
  EXPECT_EQ(two.where.line, 3);
  EXPECT_EQ(two.message, "link 'b' is the child of joints 'ab' and 'cb'");
}

TEST_F(InlineModel, MissingMeshNamesTheFileTheElementAndThePathTried) {
  const auto error = onlyError(load(R"(<robot name="r">
  <link name="base">
    <visual><geometry>
      <mesh filename="meshes/missing.stl"/>
    </geometry></visual>
  </link>
</robot>)"));
  EXPECT_EQ(error.where.line, 4);
  EXPECT_NE(error.message.find("'meshes/missing.stl' not found"), std::string::npos)
      << error.message;
  const std::string tried = (fs::path(path()).parent_path() / "meshes/missing.stl").string();
  EXPECT_NE(error.message.find("tried " + tried), std::string::npos) << error.message;
}

TEST_F(InlineModel, UnknownPackageIsReported) {
  const auto error = onlyError(load(R"(<robot name="r">
  <link name="base"><visual><geometry>
    <mesh filename="package://no_such_package_here/a.stl"/>
  </geometry></visual></link>
</robot>)"));
  EXPECT_EQ(error.where.line, 3);
  EXPECT_NE(error.message.find("no directory 'no_such_package_here'"), std::string::npos)
      << error.message;
}

TEST_F(InlineModel, JointToAMissingLink) {
  const auto error = onlyError(load(R"(<robot name="r">
  <link name="base"/>
  <joint name="j" type="fixed">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>)"));
  EXPECT_EQ(error.where.line, 5);
  EXPECT_EQ(error.message, "joint 'j': child link 'arm' is not defined");
}

TEST_F(InlineModel, LinkWithoutAName) {
  const auto error = onlyError(load("<robot name=\"r\">\n  <link/>\n</robot>"));
  EXPECT_EQ(error.where.line, 2);
  EXPECT_EQ(error.message, "<link> needs a name");
}

TEST_F(InlineModel, UrdfdomErrorsFailTheModelEvenWhenItReturnsOne) {
  // urdfdom logs the bad mass, drops the inertial and returns a model.
  const auto result = load(R"(<robot name="r">
  <link name="base"><inertial><mass value="heavy"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
</robot>)");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.errors().front().where.file, path());
  EXPECT_NE(formatAll(result.errors()).find("mass [heavy] is not a float"), std::string::npos)
      << formatAll(result.errors());
}

TEST_F(InlineModel, DeviceDeclarationsKeepEveryAttributeButType) {
  const auto model = load(wheeledRobot(R"(  <swarmsim>
    <sensor type="proximity_ring" count="16" range="0.15"/>
    <sensor type="ground_sensors"/>
    <actuator type="differential_drive" body="treels" left_joint="left_joint" right_joint="right_joint"/>
  </swarmsim>
)"));
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  ASSERT_EQ(model->sensors.size(), 2u);
  const DeviceDeclaration& ring = model->sensors[0];
  EXPECT_EQ(ring.type, "proximity_ring");
  ASSERT_EQ(ring.params.size(), 2u);
  EXPECT_EQ(ring.params[1].key, "range");
  EXPECT_EQ(ring.params[1].text, "0.15");
  EXPECT_EQ(ring.where.line, 8);
  EXPECT_EQ(model->sensors[1].where.key_path, "swarmsim/sensor[1]");
  EXPECT_EQ(model->actuators[0].where.key_path, "swarmsim/actuator[0]");
}

TEST_F(InlineModel, WheeledBodyIsDerivedWithTheRegistryDefaultSpeed) {
  const auto model = load(wheeledRobot(R"(  <swarmsim>
    <actuator type="differential_drive" body="treels" left_joint="left_joint" right_joint="right_joint"/>
  </swarmsim>
)"));
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  EXPECT_DOUBLE_EQ(model->body.radius, 0.05);
  EXPECT_DOUBLE_EQ(model->body.height, 0.09);
  EXPECT_DOUBLE_EQ(model->body.mass, 0.1);
  EXPECT_DOUBLE_EQ(model->body.wheel_radius, 0.02);
  EXPECT_DOUBLE_EQ(model->body.wheel_width, 0.01);
  EXPECT_DOUBLE_EQ(model->body.wheel_separation, 0.08);
  EXPECT_DOUBLE_EQ(model->body.max_wheel_speed, 0.1);  // DriveParams' default
  EXPECT_DOUBLE_EQ(model->body.max_wheel_torque, 0.1);
  EXPECT_DOUBLE_EQ(model->body.no_load_wheel_speed, 7.5 * 0.02);  // joint velocity x wheel radius
}

// The joint velocity is the motor's no-load speed: a motor that could not
// reach max_speed is refused at the joint.
TEST_F(InlineModel, AMotorSlowerThanItsMaxSpeedIsRefused) {
  std::string text = wheeledRobot(R"(  <swarmsim>
    <actuator type="differential_drive" body="treels" left_joint="left_joint" right_joint="right_joint" max_speed="0.2"/>
  </swarmsim>
)");
  const auto error = onlyError(load(text));
  EXPECT_EQ(error.where.line, 4);
  EXPECT_NE(error.message.find("must exceed max_speed / wheel radius = 10 rad/s"), std::string::npos) << error.message;
}

// Its wheels' joints are joints still: never one rigid body that ignores them.
TEST_F(InlineModel, WithoutADriveItsJointsMakeABodyOfLinksWhoseRootNeedsAMass) {
  const auto error = onlyError(load(wheeledRobot("")));
  EXPECT_EQ(error.where.line, 2);
  EXPECT_EQ(error.message, "link 'base' has no mass (it is the root): give it an <inertial> with a mass and inertia");
  std::string massive = wheeledRobot("");
  replaceAll(massive, R"(<link name="base">)",
             R"(<link name="base"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>)");
  const auto model = load(massive);
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  ASSERT_TRUE(model->body.articulated);
  EXPECT_EQ(model->body.articulated->joints.size(), 2u);
  EXPECT_DOUBLE_EQ(model->body.mass, 0.2);
  EXPECT_NEAR(model->body.radius, 0.06, 1e-9);  // the wheels (upright cylinders here) reach farthest
}

TEST_F(InlineModel, UnknownDeviceTypeListsTheValidOnes) {
  const auto error = onlyError(load(R"(<robot name="r">
  <link name="base"/>
  <swarmsim>
    <sensor type="sonar" count="3"/>
  </swarmsim>
</robot>)"));
  EXPECT_EQ(error.where.line, 4);
  EXPECT_EQ(error.where.key_path, "swarmsim/sensor[0].type");
  EXPECT_EQ(error.message,
            "<sensor> unknown type 'sonar'; valid: proximity_ring, ground_sensors, camera");
}

TEST_F(InlineModel, TwoSensorsOfATypeThatAllowsOneAreRefused) {
  const auto error = onlyError(load(R"(<robot name="r">
  <link name="base"/>
  <swarmsim>
    <sensor type="proximity_ring" count="8"/>
    <sensor type="ground_sensors"/>
    <sensor type="proximity_ring" count="16" range="0.2"/>
  </swarmsim>
</robot>)"));
  EXPECT_EQ(error.where.line, 6);
  EXPECT_EQ(error.where.key_path, "swarmsim/sensor[2].type");
  EXPECT_EQ(error.message,
            "a second <sensor type=\"proximity_ring\"> (the first is at line 4); a robot has at "
            "most one, as the second would overwrite the first's readings");
}

TEST_F(InlineModel, TwoActuatorsOfOneTypeAreRefused) {
  const auto error = onlyError(load(wheeledRobot(R"(  <swarmsim>
    <actuator type="differential_drive" body="treels" left_joint="left_joint" right_joint="right_joint"/>
    <actuator type="differential_drive" body="treels" left_joint="left_joint" right_joint="right_joint"/>
  </swarmsim>
)")));
  EXPECT_EQ(error.where.line, 9);
  EXPECT_EQ(error.where.key_path, "swarmsim/actuator[1].type");
  EXPECT_NE(error.message.find("overwrite the first's commands"), std::string::npos) << error.message;
}

TEST_F(InlineModel, SensorsOfATypeThatAllowsOnePerMountMustDifferInMount) {
  const std::string two_mounts = R"(<robot name="r">
  <link name="base"/>
  <swarmsim>
    <sensor type="camera"/>
    <sensor type="camera" mount="left_hand"/>
    SECOND
  </swarmsim>
</robot>)";
  std::string fine = two_mounts;
  replaceAll(fine, "SECOND", R"(<sensor type="camera" mount="right_hand"/>)");
  const auto model = load(fine);
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  EXPECT_EQ(model->sensors.size(), 3u);
  std::string twin = two_mounts;
  replaceAll(twin, "SECOND", R"(<sensor type="camera" mount="nose"/>)");  // the first's by default
  const auto error = onlyError(load(twin));
  EXPECT_EQ(error.where.line, 6);
  EXPECT_EQ(error.where.key_path, "swarmsim/sensor[2].mount");
  EXPECT_EQ(error.message,
            "a second <sensor type=\"camera\"> with mount \"nose\" (the first is at line 4); each "
            "must have its own mount");
}

TEST_F(InlineModel, ASensorMayHaveItsOwnNoiseInPlaceOfTheScenarios) {
  const auto model = load(wheeledRobot(R"(  <swarmsim>
    <sensor type="proximity_ring" noise="0.002"/>
    <sensor type="ground_sensors"/>
    <actuator type="differential_drive" body="treels" left_joint="left_joint" right_joint="right_joint"/>
  </swarmsim>
)"));
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  EXPECT_EQ(model->sensors[0].noise, 0.002);
  EXPECT_TRUE(model->sensors[0].params.empty());
  EXPECT_TRUE(std::isnan(model->sensors[1].noise));
}

TEST_F(InlineModel, ASensorsNoiseOutsideZeroToOneIsLocated) {
  const auto error = onlyError(load(R"(<robot name="r">
  <link name="base"/>
  <swarmsim>
    <sensor type="ground_sensors" noise="1.5"/>
  </swarmsim>
</robot>)"));
  EXPECT_EQ(error.where.line, 4);
  EXPECT_EQ(error.where.key_path, "swarmsim/sensor[0].noise");
  EXPECT_EQ(error.message, "noise: '1.5' is not a relative noise in [0, 1] (0.01 is +/-1 %)");
}

TEST_F(InlineModel, AnActuatorHasNoNoise) {
  const auto error = onlyError(load(wheeledRobot(R"(  <swarmsim>
    <actuator type="differential_drive" body="treels" left_joint="left_joint" right_joint="right_joint"
              noise="0.1"/>
  </swarmsim>
)")));
  EXPECT_EQ(error.where.key_path, "swarmsim/actuator[0].noise") << error.message;
}

TEST_F(InlineModel, BadAttributeValueIsLocatedAtItsElement) {
  const auto error = onlyError(load(R"(<robot name="r">
  <link name="base"/>
  <swarmsim>
    <sensor type="ground_sensors"/>
    <sensor type="proximity_ring" count="16" range="far"/>
  </swarmsim>
</robot>)"));
  EXPECT_EQ(error.where.line, 5);
  EXPECT_EQ(error.where.column, 5);
  EXPECT_EQ(error.where.key_path, "swarmsim/sensor[1].range");
  EXPECT_EQ(error.message, "proximity_ring: parameter 'range': expected a number, got 'far'");
}

TEST_F(InlineModel, UnknownElementInTheSwarmsimBlock) {
  const auto error = onlyError(load(R"(<robot name="r">
  <link name="base"/>
  <swarmsim>
    <sensor type="ground_sensors"/>
    <gripper type="magnet"/>
  </swarmsim>
</robot>)"));
  EXPECT_EQ(error.where.line, 5);
  EXPECT_EQ(error.where.key_path, "swarmsim/gripper");
  EXPECT_EQ(error.message, "unknown element <gripper>; valid: sensor, actuator, power");
}

TEST_F(InlineModel, PowerGivesIdlePowerAndMotorEfficiency) {
  const auto model = load(R"(<robot name="r">
  <link name="base"/>
  <swarmsim>
    <power idle="12.5" motor_efficiency="0.4"/>
  </swarmsim>
</robot>)");
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  EXPECT_EQ(model->body.power.idle, 12.5);
  EXPECT_EQ(model->body.power.motor_efficiency, 0.4);
}

TEST_F(InlineModel, BadPowerValuesAreLocated) {
  const auto result = load(R"(<robot name="r">
  <link name="base"/>
  <swarmsim>
    <power idle="-1" motor_efficiency="1.5" volts="12"/>
  </swarmsim>
</robot>)");
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.errors().size(), 3u) << formatAll(result.errors());
  EXPECT_EQ(result.errors()[0].where.line, 4);
  EXPECT_EQ(result.errors()[0].where.key_path, "swarmsim/power.idle");
  EXPECT_EQ(result.errors()[0].message, "idle: '-1' is not a power in W (0 or more)");
  EXPECT_EQ(result.errors()[1].message, "motor_efficiency: '1.5' is not a share in (0, 1]");
  EXPECT_EQ(result.errors()[2].message, "unknown attribute 'volts'; valid: idle, motor_efficiency");
}

TEST_F(InlineModel, DriveNamingAMissingJoint) {
  const auto error = onlyError(load(wheeledRobot(R"(  <swarmsim>
    <actuator type="differential_drive" body="treels" left_joint="left_axle" right_joint="right_joint"/>
  </swarmsim>
)")));
  EXPECT_EQ(error.where.line, 8);
  EXPECT_EQ(error.where.key_path, "swarmsim/actuator[0].left_joint");
  EXPECT_EQ(error.message, "differential_drive: no joint named 'left_axle'");
}

TEST_F(InlineModel, WheelsThatCannotSteerOrStickOutAreRefused) {
  std::string same_place = wheeledRobot(R"(  <swarmsim>
    <actuator type="differential_drive" body="treels" left_joint="left_joint" right_joint="right_joint"/>
  </swarmsim>
)");
  std::string outside = same_place;
  replaceAll(same_place, "0 -0.04 0.02", "0 0.04 0.02");
  EXPECT_NE(onlyError(load(same_place)).message.find("they need to be apart to steer"),
            std::string::npos);
  replaceAll(outside, "0 -0.04 0.02", "0 -0.2 0.02");
  replaceAll(outside, "0 0.04 0.02", "0 0.2 0.02");
  const auto error = onlyError(load(outside));
  EXPECT_EQ(error.where.line, 8);
  EXPECT_NE(error.message.find("outside the body's 0.05 m radius"), std::string::npos);
}

TEST_F(InlineModel, WheelLinkWithoutACylinder) {
  const auto result = load(wheeledRobot(R"(  <swarmsim>
    <actuator type="differential_drive" body="treels" left_joint="left_joint" right_joint="right_joint"/>
  </swarmsim>
)",
                                        "<sphere radius=\"0.02\"/>"));
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.errors().size(), 2u) << formatAll(result.errors());
  EXPECT_EQ(result.errors()[0].where.line, 3);  // the left wheel's <link>
  EXPECT_EQ(result.errors()[0].message, "wheel link 'left_wheel' needs a collision cylinder");
}

TEST_F(InlineModel, BadFlightValueNamesTheAttribute) {
  const auto error = onlyError(load(R"(<robot name="r">
  <link name="base"/>
  <swarmsim>
    <actuator type="flight" max_thrust="-1"/>
  </swarmsim>
</robot>)",
                                    builtinDevices()));
  EXPECT_EQ(error.where.file, path());
  EXPECT_EQ(error.where.line, 4);
  EXPECT_EQ(error.where.key_path, "swarmsim/actuator[0].max_thrust");
  EXPECT_EQ(error.message, "flight: parameter 'max_thrust': value -1 is outside [0.01, 10000]");
}

TEST_F(InlineModel, ARobotThatDrivesCannotFly) {
  const auto error = onlyError(load(wheeledRobot(R"(  <swarmsim>
    <actuator type="differential_drive" body="treels" left_joint="left_joint" right_joint="right_joint"/>
    <actuator type="flight"/>
  </swarmsim>
)"),
                                    builtinDevices()));
  EXPECT_EQ(error.where.line, 9);
  EXPECT_EQ(error.where.key_path, "swarmsim/actuator[1]");
  EXPECT_NE(error.message.find("also declares differential_drive"), std::string::npos)
      << error.message;
}

TEST_F(InlineModel, FlightSensorsNeedAFlyingBody) {
  const auto error = onlyError(load(R"(<robot name="r">
  <link name="base"/>
  <swarmsim>
    <sensor type="altimeter"/>
  </swarmsim>
</robot>)",
                                    builtinDevices()));
  EXPECT_EQ(error.where.line, 4);
  EXPECT_EQ(error.message, "altimeter needs <actuator type=\"flight\">: it is part of a flying body");
}

TEST_F(InlineModel, UndefinedMaterial) {
  const auto error = onlyError(load(R"(<robot name="r">
  <material name="steel"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base"><visual><geometry><box size="1 1 1"/></geometry>
    <material name="stell"/>
  </visual></link>
</robot>)"));
  EXPECT_EQ(error.where.line, 4);
  EXPECT_EQ(error.message, "material 'stell' is not defined");
}

TEST_F(InlineModel, ErrorsComeInLineOrder) {
  const auto result = load(R"(<robot name="r">
  <link name="base"><visual><geometry><mesh filename="none.stl"/></geometry></visual></link>
  <swarmsim><sensor type="sonar"/></swarmsim>
  <joint name="j" type="fixed"><parent link="base"/><child link="arm"/></joint>
</robot>)");
  ASSERT_EQ(result.errors().size(), 3u) << formatAll(result.errors());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(result.errors()[i].where.line, i + 2);
}

// --- The climbing body ---

// A hand-bot reduced to what the loader reads: the base and upper body, a
// nose, two arms and two hands; `extra` goes on line 16, in the <swarmsim>
// block after the rope launcher (line 14) and the arms (line 15).
std::string climbingRobot(const std::string& extra) {
  std::string text = R"(<robot name="r">
  <link name="base"><inertial><origin xyz="0 0 0.15"/><mass value="1.4"/><inertia ixx="0.024" ixy="0" ixz="0" iyy="0.022" iyz="0" izz="0.011"/></inertial><collision><origin xyz="0 0 0.08"/><geometry><cylinder radius="0.14" length="0.16"/></geometry></collision><collision><origin xyz="0 0 0.26"/><geometry><box size="0.14 0.3 0.2"/></geometry></collision></link>
  <link name="nose"/>
  <joint name="nose_joint" type="revolute"><parent link="base"/><child link="nose"/><origin xyz="0.07 0 0.27"/><axis xyz="1 0 0"/><limit lower="-1.5" upper="1.5" effort="3" velocity="1"/></joint>
  <link name="left_arm"/>
  <joint name="left_arm_joint" type="prismatic"><parent link="nose"/><child link="left_arm"/><origin xyz="0.13 0.1 0"/>SLIDE</joint>
  <link name="right_arm"/>
  <joint name="right_arm_joint" type="prismatic"><parent link="nose"/><child link="right_arm"/><origin xyz="0.13 -0.1 0"/>SLIDE</joint>
  <link name="left_hand">HAND</link>
  <joint name="left_hand_joint" type="continuous"><parent link="left_arm"/><child link="left_hand"/>TURN</joint>
  <link name="right_hand">HAND</link>
  <joint name="right_hand_joint" type="continuous"><parent link="right_arm"/><child link="right_hand"/>TURN</joint>
  <swarmsim>
    <actuator type="rope_launcher"/>
    <actuator type="arms" nose_joint="nose_joint" left_arm_joint="left_arm_joint" right_arm_joint="right_arm_joint" left_hand_joint="left_hand_joint" right_hand_joint="right_hand_joint"/>
EXTRA  </swarmsim>
</robot>
)";
  replaceAll(text, "SLIDE",
             R"(<axis xyz="1 0 0"/><limit lower="0" upper="0.15" effort="30" velocity="0.1"/>)");
  replaceAll(
      text, "HAND",
      R"(<inertial><mass value="0.15"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial><collision><geometry><box size="0.06 0.05 0.04"/></geometry></collision>)");
  replaceAll(text, "TURN", R"(<axis xyz="1 0 0"/><limit effort="0.5" velocity="2"/>)");
  replaceAll(text, "EXTRA", extra);
  return text;
}

TEST_F(InlineModel, ClimbingBodyComesFromTheRootLinkAndTheArmsFromTheirJoints) {
  const auto model = load(climbingRobot(""), builtinDevices());
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  const world::BodySpec& body = model->body;
  EXPECT_DOUBLE_EQ(body.radius, 0.14);
  EXPECT_DOUBLE_EQ(body.height, 0.36);  // the upper body's top, where the rope starts
  EXPECT_DOUBLE_EQ(body.mass, 1.7);
  const world::ClimbingSpec& climbing = body.climbing;
  ASSERT_TRUE(climbing.present);
  EXPECT_DOUBLE_EQ(climbing.base_height, 0.16);
  EXPECT_DOUBLE_EQ(climbing.body_depth, 0.14);
  EXPECT_DOUBLE_EQ(climbing.body_width, 0.3);
  EXPECT_DOUBLE_EQ(climbing.centre_height, 0.15);
  EXPECT_TRUE(climbing.inertia.isApprox(world::Vec3(0.024, 0.022, 0.011)));
  EXPECT_DOUBLE_EQ(climbing.rope_length, world::ClimbingSpec{}.rope_length);  // the default
  EXPECT_EQ(climbing.fan_torque, 0);  // no fans declared
  const world::ArmsSpec& arms = climbing.arms;
  ASSERT_TRUE(arms.present);
  EXPECT_NEAR(arms.nose_height, 0.27, 1e-12);
  EXPECT_NEAR(arms.arm_spacing, 0.2, 1e-12);
  EXPECT_NEAR(arms.min_reach, 0.2, 1e-12);  // nose 0.07 + arm 0.13 + limit 0
  EXPECT_NEAR(arms.max_reach, 0.35, 1e-12);
  EXPECT_DOUBLE_EQ(arms.nose_range, 1.5);
  EXPECT_DOUBLE_EQ(arms.nose_torque, 3);
  EXPECT_DOUBLE_EQ(arms.arm_speed, 0.1);
  EXPECT_DOUBLE_EQ(arms.arm_force, 30);
  EXPECT_DOUBLE_EQ(arms.hand_speed, 2);
  EXPECT_DOUBLE_EQ(arms.hand_mass, 0.15);
  EXPECT_TRUE(arms.hand_size.isApprox(world::Vec3(0.06, 0.05, 0.04)));
  EXPECT_DOUBLE_EQ(arms.claw_force, world::ArmsSpec{}.claw_force);
  // The links the world moves: their origins are where it has the nose's
  // axis and the hands' centres.
  ASSERT_EQ(model->moving_links.size(), 3u);
  const std::array<std::string, 3> names{"nose", "left_hand", "right_hand"};
  for (std::size_t k = 0; k < 3; ++k) {
    const MovingLink& link = model->moving_links[k];
    EXPECT_EQ(link.link, names[k]);
    EXPECT_LT(link.frame.position.norm(), 1e-12) << names[k];
    EXPECT_TRUE(link.frame.orientation.isApprox(Eigen::Quaterniond::Identity())) << names[k];
  }
}

TEST_F(InlineModel, TheWorldsFramesOfTheMovingLinksMayLieApartFromTheirOrigins) {
  // The nose's axis 2 cm behind the upper body's front, where the arms
  // model mounts it; the hands' collision boxes 1 cm ahead of their links'
  // origins, and the left hand's link turned a quarter turn about x.
  std::string text = climbingRobot("");
  replaceAll(text, R"(<origin xyz="0.07 0 0.27"/>)", R"(<origin xyz="0.05 0 0.27"/>)");
  replaceAll(text, R"(<collision><geometry><box size="0.06 0.05 0.04"/>)",
             R"(<collision><origin xyz="0.01 0 0"/><geometry><box size="0.06 0.05 0.04"/>)");
  replaceAll(text, R"(<child link="left_hand"/>)",
             R"(<child link="left_hand"/><origin rpy="1.5707963267948966 0 0"/>)");
  const auto model = load(text, builtinDevices());
  ASSERT_TRUE(model.ok()) << formatAll(model.errors());
  EXPECT_NEAR(model->body.climbing.arms.min_reach, 0.19, 1e-12);  // 0.05 + 0.13 + 0.01
  ASSERT_EQ(model->moving_links.size(), 3u);
  const Pose3 &nose = model->moving_links[0].frame, &left = model->moving_links[1].frame,
              &right = model->moving_links[2].frame;
  EXPECT_TRUE(nose.position.isApprox(Vec3(0.02, 0, 0)));
  EXPECT_TRUE(nose.orientation.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_TRUE(right.position.isApprox(Vec3(0.01, 0, 0)));
  EXPECT_TRUE(right.orientation.isApprox(Eigen::Quaterniond::Identity()));
  // In the turned link's frame: the centre still 1 cm along x, the world's
  // axes turned back.
  EXPECT_TRUE(left.position.isApprox(Vec3(0.01, 0, 0)));
  EXPECT_TRUE(left.orientation.isApprox(
      Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()))));
}

// The issue: a URDF joint the behaviour expects but the model lacks is a
// located error when the model loads, not a surprise in the run.
TEST_F(InlineModel, ArmsNamingAMissingJoint) {
  std::string text = climbingRobot("");
  replaceAll(text, R"(left_hand_joint="left_hand_joint")", R"(left_hand_joint="left_wrist")");
  const auto error = onlyError(load(text, builtinDevices()));
  EXPECT_EQ(error.where.file, path());
  EXPECT_EQ(error.where.line, 15);
  EXPECT_EQ(error.where.key_path, "swarmsim/actuator[1].left_hand_joint");
  EXPECT_EQ(error.message, "arms: no joint named 'left_wrist' (left_hand_joint)");
}

TEST_F(InlineModel, ArmsJointOfTheWrongType) {
  std::string text = climbingRobot("");
  replaceAll(text, R"(name="left_arm_joint" type="prismatic")",
             R"(name="left_arm_joint" type="revolute")");
  const auto error = onlyError(load(text, builtinDevices()));
  EXPECT_EQ(error.where.line, 6);
  EXPECT_EQ(error.message, "arms: joint 'left_arm_joint' (left_arm_joint) must be prismatic");
}

TEST_F(InlineModel, ArmsJointTurnedAwayFromTheForwardAxis) {
  std::string text = climbingRobot("");
  // Its axis is x in its own frame, which is turned to the body's y.
  replaceAll(text, R"(<child link="left_hand"/><axis)",
             R"(<child link="left_hand"/><origin rpy="0 0 1.5707963267948966"/><axis)");
  const auto error = onlyError(load(text, builtinDevices()));
  EXPECT_EQ(error.where.line, 10);
  EXPECT_EQ(error.message,
            "arms: joint 'left_hand_joint' has its axis along (0 1 0) in the body's frame; the "
            "arms model needs it along x (1 0 0)");
}

TEST_F(InlineModel, ArmsJointWithoutItsMotorsLimits) {
  std::string text = climbingRobot("");
  replaceAll(text, R"(<child link="left_hand"/><axis xyz="1 0 0"/><limit effort="0.5" velocity="2"/>)",
             R"(<child link="left_hand"/><axis xyz="1 0 0"/>)");
  const auto error = onlyError(load(text, builtinDevices()));
  EXPECT_EQ(error.where.line, 10);
  EXPECT_NE(error.message.find("'left_hand_joint' needs <limit effort=\"...\" velocity=\"...\">"),
            std::string::npos)
      << error.message;
}

TEST_F(InlineModel, ArmsJointsOutOfTheirChain) {
  std::string text = climbingRobot("");
  replaceAll(text, R"(<parent link="nose"/><child link="left_arm"/>)",
             R"(<parent link="base"/><child link="left_arm"/>)");
  const auto error = onlyError(load(text, builtinDevices()));
  EXPECT_EQ(error.where.line, 6);
  EXPECT_EQ(error.message,
            "arms: joint 'left_arm_joint' must hang from the nose's link 'nose', not 'base'");
}

TEST_F(InlineModel, ArmsThatDifferAreRefused) {
  std::string text = climbingRobot("");
  replaceAll(text,
             R"(<origin xyz="0.13 -0.1 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.15")",
             R"(<origin xyz="0.13 -0.1 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.2")");
  const auto error = onlyError(load(text, builtinDevices()));
  EXPECT_EQ(error.where.line, 15);
  EXPECT_EQ(error.where.key_path, "swarmsim/actuator[1].right_arm_joint");
  EXPECT_NE(error.message.find("the two arms differ"), std::string::npos) << error.message;
}

TEST_F(InlineModel, ArmsPlacedWhereTheArmsModelCannotPutThem) {
  std::string swapped = climbingRobot("");
  replaceAll(swapped, R"(<origin xyz="0.13 0.1 0"/>)", "LEFT");
  replaceAll(swapped, R"(<origin xyz="0.13 -0.1 0"/>)", R"(<origin xyz="0.13 0.1 0"/>)");
  replaceAll(swapped, "LEFT", R"(<origin xyz="0.13 -0.1 0"/>)");
  EXPECT_NE(onlyError(load(swapped, builtinDevices())).message.find("on the body's left (y > 0)"),
            std::string::npos);

  std::string low = climbingRobot("");
  replaceAll(low, R"(0.1 0"/>)", R"(0.1 -0.05"/>)");
  const auto error = onlyError(load(low, builtinDevices()));
  EXPECT_EQ(error.where.line, 10);
  EXPECT_NE(error.message.find("the hands' centres are at 0.22 m; the arms model puts them at "
                               "the nose's height, 0.27 m"),
            std::string::npos)
      << error.message;

  std::string lopsided = climbingRobot("");
  replaceAll(lopsided, R"(lower="-1.5" upper="1.5")", R"(lower="-1" upper="1.5")");
  EXPECT_NE(onlyError(load(lopsided, builtinDevices())).message.find("limits lower = -upper"),
            std::string::npos);
}

TEST_F(InlineModel, ClimbingBodyNeedsItsBaseAndUpperBody) {
  std::string text = climbingRobot("");
  replaceAll(text, R"(<collision><origin xyz="0 0 0.26"/>)", R"(<collision><origin xyz="0 0 0.3"/>)");
  const auto error = onlyError(load(text, builtinDevices()));
  EXPECT_EQ(error.where.line, 2);
  EXPECT_NE(error.message.find("rope_launcher: root link 'base' needs the climbing body's "
                               "collision shapes"),
            std::string::npos)
      << error.message;
}

TEST_F(InlineModel, ClimbingBodyNeedsItsPrincipalAxesAlongTheBodys) {
  std::string text = climbingRobot("");
  replaceAll(text, R"(ixx="0.024" ixy="0")", R"(ixx="0.024" ixy="0.005")");
  const auto error = onlyError(load(text, builtinDevices()));
  EXPECT_EQ(error.where.line, 2);
  EXPECT_EQ(error.message,
            "rope_launcher: root link 'base' has a product of inertia of 0.005 kg m^2; the "
            "climbing body needs its principal axes along the body's axes");
}

TEST_F(InlineModel, ARobotClimbsFliesOrDrives) {
  const auto drives = onlyError(load(wheeledRobot(R"(  <swarmsim>
    <actuator type="differential_drive" body="treels" left_joint="left_joint" right_joint="right_joint"/>
    <actuator type="rope_launcher"/>
  </swarmsim>
)"),
                                     builtinDevices()));
  EXPECT_EQ(drives.where.line, 9);
  EXPECT_EQ(drives.where.key_path, "swarmsim/actuator[1]");
  EXPECT_EQ(drives.message,
            "rope_launcher: a robot either drives, flies or climbs; this one also declares "
            "differential_drive");
  const auto flies = onlyError(load(climbingRobot(R"(    <actuator type="flight"/>
)"),
                                    builtinDevices()));
  EXPECT_EQ(flies.where.line, 16);
  EXPECT_NE(flies.message.find("this one also declares rope_launcher"), std::string::npos)
      << flies.message;
}

TEST_F(InlineModel, ClimbingPartsNeedARopeLauncher) {
  const auto result = load(R"(<robot name="r">
  <link name="base"/>
  <swarmsim>
    <sensor type="arm_encoders"/>
    <actuator type="arms"/>
  </swarmsim>
</robot>)",
                           builtinDevices());
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.errors().size(), 2u) << formatAll(result.errors());
  EXPECT_EQ(result.errors()[0].where.line, 4);
  EXPECT_EQ(result.errors()[0].message,
            "arm_encoders needs <actuator type=\"rope_launcher\">: it is part of a climbing body");
  EXPECT_EQ(result.errors()[1].where.line, 5);
  EXPECT_EQ(result.errors()[1].message,
            "arms needs <actuator type=\"rope_launcher\">: it is part of a climbing body");
}

TEST_F(InlineModel, ArmEncodersNeedTheArms) {
  std::string text = climbingRobot(R"(    <sensor type="arm_encoders"/>
)");
  replaceAll(text, R"(<actuator type="arms")", R"(<actuator type="fans")");
  replaceAll(text, R"( nose_joint="nose_joint" left_arm_joint="left_arm_joint" right_arm_joint="right_arm_joint" left_hand_joint="left_hand_joint" right_hand_joint="right_hand_joint")", "");
  const auto error = onlyError(load(text, builtinDevices()));
  EXPECT_EQ(error.where.line, 16);
  EXPECT_EQ(error.message, "the arm_encoders sensor needs <actuator type=\"arms\"> to read");
}

}  // namespace
}  // namespace swarmsim::robots
