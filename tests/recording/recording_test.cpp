// Recording files: exact round trips, seeking, size, and clean errors on
// files that are cut short, corrupted, foreign or hostile.
#include "recording/recording.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>

namespace swarmsim::recording {
namespace {

namespace fs = std::filesystem;
using Camera = scenario::CameraDefinition;
using Counter = scenario::OverlayCounter;

// A field added to CameraDefinition must be stored in recordings too
// (writeScene, readScene, docs/recording.md); then update this size.
static_assert(sizeof(Camera) == 224, "store the new CameraDefinition field in recordings");
// The same for the terrain, kept whole; an obstacle keeps what shows.
static_assert(sizeof(world::HeightField) == 64 && sizeof(world::Step) == 48 &&
                  sizeof(world::Ramp) == 64 && sizeof(world::Trough) == 48,
              "store the new terrain field in recordings");
static_assert(sizeof(world::ObstacleDefinition) == 176,
              "does the new ObstacleDefinition field show in videos? Then store it in Obstacle");
static_assert(sizeof(world::CeilingDefinition) == 48,
              "does the new CeilingDefinition field show in videos? Then store it in Ceiling");

Scene fullScene() {
  Scene s;
  s.scenario = "corridor \xc3\xbc";
  s.scenario_hash = 0xfedcba9876543210ull;
  s.seed = 42;
  s.control_step = 0.1;
  s.control_steps = 12345;
  s.arena = {{-2, -1}, {2, -1}, {2, 1}, {-2, 1}};
  s.wall_height = 0.25f;
  s.wall_thickness = 0.03f;
  s.floor_colour = {0.9f, 0.8f, 0.7f};
  s.zones = {{"nest", {{1, -1}, {2, -1}, {2, 1}, {1, 1}}, {0.2f, 0.3f, 0.4f}},
             {"source", {{-2, -1}, {-1.5f, -1}, {-1.5f, 1}}, {0.8f, 0.7f, 0.1f}}};
  s.lights = {{{2.5f, 0, 0.5f}, 3}, {{-1, 0.25f, 1}, 0.5f}};
  s.meshes = {{{{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}, {0, 0, 0.1f}}, {0, 1, 2, 0, 1, 3, 1, 2, 3}}};
  VisualPart body{VisualPart::Kind::cylinder,     {0.12f, 0.12f, 0.05f}, 0,    {0, 0, 0.03f},
                  Eigen::Quaternionf::Identity(), {0.3f, 0.3f, 0.9f, 1}, false};
  VisualPart ring{VisualPart::Kind::box,
                  {0.1f, 0.1f, 0.01f},
                  0,
                  {0, 0, 0.06f},
                  Eigen::Quaternionf(0.9f, 0.1f, 0.3f, 0.2f),
                  {1, 1, 1, 0.5f},
                  true};
  VisualPart gripper{VisualPart::Kind::mesh,
                     {1, 1, 1},
                     0,
                     {0.05f, 0, 0.02f},
                     Eigen::Quaternionf(0.5f, 0.5f, 0.5f, 0.5f),
                     {0.1f, 0.1f, 0.1f, 1},
                     false};
  VisualPart dome{VisualPart::Kind::sphere,       {0.1f, 0.1f, 0.1f},    0,    {0, 0, 0.1f},
                  Eigen::Quaternionf::Identity(), {0.5f, 0.5f, 0.5f, 1}, false};
  s.kinds = {{"sbot", {body, ring, gripper}, 0.06f, 0.1f, {}}, {"footbot", {dome}, 0.058f, 0.15f, {}}};
  s.robots = {{0, "harvesters"}, {0, "harvesters"}, {1, "storers"}, {1, ""}};

  Camera top;
  top.name = "top";
  top.margin = 0.1;
  Camera side;
  side.name = "side";
  side.kind = Camera::Kind::perspective;
  side.position = {1, -3, 2.5};
  side.target = {0.5, 0, 0};
  side.fov = 35;
  Camera chase;
  chase.name = "chase";
  chase.kind = Camera::Kind::follow;
  chase.robot = 2;
  chase.distance = 0.7;
  chase.height = 0.4;
  Camera orbit;
  orbit.name = "orbit";
  orbit.kind = Camera::Kind::orbit;
  orbit.target = {0, 0.1, 0};
  orbit.period = 90;
  orbit.azimuth = 30;
  orbit.fit_arena = true;
  s.cameras = {top, side, chase, orbit};
  s.overlay = {{"", Counter::Value::each_subtask, ""},
               {"harvesters", Counter::Value::subtask, "harvest"},
               {"prey delivered", Counter::Value::delivered, ""},
               {"carrying", Counter::Value::carrying, ""},
               {"robots", Counter::Value::robots, ""}};
  return s;
}

// fullScene() on uneven ground, with a box and a drum lying on it, under a
// ceiling that holds magnets in two patches (one wound clockwise).
Scene terrainScene() {
  Scene s = fullScene();
  world::HeightField field;
  field.origin = {-1.5, -0.5};
  field.spacing = 0.05;
  field.columns = 4;
  field.rows = 3;
  field.heights = {0, 0.01f, 0.02f, 0.015f, 0.005f, 0.03f, 0.04f, 0.02f, 0, 0, 0.01f, 0.001f};
  s.terrain.height_fields = {field};
  s.terrain.steps = {{{{0.5, 0.2}, {0.9, 0.6}}, 0.03}, {{{-0.5, -0.9}, {-0.2, -0.6}}, 0.015}};
  s.terrain.ramps = {{{{0, -0.5}, {0.4, 0}}, false, 0.03, 0}};
  s.terrain.troughs = {{{{1.2, 0.3}, {1.5, 0.8}}, 0.04}};
  s.obstacles = {{"crate", false, {0.1f, 0.2f, 0.15f}, {0.6f, 0.4f, 0.2f}},
                 {"drum \xc3\xbc", true, {0.08f, 0.08f, 0.12f}, {0.6f, 0.6f, 0.6f}}};
  s.ceiling = Ceiling{2.7182817f,
                      {{{-1.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-1.5f, 0.5f}},
                       {{1, 0.2f}, {1.8f, 0.9f}, {1.8f, 0.2f}}}};
  return s;
}

// `s` with a kind of articulated robot, two of them: a body, and a nose and
// two hands the world moves, each with a part on it.
Scene articulated(Scene s) {
  VisualPart base{VisualPart::Kind::cylinder,     {0.28f, 0.28f, 0.16f}, 0,    {0, 0, 0.08f},
                  Eigen::Quaternionf::Identity(), {0.75f, 0.75f, 0.78f, 1}, false};
  VisualPart bar = base, hand = base, claw = base;
  bar.kind = hand.kind = claw.kind = VisualPart::Kind::box;
  bar.size = {0.03f, 0.23f, 0.03f};
  bar.position = {0.015f, 0, 0};
  bar.link = 0;
  hand.size = {0.06f, 0.06f, 0.06f};
  hand.position = {0, 0, 0};
  hand.rgba = {0.85f, 0.45f, 0.1f, 1};
  hand.link = 1;
  claw.size = {0.03f, 0.05f, 0.008f};
  claw.position = {0.045f, 0, -0.022f};
  claw.link = 2;
  s.kinds.push_back({"handbot", {base, bar, hand, claw}, 0.14f, 0.36f, {"nose", "left_hand", "right_hand"}});
  const auto kind = static_cast<std::uint32_t>(s.kinds.size() - 1);
  s.robots.insert(s.robots.end(), 2, RobotInfo{kind, "handbots"});
  return s;
}

// Gives every robot of `frames` a pose per moving link of its kind: each
// link ahead of the robot, reaching out and back and turning about the
// robot's forward axis over the frames.
void moveLinks(std::vector<Frame>& frames, const Scene& scene) {
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (std::size_t i = 0; i < scene.robots.size(); ++i) {
      RobotState& robot = frames[f].robots[i];
      robot.moving_links.clear();
      const double t = 0.05 * static_cast<double>(f + i);
      const Eigen::Vector3d at = robot.position().cast<double>();
      const Eigen::Quaterniond facing = robot.orientation().cast<double>();
      for (std::size_t k = 0; k < scene.kinds[scene.robots[i].kind].moving_links.size(); ++k) {
        const double side = static_cast<double>(k) - 1;
        const Eigen::Vector3d ahead(0.2 + 0.075 * (1 - std::cos(t)), 0.1 * side, 0.27);
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(std::sin(t) + side, Eigen::Vector3d::UnitX()));
        robot.moving_links.push_back(quantise(at + facing * ahead, facing * turn));
      }
    }
}

// Scene has no operator==: every field, except the cameras' `where`.
void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.scenario_hash, b.scenario_hash);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.control_step, b.control_step);
  EXPECT_EQ(a.control_steps, b.control_steps);
  EXPECT_EQ(a.arena, b.arena);
  EXPECT_EQ(a.wall_height, b.wall_height);
  EXPECT_EQ(a.wall_thickness, b.wall_thickness);
  EXPECT_EQ(a.floor_colour, b.floor_colour);
  ASSERT_EQ(a.zones.size(), b.zones.size());
  for (std::size_t i = 0; i < a.zones.size(); ++i) {
    EXPECT_EQ(a.zones[i].name, b.zones[i].name);
    EXPECT_EQ(a.zones[i].outline, b.zones[i].outline);
    EXPECT_EQ(a.zones[i].colour, b.zones[i].colour);
  }
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (std::size_t i = 0; i < a.lights.size(); ++i) {
    EXPECT_EQ(a.lights[i].position, b.lights[i].position);
    EXPECT_EQ(a.lights[i].intensity, b.lights[i].intensity);
  }
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t i = 0; i < a.meshes.size(); ++i) {
    EXPECT_EQ(a.meshes[i].vertices, b.meshes[i].vertices);
    EXPECT_EQ(a.meshes[i].indices, b.meshes[i].indices);
  }
  ASSERT_EQ(a.kinds.size(), b.kinds.size());
  for (std::size_t k = 0; k < a.kinds.size(); ++k) {
    EXPECT_EQ(a.kinds[k].name, b.kinds[k].name);
    EXPECT_EQ(a.kinds[k].radius, b.kinds[k].radius);
    EXPECT_EQ(a.kinds[k].height, b.kinds[k].height);
    EXPECT_EQ(a.kinds[k].moving_links, b.kinds[k].moving_links);
    ASSERT_EQ(a.kinds[k].parts.size(), b.kinds[k].parts.size());
    for (std::size_t p = 0; p < a.kinds[k].parts.size(); ++p) {
      const VisualPart &x = a.kinds[k].parts[p], &y = b.kinds[k].parts[p];
      EXPECT_EQ(x.kind, y.kind);
      EXPECT_EQ(x.size, y.size);
      EXPECT_EQ(x.mesh, y.mesh);
      EXPECT_EQ(x.position, y.position);
      EXPECT_EQ(x.orientation.coeffs(), y.orientation.coeffs());
      EXPECT_EQ(x.rgba, y.rgba);
      EXPECT_EQ(x.shows_leds, y.shows_leds);
      EXPECT_EQ(x.link, y.link);
    }
  }
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].kind, b.robots[i].kind);
    EXPECT_EQ(a.robots[i].group, b.robots[i].group);
  }
  ASSERT_EQ(a.cameras.size(), b.cameras.size());
  for (std::size_t i = 0; i < a.cameras.size(); ++i) {
    const Camera &x = a.cameras[i], &y = b.cameras[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.position, y.position);
    EXPECT_EQ(x.target, y.target);
    EXPECT_EQ(x.fov, y.fov);
    EXPECT_EQ(x.robot, y.robot);
    EXPECT_EQ(x.distance, y.distance);
    EXPECT_EQ(x.height, y.height);
    EXPECT_EQ(x.period, y.period);
    EXPECT_EQ(x.azimuth, y.azimuth);
    EXPECT_EQ(x.fit_arena, y.fit_arena);
    EXPECT_EQ(x.margin, y.margin);
  }
  ASSERT_EQ(a.overlay.size(), b.overlay.size());
  for (std::size_t i = 0; i < a.overlay.size(); ++i) {
    EXPECT_EQ(a.overlay[i].label, b.overlay[i].label);
    EXPECT_EQ(a.overlay[i].value, b.overlay[i].value);
    EXPECT_EQ(a.overlay[i].subtask, b.overlay[i].subtask);
  }
  const auto sameBox = [](const world::Box2& x, const world::Box2& y) {
    return x.min == y.min && x.max == y.max;
  };
  const world::TerrainDefinition &s = a.terrain, &t = b.terrain;
  ASSERT_EQ(s.height_fields.size(), t.height_fields.size());
  for (std::size_t i = 0; i < s.height_fields.size(); ++i) {
    const world::HeightField &x = s.height_fields[i], &y = t.height_fields[i];
    EXPECT_EQ(x.origin, y.origin);
    EXPECT_EQ(x.spacing, y.spacing);
    EXPECT_EQ(x.columns, y.columns);
    EXPECT_EQ(x.rows, y.rows);
    EXPECT_EQ(x.heights, y.heights);
  }
  ASSERT_EQ(s.steps.size(), t.steps.size());
  for (std::size_t i = 0; i < s.steps.size(); ++i) {
    EXPECT_TRUE(sameBox(s.steps[i].area, t.steps[i].area)) << "step " << i;
    EXPECT_EQ(s.steps[i].height, t.steps[i].height);
  }
  ASSERT_EQ(s.ramps.size(), t.ramps.size());
  for (std::size_t i = 0; i < s.ramps.size(); ++i) {
    EXPECT_TRUE(sameBox(s.ramps[i].area, t.ramps[i].area)) << "ramp " << i;
    EXPECT_EQ(s.ramps[i].along_x, t.ramps[i].along_x);
    EXPECT_EQ(s.ramps[i].from, t.ramps[i].from);
    EXPECT_EQ(s.ramps[i].to, t.ramps[i].to);
  }
  ASSERT_EQ(s.troughs.size(), t.troughs.size());
  for (std::size_t i = 0; i < s.troughs.size(); ++i) {
    EXPECT_TRUE(sameBox(s.troughs[i].area, t.troughs[i].area)) << "trough " << i;
    EXPECT_EQ(s.troughs[i].depth, t.troughs[i].depth);
  }
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].name, b.obstacles[i].name);
    EXPECT_EQ(a.obstacles[i].cylinder, b.obstacles[i].cylinder);
    EXPECT_EQ(a.obstacles[i].size, b.obstacles[i].size);
    EXPECT_EQ(a.obstacles[i].colour, b.obstacles[i].colour);
  }
  ASSERT_EQ(a.ceiling.has_value(), b.ceiling.has_value());
  if (a.ceiling) {
    EXPECT_EQ(a.ceiling->height, b.ceiling->height);
    EXPECT_EQ(a.ceiling->ferromagnetic, b.ceiling->ferromagnetic);
  }
}

