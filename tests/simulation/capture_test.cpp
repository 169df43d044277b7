// What a video sees of a run: taken from the live simulation.
#include "simulation/capture.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "simulation/simulation_fixture.h"

namespace swarmsim::recording {
namespace {

using simulation::testing::e1;
using simulation::testing::handbotBench;
using simulation::testing::prepareFile;
using simulation::testing::prepareText;

std::unique_ptr<simulation::Simulation> footbots(long steps) {
  // The narrow-nest E1 scenario with the full-size foot-bot: a mesh mirror.
  auto prepared = prepareFile(e1("narrow_nest"), {{"robots", "4"}}, 3, steps);
  auto definition = prepared->definition;
  definition.groups[0].model = SWARMSIM_SOURCE_DIR "/models/urdf/footbot.urdf";
  auto with_footbots = simulation::prepare(std::move(definition));
  EXPECT_TRUE(with_footbots.ok()) << formatAll(with_footbots.errors());
  auto sim = simulation::Simulation::create(*with_footbots);
  EXPECT_TRUE(sim.ok()) << formatAll(sim.errors());
  return std::move(sim.value());
}

TEST(CaptureScene, TakesTheArenaZonesAndWhatTheRobotsLookLike) {
  const auto sim = footbots(1);
  const Scene scene = captureScene(*sim);
  EXPECT_EQ(scene.scenario, "narrow_nest");
  EXPECT_EQ(scene.arena.size(), 6u);
  ASSERT_EQ(scene.zones.size(), 3u);
  EXPECT_FLOAT_EQ(scene.zones[0].colour[0], 0.0f);  // the source's grey level: black
  EXPECT_FLOAT_EQ(scene.zones[1].colour[0], 0.5f);
  ASSERT_EQ(scene.kinds.size(), 1u);
  ASSERT_EQ(scene.robots.size(), 4u);
  const BodyKind& footbot = scene.kinds[0];
  EXPECT_EQ(footbot.name, "footbot");
  EXPECT_FLOAT_EQ(footbot.radius, 0.085f);
  // 4 base visuals, mast and mirror, two wheels.
  EXPECT_EQ(footbot.parts.size(), 8u);
  const auto leds = std::count_if(footbot.parts.begin(), footbot.parts.end(),
                                  [](const VisualPart& p) { return p.shows_leds; });
  EXPECT_EQ(leds, 1);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_GT(scene.meshes[0].indices.size(), 30u);
  // The mirror sits on the mast: 0.147 m body + 0.132 m up the mast.
  const auto mirror = std::find_if(footbot.parts.begin(), footbot.parts.end(),
                                   [](const VisualPart& p) { return p.kind == VisualPart::Kind::mesh; });
  ASSERT_NE(mirror, footbot.parts.end());
  EXPECT_NEAR(mirror->position.z(), 0.279, 1e-6);
  EXPECT_GT(footbot.height, 0.28f);
  // The wheels' cylinders lie along y, on their joints at 0.07 m to the side.
  const auto wheel = std::find_if(footbot.parts.begin(), footbot.parts.end(), [](const VisualPart& p) {
    return p.kind == VisualPart::Kind::cylinder && std::abs(p.position.y()) > 0.06f;
  });
  ASSERT_NE(wheel, footbot.parts.end());
  EXPECT_NEAR(std::abs((wheel->orientation * Eigen::Vector3f::UnitZ()).y()), 1, 1e-5);
}

// One hand-bot holding its arms at `targets`, run for `steps` control steps.
std::unique_ptr<simulation::Simulation> handbot(const std::string& targets, long steps) {
  auto sim = simulation::Simulation::create(prepareText(handbotBench(targets, steps)));
  EXPECT_TRUE(sim.ok()) << formatAll(sim.errors());
  while (!sim.value()->finished()) sim.value()->step();
  return std::move(sim.value());
}

bool coloured(const VisualPart& part, const Rgba& rgba) {
  return (Eigen::Vector4f(part.rgba.data()) - Eigen::Vector4f(rgba.data())).norm() < 1e-6f;
}

const Rgba kHand{0.85f, 0.45f, 0.1f, 1}, kClaw{0.15f, 0.15f, 0.17f, 1};

TEST(CaptureScene, PutsTheHandBotsVisualsOnTheLinksTheWorldMoves) {
  const Scene scene = captureScene(*handbot("{}", 1));
  ASSERT_EQ(scene.kinds.size(), 1u);
  const BodyKind& kind = scene.kinds[0];
  EXPECT_EQ(kind.moving_links, (std::vector<std::string>{"nose", "left_hand", "right_hand"}));
  // Base, ring, LED ring, upper body, launcher and fans on the body; the
  // nose's bar and sleeves on the nose; each hand's cube and claws, and its
  // arm's rod, on the hand.
  std::array<int, 4> on{};  // the body, nose, left hand, right hand
  for (const VisualPart& part : kind.parts) ++on.at(part.link + 1);
  EXPECT_EQ(on, (std::array<int, 4>{7, 3, 4, 4}));
  int claws = 0;
  for (const VisualPart& part : kind.parts) {
    const Eigen::Vector3f at = part.position;
    if (coloured(part, kHand)) {  // centred on the hand's centre
      EXPECT_TRUE(part.link == 1 || part.link == 2);
      EXPECT_LT(at.norm(), 1e-6f);
    } else if (coloured(part, kClaw)) {  // a jaw ahead of the hand, above or below
      ++claws;
      EXPECT_TRUE(part.link == 1 || part.link == 2);
      EXPECT_TRUE(at.isApprox(Eigen::Vector3f(0.045f, 0, std::copysign(0.022f, at.z())), 1e-5f));
    } else if (part.size.isApprox(Eigen::Vector3f(0.16f, 0.02f, 0.02f))) {
      // The arm's rod slides with its hand, reaching back into the sleeve.
      EXPECT_TRUE(part.link == 1 || part.link == 2);
      EXPECT_TRUE(at.isApprox(Eigen::Vector3f(-0.11f, 0, 0), 1e-5f));
    } else if (part.size.isApprox(Eigen::Vector3f(0.03f, 0.23f, 0.03f))) {
      EXPECT_EQ(part.link, 0);  // the bar, just ahead of the nose's axis
      EXPECT_TRUE(at.isApprox(Eigen::Vector3f(0.015f, 0, 0), 1e-5f));
    }
  }
  EXPECT_EQ(claws, 4);
  EXPECT_NEAR(kind.height, 0.36, 1e-6);  // the launcher's top
}

TEST(CaptureFrame, PlacesTheHandBotsNoseAndHandsWhereTheWorldHasThem) {
  // Left hand out to 0.35 m and turned, the nose raising it.
  const auto sim = handbot("{nose: 0.4, left_reach: 0.35, left_hand: 0.8}", 15);
  const world::World& world = sim->world();
  const world::BodyId body = sim->robots()[0].body;
  ASSERT_NEAR(world.part<world::ArmsControl>(body)->state().arms[0].reach, 0.35, 0.005);
  const Scene scene = captureScene(*sim);
  Frame frame;
  captureFrame(*sim, frame);
  const RobotState& state = frame.robots[0];
  ASSERT_EQ(state.moving_links.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const world::LinkPose link = world.movingLink(body, k);
    EXPECT_LT((state.moving_links[k].position().cast<double>() - link.position).norm(), 1e-4) << k;
    EXPECT_LT(state.moving_links[k].orientation().angularDistance(link.orientation.cast<float>()),
              1e-3)
        << k;
  }
  // Where it is in the body's frame: the nose at the upper body's front, the
  // left hand 0.35 m ahead, 0.1 m out from the nose's axis turned by 0.4 rad.
  const auto inBody = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return world.orientation(body).inverse() * (p - world.position(body));
  };
  EXPECT_LT((inBody(world.movingLink(body, 0).position) - Eigen::Vector3d(0.07, 0, 0.27)).norm(), 0.005);
  EXPECT_LT((inBody(world.part<world::ArmsControl>(body)->hand(0).position) -
             Eigen::Vector3d(0.35, 0.1 * std::cos(0.4), 0.27 + 0.1 * std::sin(0.4)))
                .norm(),
            0.006);
  // Drawn with the frame's pose of their link, the left hand's cube and
  // claws sit on the hand the physics moves.
  const Eigen::Vector3d hand = world.part<world::ArmsControl>(body)->hand(0).position;
  const Eigen::Quaterniond turned = world.part<world::ArmsControl>(body)->hand(0).orientation;
  const BodyPose& left = state.moving_links[1];
  int drawn = 0;
  for (const VisualPart& part : scene.kinds[0].parts) {
    if (part.link != 1 || !(coloured(part, kHand) || coloured(part, kClaw))) continue;
    ++drawn;
    const Eigen::Vector3d at = (left.position() + left.orientation() * part.position).cast<double>();
    EXPECT_LT((at - (hand + turned * part.position.cast<double>())).norm(), 3e-4);
  }
  EXPECT_EQ(drawn, 3);
}

TEST(CaptureFrame, FollowsTheRobotsAndKeepsSubtaskIndicesStable) {
  auto sim = footbots(200);
  Frame frame;
  captureFrame(*sim, frame);
  EXPECT_EQ(frame.step, 0);
  EXPECT_TRUE(frame.subtasks.empty());  // no controller has reported yet
  const auto start = frame.robots;
  std::vector<std::string> names_before;
  while (!sim->finished()) {
    sim->step();
    names_before = frame.subtasks;
    captureFrame(*sim, frame);
    // Names only grow, so an index once given keeps its meaning.
    ASSERT_GE(frame.subtasks.size(), names_before.size());
    EXPECT_TRUE(std::equal(names_before.begin(), names_before.end(), frame.subtasks.begin()));
  }
  EXPECT_EQ(frame.step, 200);
  ASSERT_FALSE(frame.subtasks.empty());
  EXPECT_EQ(frame.subtasks[0], "harvest");
  for (std::size_t i = 0; i < frame.robots.size(); ++i) {
    const auto& r = frame.robots[i];
    EXPECT_NE(r.position(), start[i].position()) << i;
    EXPECT_NEAR(r.position().x(), sim->world().position(static_cast<world::BodyId>(i)).x(), 1e-4);
    EXPECT_EQ(r.leds, sim->signals()[i].leds);
    EXPECT_EQ(r.subtask, 0);  // everyone starts as a harvester
  }
}

TEST(Capture, TakesTheTerrainOnceAndEveryObstaclesPoseEachStep) {
  auto prepared = prepareFile(e1("narrow_nest"), {{"robots", "2"}}, 3, 10);
  auto definition = prepared->definition;
  auto& world = definition.world;
  world.terrain.troughs.push_back({{{3.3, 1.0}, {3.5, 1.2}}, 0.04});
  world.terrain.steps.push_back({{{3.6, 0.5}, {3.8, 0.7}}, 0.02});
  world::ObstacleDefinition crate;
  crate.name = "crate";
  crate.size = {0.1, 0.2, 0.15};
  crate.position = {3.4, 0.5};
  crate.yaw = 0.3;
  crate.colour = world::Vec3(0.5, 0.25, 0);
  world::ObstacleDefinition drum;
  drum.name = "drum";
  drum.cylinder = true;
  drum.size = {0.08, 0.08, 0.12};
  drum.position = {3.0, 1.3};
  world.obstacles = {crate, drum};
  auto with_obstacles = simulation::prepare(std::move(definition));
  ASSERT_TRUE(with_obstacles.ok()) << formatAll(with_obstacles.errors());
  auto created = simulation::Simulation::create(*with_obstacles);
  ASSERT_TRUE(created.ok()) << formatAll(created.errors());
  auto& sim = *created.value();

  const Scene scene = captureScene(sim);
  ASSERT_EQ(scene.terrain.troughs.size(), 1u);
  EXPECT_EQ(scene.terrain.troughs[0].depth, 0.04);
  ASSERT_EQ(scene.terrain.steps.size(), 1u);
  EXPECT_EQ(scene.terrain.steps[0].area.max, world::Vec2(3.8, 0.7));
  ASSERT_EQ(scene.obstacles.size(), 2u);
  EXPECT_EQ(scene.obstacles[0].name, "crate");
  EXPECT_FALSE(scene.obstacles[0].cylinder);
  EXPECT_EQ(scene.obstacles[0].size, Eigen::Vector3f(0.1f, 0.2f, 0.15f));
  EXPECT_EQ(scene.obstacles[0].colour, (Rgb{0.5f, 0.25f, 0}));
  EXPECT_TRUE(scene.obstacles[1].cylinder);
  EXPECT_EQ(scene.obstacles[1].colour, Obstacle{}.colour);  // none given: grey

  Frame frame;
  for (int step = 0; step < 3; ++step) {
    captureFrame(sim, frame);
    ASSERT_EQ(frame.obstacles.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      const auto at = sim.world().obstaclePosition(i);
      EXPECT_NEAR(frame.obstacles[i].position().x(), at.x(), 1e-4);
      EXPECT_NEAR(frame.obstacles[i].position().y(), at.y(), 1e-4);
      EXPECT_NEAR(frame.obstacles[i].position().z(), at.z(), 1e-4);
      EXPECT_LT(frame.obstacles[i].orientation().angularDistance(
                    sim.world().obstacleOrientation(i).cast<float>()),
                1e-3);
    }
    sim.step();
  }
  // Resting on the floor, the crate turned as placed.
  EXPECT_NEAR(frame.obstacles[0].position().z(), 0.075, 0.01);
  EXPECT_NEAR(frame.obstacles[0].yaw * (2 * M_PI / 65536), 0.3, 0.01);
  EXPECT_NEAR(frame.obstacles[1].position().z(), 0.06, 0.01);
}

TEST(CaptureScene, TakesTheCeilingWhereItIsFerromagnetic) {
  auto prepared = prepareFile(e1("narrow_nest"), {{"robots", "2"}}, 3, 10);
  const auto capture = [&](const world::CeilingDefinition& ceiling) {
    auto definition = prepared->definition;
    definition.world.ceiling = ceiling;
    auto with_ceiling = simulation::prepare(std::move(definition));
    EXPECT_TRUE(with_ceiling.ok()) << formatAll(with_ceiling.errors());
    auto sim = simulation::Simulation::create(*with_ceiling);
    EXPECT_TRUE(sim.ok()) << formatAll(sim.errors());
    return captureScene(*sim.value());
  };
  EXPECT_FALSE(capture({}).ceiling);

  world::CeilingDefinition ceiling;
  ceiling.present = true;
  ceiling.height = 2.5;
  const Scene all = capture(ceiling);
  ASSERT_TRUE(all.ceiling);
  EXPECT_EQ(all.ceiling->height, 2.5f);
  ASSERT_EQ(all.ceiling->ferromagnetic.size(), 1u);
  EXPECT_EQ(all.ceiling->ferromagnetic[0], all.arena);  // all of it holds

  ceiling.all_ferromagnetic = false;
  ceiling.ferromagnetic = {world::Polygon::rectangle({0.5, 0.2}, {1.5, 1.0})};
  const Scene patch = capture(ceiling);
  ASSERT_TRUE(patch.ceiling);
  ASSERT_EQ(patch.ceiling->ferromagnetic.size(), 1u);
  const auto& corners = patch.ceiling->ferromagnetic[0];
  ASSERT_EQ(corners.size(), 4u);
  EXPECT_NE(std::find(corners.begin(), corners.end(), Eigen::Vector2f(1.5f, 1.0f)), corners.end());

  ceiling.ferromagnetic.clear();  // ferromagnetic: []
  const Scene none = capture(ceiling);
  ASSERT_TRUE(none.ceiling);
  EXPECT_TRUE(none.ceiling->ferromagnetic.empty());
}

}  // namespace
}  // namespace swarmsim::recording
