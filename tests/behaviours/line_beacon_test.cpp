// The warehouse's range-and-bearing messages: a hand-bot's line, read by the
// porters round it; an eye-bot's shelf marking.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "behaviours/delivery_line.h"

namespace swarmsim::behaviours {
namespace {

using shelf_beacon::Type;

RangeAndBearingPacket heard(Message message, double range, double elevation = 0) {
  return {range, 0.3, elevation, message};
}

TEST(LineBeacon, APorterTakesTheLineOfTheNearestHandBotItHears) {
  const std::vector<RangeAndBearingPacket> packets{
      heard(line_beacon::encode(Type::red), 1.0), heard(line_beacon::encode(Type::blue), 0.6),
      heard(shelf_beacon::encode(Type::red, shelf_beacon::Stage::marking, 9), 0.3)};
  EXPECT_EQ(line_beacon::nearestLine(packets, 1.2), Type::blue);  // the eye-bot's message is no hand-bot's
  EXPECT_EQ(line_beacon::nearestLine(packets, 0.5), Type::none);
}

TEST(LineBeacon, AHandBotClimbingAboveIsNearByItsHorizontalDistance) {
  // 0.8 m away across the floor, 1 m up its rope: 1.28 m in a straight line.
  const double up = std::atan2(1.0, 0.8);
  const std::vector<RangeAndBearingPacket> packets{
      heard(line_beacon::encode(Type::red), std::hypot(0.8, 1.0), up)};
  EXPECT_EQ(line_beacon::nearestLine(packets, 1.2), Type::red);
  EXPECT_EQ(line_beacon::nearestLine(packets, 0.7), Type::none);
}

TEST(LineBeacon, TheShelfBeaconSaysWhetherItMarksOrClimbsThere) {
  using shelf_beacon::Stage;
  for (const auto stage : {Stage::going, Stage::attaching, Stage::marking}) {
    const auto decoded = shelf_beacon::decode(heard(shelf_beacon::encode(Type::blue, stage, 7), 2.0));
    ASSERT_TRUE(decoded);
    EXPECT_EQ(decoded->type, Type::blue);
    EXPECT_EQ(decoded->rank, 7);
    EXPECT_EQ(decoded->marking, stage == Stage::marking);
    EXPECT_EQ(decoded->at_shelf, stage != Stage::going);
  }
  EXPECT_FALSE(shelf_beacon::decode(heard(line_beacon::encode(Type::blue), 1.0)));
}

}  // namespace
}  // namespace swarmsim::behaviours