// Robots wandering a 4 m x 2 m arena: each control step turning up to
// 0.3 rad and moving up to 0.06 m; LEDs, carrying and subtasks change rarely.
// `tilting` adds the small pitch, roll and height changes of dynamic bodies.
// Obstacles: the first is pushed about now and then, tumbling; the rest lie still.
class RandomWalk {
 public:
  RandomWalk(std::size_t robots, std::uint64_t seed, bool tilting = false, std::size_t obstacles = 0)
      : random_(seed), tilting_(tilting), x_(robots), y_(robots), heading_(robots) {
    frame_.robots.resize(robots);
    for (std::size_t i = 0; i < obstacles; ++i)
      frame_.obstacles.push_back(quantise({uniform(-2, 2), uniform(-1, 1), 0.05},
                                          Eigen::Quaterniond(Eigen::AngleAxisd(
                                              uniform(-3, 3), Eigen::Vector3d::UnitZ()))));
    for (std::size_t i = 0; i < robots; ++i) {
      x_[i] = uniform(-2, 2);
      y_[i] = uniform(-1, 1);
      heading_[i] = uniform(-std::numbers::pi, std::numbers::pi);
    }
    update();
  }

  const Frame& frame() const { return frame_; }

  const Frame& next(long steps = 1) {
    frame_.step += steps;
    if (chance(0.05)) frame_.delivered += 1;
    if (frame_.subtasks.size() < 3 && chance(0.01))
      frame_.subtasks.push_back("subtask " + std::to_string(frame_.subtasks.size()));
    for (std::size_t i = 0; i < x_.size(); ++i) {
      heading_[i] += uniform(-0.3, 0.3);
      const double d = uniform(0, 0.06);
      // Robots stop at the walls.
      x_[i] = std::clamp(x_[i] + d * std::cos(heading_[i]), -2.0, 2.0);
      y_[i] = std::clamp(y_[i] + d * std::sin(heading_[i]), -1.0, 1.0);
    }
    if (!frame_.obstacles.empty() && chance(0.2)) {
      BodyPose& pushed = frame_.obstacles.front();
      const Eigen::Vector3d at = pushed.position().cast<double>() +
                                 Eigen::Vector3d(uniform(-0.03, 0.03), uniform(-0.03, 0.03), 0);
      const Eigen::Quaterniond turned =
          pushed.orientation().cast<double>() *
          Eigen::Quaterniond(Eigen::AngleAxisd(uniform(-0.5, 0.5), Eigen::Vector3d(1, 2, 3).normalized()));
      pushed = quantise(at, turned);
    }
    update();
    return frame_;
  }

