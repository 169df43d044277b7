// scenarios/robots/handbot_transport.yaml as physical facts: three foot-bots
// grip a hand-bot's ring, lift it off its base, carry it 2 m towards the
// light and put it down. (One foot-bot alone cannot lift it:
// tests/world/climbing_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>

#include "simulation/simulation_fixture.h"

namespace swarmsim::simulation {
namespace {

TEST(HandbotTransport, ThreeFootBotsCarryAHandBotTwoMetres) {
  auto created = Simulation::create(testing::prepareFile(
      SWARMSIM_SOURCE_DIR "/scenarios/robots/handbot_transport.yaml", {}, 1, 225));
  ASSERT_TRUE(created.ok()) << formatAll(created.errors());
  Simulation& run = **created;
  const world::World& w = run.world();
  const world::BodyId hand = run.robots()[0].body;
  const double from = w.position(hand).x();
  double lowest_carried = 1, highest = 0;
  int carrying = 0;
  while (!run.finished()) {
    run.step();
    if (run.robots()[1].status.subtask != "carry") continue;
    ++carrying;
    for (std::size_t k = 1; k < run.robots().size(); ++k)
      EXPECT_TRUE(w.part<world::GripperControl>(run.robots()[k].body)->state().gripping) << k;
    lowest_carried = std::min(lowest_carried, w.position(hand).z());
    highest = std::max(highest, w.position(hand).z());
  }
  EXPECT_GE(carrying, 100);
  EXPECT_GT(lowest_carried, 0.005);  // off its base all the way
  EXPECT_LT(highest, 0.02);
  EXPECT_NEAR(w.position(hand).x() - from, 2.0, 0.2);
  EXPECT_NEAR(w.position(hand).y(), 1.5, 0.15);  // straight towards the light
  EXPECT_LT(w.position(hand).z(), 0.002);       // put down on its base
}

}  // namespace
}  // namespace swarmsim::simulation