 private:
  double uniform(double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(random_);
  }
  bool chance(double p) { return uniform(0, 1) < p; }

  void update() {
    for (std::size_t i = 0; i < x_.size(); ++i) {
      const double z = tilting_ ? uniform(0, 0.002) : 0;
      const double pitch = tilting_ ? uniform(-0.02, 0.02) : 0;
      const double roll = tilting_ ? uniform(-0.02, 0.02) : 0;
      const Eigen::Quaterniond q(Eigen::AngleAxisd(heading_[i], Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
      RobotState& s = frame_.robots[i];
      const RobotState pose = quantise({x_[i], y_[i], z}, q);
      s.x = pose.x, s.y = pose.y, s.z = pose.z;
      s.yaw = pose.yaw, s.pitch = pose.pitch, s.roll = pose.roll;
      if (chance(0.002)) s.leds = chance(0.5) ? colours::red : Colour{0, 40, 255};
      if (chance(0.002)) {
        s.carrying = !s.carrying;
        // A typed load names its source zone (any of a few), an untyped one none.
        s.prey_zone = s.carrying && chance(0.5) ? static_cast<std::int16_t>(random_() % 3) : -1;
      }
      if (!frame_.subtasks.empty() && chance(0.003))
        s.subtask = static_cast<std::int16_t>(random_() % (frame_.subtasks.size() + 1)) - 1;
    }
  }

  std::mt19937_64 random_;
  bool tilting_;
  std::vector<double> x_, y_, heading_;
  Frame frame_;
};

std::vector<std::uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& path, std::span<const std::uint8_t> bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

// Stores the checksum of a modified file, so that what follows it is tested.
void seal(std::vector<std::uint8_t>& bytes) {
  const std::uint64_t sum = checksum(std::span(bytes).first(bytes.size() - 16));
  for (int i = 0; i < 8; ++i)
    bytes[bytes.size() - 16 + i] = static_cast<std::uint8_t>(sum >> (8 * i));
}

class RecordingFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarmsim-recording-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Writes `frames` to `name`, returning its path.
  std::string record(const std::string& name, const Scene& scene,
                     const std::vector<Frame>& frames) {
    auto writer = RecordingWriter::create(path(name), scene);
    EXPECT_TRUE(writer) << formatAll(writer.errors());
    for (const Frame& f : frames) {
      const auto added = (*writer)->add(f);
      EXPECT_TRUE(added) << formatAll(added.errors());
    }
    const auto finished = (*writer)->finish();
    EXPECT_TRUE(finished) << formatAll(finished.errors());
    return path(name);
  }

  // A small recording of terrainScene() with articulated robots, for the
  // error cases.
  std::vector<std::uint8_t> smallRecording() {
    const Scene scene = articulated(terrainScene());
    RandomWalk walk(scene.robots.size(), 3, false, scene.obstacles.size());
    std::vector<Frame> frames{walk.frame()};
    for (int i = 0; i < 250; ++i) frames.push_back(walk.next());
    moveLinks(frames, scene);
    return readBytes(record("small.rec", scene, frames));
  }

  // The error opening `bytes` as a file: it must name the file.
  std::string openError(const std::string& name, std::span<const std::uint8_t> bytes) {
    writeBytes(path(name), bytes);
    const auto opened = Recording::open(path(name));
    EXPECT_FALSE(opened) << name;
    if (opened) return "";
    const std::string m = formatAll(opened.errors());
    EXPECT_NE(m.find(path(name)), std::string::npos) << m;
    return m;
  }

  fs::path dir_;
};

std::vector<Frame> walkFrames(std::size_t robots, int count, std::uint64_t seed, bool tilting,
                              std::size_t obstacles = 0) {
  RandomWalk walk(robots, seed, tilting, obstacles);
  std::vector<Frame> frames{walk.frame()};
  for (int i = 1; i < count; ++i) frames.push_back(walk.next(1 + i % 4));
  return frames;
}

std::vector<Frame> readAll(const Recording& recording) {
  std::vector<Frame> frames;
  auto cursor = recording.cursor();
  do {
    EXPECT_EQ(cursor.index(), static_cast<long>(frames.size()));
    frames.push_back(cursor.frame());
  } while (cursor.next());
  return frames;
}

// The last of `frames` at or before `step`, else the first.
const Frame& expectedAt(const std::vector<Frame>& frames, long step) {
  const auto after = std::upper_bound(frames.begin(), frames.end(), step,
                                      [](long s, const Frame& f) { return s < f.step; });
  return after == frames.begin() ? frames.front() : *(after - 1);
}

TEST_F(RecordingFile, RoundTripsTheSceneAndEveryFrameExactly) {
  const Scene scene = fullScene();
  std::vector<Frame> frames = walkFrames(scene.robots.size(), 350, 1, true);
  // Extremes: a jump across the whole position range, angles wrapping, a
  // robot idle for a stretch, delivered going back, names at a keyframe.
  frames[10].robots[0].x = std::numeric_limits<std::int32_t>::min();
  frames[11].robots[0].x = std::numeric_limits<std::int32_t>::max();
  frames[12].robots[1].yaw = 65535;
  frames[13].robots[1].yaw = 0;
  for (int i = 20; i < 40; ++i) frames[i].robots[2] = frames[19].robots[2];
  frames[30].delivered = -7;
  frames[31].delivered = std::numeric_limits<long>::max();
  // Robot 3 leaves over a keyframe and comes back (events).
  for (std::size_t i = kKeyframeInterval - 5; i < kKeyframeInterval + 5; ++i)
    frames[i].robots[3].present = false;
  std::vector<std::string> all_names = frames.back().subtasks;
  all_names.push_back("late");
  for (std::size_t i = kKeyframeInterval; i < frames.size(); ++i) frames[i].subtasks = all_names;
  frames[kKeyframeInterval].robots[3].subtask =
      static_cast<std::int16_t>(frames[kKeyframeInterval].subtasks.size() - 1);

  const auto recording = Recording::open(record("run.rec", scene, frames));
  ASSERT_TRUE(recording) << formatAll(recording.errors());
  EXPECT_FALSE(fs::exists(path("run.rec.partial")));
  expectSameScene(scene, recording->scene());
  EXPECT_EQ(recording->file(), path("run.rec"));
  EXPECT_EQ(recording->frameCount(), static_cast<long>(frames.size()));
  EXPECT_EQ(recording->firstStep(), frames.front().step);
  EXPECT_EQ(recording->lastStep(), frames.back().step);
  EXPECT_TRUE(readAll(*recording) == frames);
}

TEST_F(RecordingFile, RoundTripsTerrainAndObstaclePosesExactly) {
  const Scene scene = terrainScene();
  std::vector<Frame> frames = walkFrames(scene.robots.size(), 250, 7, true, scene.obstacles.size());
  // The drum is knocked over and rolls off across a keyframe; at a jump its
  // position changes by the whole range.
  for (std::size_t i = kKeyframeInterval - 3; i < frames.size(); ++i)
    frames[i].obstacles[1] = quantise({0.01 * static_cast<double>(i), -0.3, 0.04},
                                      Eigen::Quaterniond(Eigen::AngleAxisd(
                                          0.2 * static_cast<double>(i), Eigen::Vector3d::UnitY())));
  frames[20].obstacles[1].y = std::numeric_limits<std::int32_t>::min();
  frames[21].obstacles[1].y = std::numeric_limits<std::int32_t>::max();
  int pushes = 0;
  for (std::size_t i = 1; i < frames.size(); ++i)
    pushes += !(frames[i].obstacles[0] == frames[i - 1].obstacles[0]);
  ASSERT_GT(pushes, 20);

  const auto recording = Recording::open(record("run.rec", scene, frames));
  ASSERT_TRUE(recording) << formatAll(recording.errors());
  expectSameScene(scene, recording->scene());
  EXPECT_TRUE(readAll(*recording) == frames);
  for (const long step : {frames[50].step, frames[kKeyframeInterval + 10].step, frames.back().step})
    EXPECT_TRUE(recording->frameAt(step) == expectedAt(frames, step)) << "step " << step;
}

TEST_F(RecordingFile, RoundTripsTheMovingLinksOfArticulatedRobots) {
  const Scene scene = articulated(fullScene());
  const std::size_t resting = scene.robots.size() - 2, leaving = scene.robots.size() - 1;
  std::vector<Frame> frames = walkFrames(scene.robots.size(), 250, 12, true);
  moveLinks(frames, scene);
  // One robot's links rest for a stretch; the other's jump across the whole
  // range, then it leaves over a keyframe with its links still moving.
  for (int i = 30; i < 60; ++i) frames[i].robots[resting] = frames[29].robots[resting];
  frames[70].robots[leaving].moving_links[2].z = std::numeric_limits<std::int32_t>::min();
  frames[71].robots[leaving].moving_links[2].z = std::numeric_limits<std::int32_t>::max();
  frames[72].robots[leaving].moving_links[0].roll = 65535;
  frames[73].robots[leaving].moving_links[0].roll = 0;
  for (std::size_t i = kKeyframeInterval - 5; i < kKeyframeInterval + 5; ++i)
    frames[i].robots[leaving].present = false;
  int moves = 0;
  for (std::size_t i = 1; i < frames.size(); ++i)
    moves += !(frames[i].robots[resting].moving_links == frames[i - 1].robots[resting].moving_links);
  ASSERT_GT(moves, 150);

  const auto recording = Recording::open(record("run.rec", scene, frames));
  ASSERT_TRUE(recording) << formatAll(recording.errors());
  expectSameScene(scene, recording->scene());
  EXPECT_TRUE(readAll(*recording) == frames);
  for (const long step : {frames[40].step, frames[kKeyframeInterval + 2].step, frames.back().step})
    EXPECT_TRUE(recording->frameAt(step) == expectedAt(frames, step)) << "step " << step;
}

TEST_F(RecordingFile, RoundTripsTheCeilingOrItsAbsence) {
  Scene patches = terrainScene();
  ASSERT_TRUE(patches.ceiling);
  Scene none_holds = patches;  // ferromagnetic: []
  none_holds.ceiling->ferromagnetic.clear();
  Scene no_ceiling = fullScene();
  ASSERT_FALSE(no_ceiling.ceiling);
  for (const Scene* scene : {&patches, &none_holds, &no_ceiling}) {
    const auto frames = walkFrames(scene->robots.size(), 3, 8, false, scene->obstacles.size());
    const auto recording = Recording::open(record("run.rec", *scene, frames));
    ASSERT_TRUE(recording) << formatAll(recording.errors());
    expectSameScene(*scene, recording->scene());
  }
}

TEST_F(RecordingFile, SeeksToTheSameFramesAsReadingInOrder) {
  // Irregular step gaps; 1,000 frames are ten keyframe stretches.
  const std::vector<Frame> frames = walkFrames(5, 1000, 2, false);
  Scene scene = fullScene();
  scene.robots.resize(5, RobotInfo{0, "harvesters"});
  const auto recording = Recording::open(record("run.rec", scene, frames));
  ASSERT_TRUE(recording) << formatAll(recording.errors());
  ASSERT_TRUE(readAll(*recording) == frames);

  const long first = frames.front().step, last = frames.back().step;
  for (long step = first - 3; step <= last + 3; ++step)
    ASSERT_TRUE(recording->frameAt(step) == expectedAt(frames, step)) << "step " << step;

  // One cursor jumping back and forth, across and within keyframe stretches.
  std::mt19937 random(9);
  auto cursor = recording->cursor();
  for (int i = 0; i < 400; ++i) {
    const long step = first - 2 + static_cast<long>(random() % (last - first + 5));
    ASSERT_TRUE(cursor.seek(step) == expectedAt(frames, step)) << "step " << step;
    ASSERT_EQ(cursor.frame().step, frames[cursor.index()].step);
  }
  // Rendering a window: seeking forward a little at a time.
  cursor.seek(frames[350].step);
  for (long step = frames[350].step; step <= last; step += 3)
    ASSERT_TRUE(cursor.seek(step) == expectedAt(frames, step)) << "step " << step;
}

TEST_F(RecordingFile, AnHourOfFortyRobotsTakesAFewMegabytes) {
  // 18,000 control steps of 0.2 s, every one recorded.
  constexpr int kFrames = 18000;
  Scene scene = fullScene();
  scene.robots.assign(40, RobotInfo{0, "harvesters"});
  {
    auto writer = RecordingWriter::create(path("hour.rec"), scene);
    ASSERT_TRUE(writer) << formatAll(writer.errors());
    RandomWalk walk(40, 4);
    ASSERT_TRUE((*writer)->add(walk.frame()));
    for (int i = 1; i < kFrames; ++i) ASSERT_TRUE((*writer)->add(walk.next()));
    ASSERT_TRUE((*writer)->finish());
  }
  const auto size = fs::file_size(path("hour.rec"));
  std::cout << "1 hour, 40 robots: " << size << " bytes, "
            << static_cast<double>(size) / (kFrames * 40.0) << " per robot and frame\n";
  EXPECT_LT(size, 6'000'000u);

  const auto recording = Recording::open(path("hour.rec"));
  ASSERT_TRUE(recording) << formatAll(recording.errors());
  ASSERT_EQ(recording->frameCount(), kFrames);
  RandomWalk again(40, 4);
  auto cursor = recording->cursor();
  ASSERT_TRUE(cursor.frame() == again.frame());
  for (int i = 1; i < kFrames; ++i) {
    ASSERT_TRUE(cursor.next());
    ASSERT_TRUE(cursor.frame() == again.next()) << "frame " << i;
  }
  EXPECT_FALSE(cursor.next());
  EXPECT_TRUE(recording->frameAt(recording->lastStep() - 1) == recording->frameAt(kFrames - 2));
}

TEST_F(RecordingFile, ACutShortFileSaysWhereItEnds) {
  const std::vector<std::uint8_t> bytes = smallRecording();
  const std::size_t size = bytes.size();
  for (const std::size_t cut :
       {std::size_t{1}, std::size_t{7}, std::size_t{8}, std::size_t{15}, std::size_t{16},
        std::size_t{200}, size / 2, size - 25, size - 24, size - 1}) {
    const std::string m = openError("cut.rec", std::span(bytes).first(cut));
    EXPECT_NE(m.find("truncated at byte " + std::to_string(cut)), std::string::npos) << m;
  }
}

TEST_F(RecordingFile, AFlippedByteFailsTheChecksum) {
  const std::vector<std::uint8_t> bytes = smallRecording();
  // In the scene, the frames, the footer and the checksum itself.
  for (const std::size_t at :
       {std::size_t{20}, bytes.size() / 2, bytes.size() - 30, bytes.size() - 12}) {
    std::vector<std::uint8_t> flipped = bytes;
    flipped[at] ^= 0x10;
    const std::string m = openError("flipped.rec", flipped);
    EXPECT_NE(m.find("checksum mismatch"), std::string::npos) << m;
  }
}

TEST_F(RecordingFile, AForeignFileIsNotARecording) {
  const std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n',
                                         0,    0,   0,   13,  'I',  'H',  'D',  'R'};
  EXPECT_NE(openError("image.png", png).find("not a recording"), std::string::npos);
  const std::string text = "name: corridor\nseed: 5\n";
  EXPECT_NE(openError("scenario.yaml",
                      std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()))
                .find("not a recording"),
            std::string::npos);
  EXPECT_NE(openError("empty.rec", {}).find("empty"), std::string::npos);
}

TEST_F(RecordingFile, ANewerVersionIsRefusedByNumber) {
  std::vector<std::uint8_t> bytes = smallRecording();
  bytes[8] = kFormatVersion + 1;
  const std::string m = openError("newer.rec", bytes);
  EXPECT_NE(m.find("unsupported recording version " + std::to_string(kFormatVersion + 1)),
            std::string::npos)
      << m;
}

TEST_F(RecordingFile, AnOlderVersionIsRefusedByNumber) {
  // Version 5 had no prey zones.
  std::vector<std::uint8_t> bytes = smallRecording();
  bytes[8] = 5;
  const std::string m = openError("older.rec", bytes);
  EXPECT_NE(m.find("unsupported recording version 5 (this build reads version 6)"), std::string::npos)
      << m;
}

TEST_F(RecordingFile, ANonFiniteCeilingHeightIsRefused) {
  Scene broken = terrainScene();
  broken.ceiling->height = std::nanf("");
  const auto refused = RecordingWriter::create(path("broken.rec"), broken);
  ASSERT_FALSE(refused);
  const std::string refusal = formatAll(refused.errors());
  EXPECT_NE(refusal.find("cannot record this scene: the ceiling's height is not finite"),
            std::string::npos)
      << refusal;

  // A file whose ceiling height was made NaN, resealed: the reader refuses it.
  std::vector<std::uint8_t> bytes = smallRecording();
  std::uint32_t scene_size = 0;
  for (int i = 0; i < 4; ++i) scene_size |= std::uint32_t{bytes[12 + i]} << (8 * i);
  const auto scene_end = bytes.begin() + 16 + scene_size;
  const auto height = std::bit_cast<std::array<std::uint8_t, 4>>(terrainScene().ceiling->height);
  const auto at = std::search(bytes.begin() + 16, scene_end, height.begin(), height.end());
  ASSERT_NE(at, scene_end);
  ASSERT_EQ(std::search(at + 1, scene_end, height.begin(), height.end()), scene_end);
  const auto nan = std::bit_cast<std::array<std::uint8_t, 4>>(std::numeric_limits<float>::quiet_NaN());
  std::copy(nan.begin(), nan.end(), at);
  seal(bytes);
  const std::string m = openError("nan-ceiling.rec", bytes);
  EXPECT_NE(m.find("corrupt at byte 16: scene: the ceiling's height is not finite"), std::string::npos)
      << m;
}

TEST_F(RecordingFile, AMissingFileIsNamed) {
  const auto opened = Recording::open(path("absent.rec"));
  ASSERT_FALSE(opened);
  EXPECT_NE(formatAll(opened.errors()).find(path("absent.rec")), std::string::npos);
}

TEST_F(RecordingFile, AnUnfinishedRecordingLeavesNothingBehind) {
  {
    auto writer = RecordingWriter::create(path("run.rec"), fullScene());
    ASSERT_TRUE(writer);
    RandomWalk walk(fullScene().robots.size(), 5);
    ASSERT_TRUE((*writer)->add(walk.frame()));
    ASSERT_TRUE((*writer)->add(walk.next()));
    EXPECT_TRUE(fs::exists(path("run.rec.partial")));
    EXPECT_FALSE(fs::exists(path("run.rec")));
  }
  EXPECT_FALSE(fs::exists(path("run.rec.partial")));
  EXPECT_FALSE(fs::exists(path("run.rec")));
}

TEST_F(RecordingFile, AnUnwritablePathIsACleanError) {
  const std::string where = path("no-such-folder/run.rec");
  const auto writer = RecordingWriter::create(where, fullScene());
  ASSERT_FALSE(writer);
  EXPECT_NE(formatAll(writer.errors()).find(where), std::string::npos)
      << formatAll(writer.errors());
}

TEST_F(RecordingFile, TheWriterRefusesWhatCouldNotBeReadBack) {
  Scene broken = fullScene();
  broken.robots[1].kind = 7;
  const auto refused = RecordingWriter::create(path("broken.rec"), broken);
  ASSERT_FALSE(refused);
  EXPECT_NE(formatAll(refused.errors()).find("robot 1"), std::string::npos);

  const auto refusedFor = [&](const Scene& scene, const std::string& what) {
    const auto refused = RecordingWriter::create(path("broken.rec"), scene);
    ASSERT_FALSE(refused) << what;
    EXPECT_NE(formatAll(refused.errors()).find(what), std::string::npos) << formatAll(refused.errors());
  };
  broken = terrainScene();
  broken.terrain.height_fields[0].heights.pop_back();
  refusedFor(broken, "height field 0 has 11 heights for 4 x 3 samples");
  broken = terrainScene();
  broken.terrain.height_fields[0].columns = 1;
  refusedFor(broken, "height field 0 has 1 x 3 samples");
  broken = terrainScene();
  broken.terrain.steps[1].height = std::nan("");
  refusedFor(broken, "step 1");
  broken = terrainScene();
  std::swap(broken.terrain.troughs[0].area.min, broken.terrain.troughs[0].area.max);
  refusedFor(broken, "trough 0");
  broken = terrainScene();
  broken.obstacles[1].size.z() = std::numeric_limits<float>::infinity();
  refusedFor(broken, "obstacle 1");
  broken = terrainScene();
  broken.ceiling->ferromagnetic[1][2].x() = std::nanf("");
  refusedFor(broken, "ceiling patch 1 has a number that is not finite");
  broken = articulated(fullScene());
  broken.kinds.back().parts[3].link = 3;
  refusedFor(broken, "body kind 2 (handbot) part 3 is on moving link 3 of 3");
  broken.kinds.back().parts[3].link = -2;
  refusedFor(broken, "body kind 2 (handbot) part 3 is on moving link -2 of 3");

  {
    // One pose per moving link of the robot's kind in every frame.
    const Scene scene = articulated(fullScene());
    auto links = RecordingWriter::create(path("links.rec"), scene);
    ASSERT_TRUE(links);
    std::vector<Frame> frames{RandomWalk(scene.robots.size(), 6).frame()};
    moveLinks(frames, scene);
    frames[0].robots[4].moving_links.pop_back();
    const auto added = (*links)->add(frames[0]);
    ASSERT_FALSE(added);
    EXPECT_NE(formatAll(added.errors()).find("robot 4 has 2 moving link poses, its body kind 3"),
              std::string::npos)
        << formatAll(added.errors());
  }

  {
    // One pose per obstacle in every frame.
    auto terrain = RecordingWriter::create(path("terrain.rec"), terrainScene());
    ASSERT_TRUE(terrain);
    RandomWalk walk(terrainScene().robots.size(), 6, false, 1);
    const auto added = (*terrain)->add(walk.frame());
    ASSERT_FALSE(added);
    EXPECT_NE(formatAll(added.errors()).find("1 obstacles, the scene has 2"), std::string::npos)
        << formatAll(added.errors());
  }

  auto writer = RecordingWriter::create(path("run.rec"), fullScene());
  ASSERT_TRUE(writer);
  RecordingWriter& w = **writer;
  EXPECT_FALSE(w.finish());  // no frames yet
  RandomWalk walk(fullScene().robots.size(), 6);
  Frame frame = walk.frame();
  frame.subtasks = {"harvest"};
  ASSERT_TRUE(w.add(frame));
  EXPECT_FALSE(w.add(frame));  // the same step again
  Frame later = frame;
  later.step += 1;
  later.robots.pop_back();
  EXPECT_FALSE(w.add(later));
  later = frame;
  later.step += 1;
  later.robots[0].subtask = 1;
  EXPECT_FALSE(w.add(later));
  later.robots[0].subtask = 0;
  later.subtasks = {"store"};
  EXPECT_FALSE(w.add(later));
  later.subtasks = {"harvest", "store"};
  ASSERT_TRUE(w.add(later));
  ASSERT_TRUE(w.finish());
  EXPECT_FALSE(w.add(later));
  const auto recording = Recording::open(path("run.rec"));
  ASSERT_TRUE(recording);
  EXPECT_EQ(recording->frameCount(), 2);
}

TEST_F(RecordingFile, HostileBytesWithAValidChecksumNeverCrash) {
  // Resealed after each change, so that every check behind the checksum is
  // reached: mutated bytes, removed stretches, lengths made huge.
  const std::vector<std::uint8_t> bytes = smallRecording();
  const std::size_t covered = bytes.size() - 16;
  std::mt19937 random(11);
  int opened = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::uint8_t> hostile = bytes;
    switch (trial % 3) {
      case 0:
        for (int i = 0; i < 1 + trial % 4; ++i)
          hostile[12 + random() % (covered - 12)] = static_cast<std::uint8_t>(random());
        break;
      case 1: {
        const std::size_t from = 16 + random() % (covered - 40), length = 1 + random() % 16;
        hostile.erase(hostile.begin() + static_cast<long>(from),
                      hostile.begin() + static_cast<long>(from + length));
        break;
      }
      case 2:
        std::fill_n(hostile.begin() + static_cast<long>(16 + random() % (covered - 24)),
                    1 + trial % 5, std::uint8_t{0xff});
        break;
    }
    seal(hostile);
    const auto recording = Recording::parse(hostile, "hostile.rec");
    if (!recording) {
      EXPECT_NE(formatAll(recording.errors()).find("hostile.rec"), std::string::npos);
      continue;
    }
    ++opened;  // a change the format cannot tell from data: still readable
    const auto frames = readAll(*recording);
    EXPECT_EQ(static_cast<long>(frames.size()), recording->frameCount());
    EXPECT_TRUE(recording->frameAt(recording->lastStep()) == frames.back());
  }
  std::cout << opened << " of 3000 hostile variants still read as recordings\n";
}

}  // namespace
}  // namespace swarmsim::recording
