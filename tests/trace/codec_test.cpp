// Readings and commands as JSON: every field written, read back to the
// same bits, and each bad value located by its key path.
#include "trace/codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swarmsim::trace {
namespace {

// A store with every reading set, to values that need all 17 digits.
ReadingStore everyReading() {
  ReadingStore s;
  const double third = 1.0 / 3, inf = std::numeric_limits<double>::infinity();
  s.proximity = {{0, 0.1}, {third, -0.0}};
  s.light = {{1.5, 2 * third}};
  s.ground = {{0.25}, {1e-300}};
  s.camera = {{colours::orange, -third, 0.7}};
  s.range_and_bearing = {{1.25, 0.5, -0.125, Message{1, 2, 3, 250, 255, 0, 16, 17, 0, 9}}};
  s.ground_proximity = {{0.5, 1}};
  s.gripper = GripperReading{third, true, false, true};
  s.forces = ForceReading{1, -2, third, 4, 5};
  s.gripped_by = 2;
  s.carrying_prey = true;
  s.altimeter = AltimeterReading{1.2, 101325.5};
  s.optical_flow = OpticalFlowReading{0.1, 0.2, 0.3, 0.4, 0.5, -3};
  s.battery = 0.75;
  s.attached = false;
  s.rope = RopeReading{true, false, 2.5, 30};
  ArmsReading arms;
  arms.nose = 0.1;
  arms.hands[1] = {0.2, 0.3, 0.4, 0.5, true, true, false, true};
  s.arms = arms;
  s.downward_camera = {{SeenKind::shelf, colours::cyan, 0.1, -0.2, std::numeric_limits<double>::quiet_NaN(), 2}};
  s.camera_pan_tilt = PanTiltReading{0.3, -0.4};
  s.upward_camera = {{colours::off, 1, 2}};
  s.distance_scanner = {{0, inf}, {third, 0.9}};
  s.nose_camera = {{SeenKind::robot, colours::red, 0, 0, 0.1}};
  s.hand_cameras[1] = {{SeenKind::object, colours::blue, -1, 1, 0.5}};
  return s;
}

TEST(Codec, EveryReadingReadsBackAsTheSameBits) {
  ReadingStore store = everyReading();
  const std::string blue = "blue";
  store.prey_type = blue;
  const std::string text = readingsJson(view(store));
  const auto parsed = parseJson(text);
  ASSERT_TRUE(parsed.value) << parsed.error << "\n" << text;
  ReadingStore back;
  std::string prey;
  const auto errors = readReadings(*parsed.value, {"test", 1, 0, "readings"}, back, prey);
  ASSERT_TRUE(errors.empty()) << formatAll(errors);
  EXPECT_EQ(prey, "blue");
  EXPECT_EQ(readingsJson(view(back)), text);
  // Bits, not only text: -0, 1/3, the smallest normal numbers, NaN, infinity.
  EXPECT_TRUE(std::signbit(back.proximity[1].value));
  EXPECT_EQ(back.proximity[1].angle, 1.0 / 3);
  EXPECT_EQ(back.ground[1].value, 1e-300);
  EXPECT_TRUE(std::isnan(back.downward_camera[0].forward));
  EXPECT_TRUE(std::isinf(back.distance_scanner[0].distance));
  EXPECT_EQ(back.range_and_bearing[0].data, store.range_and_bearing[0].data);
  EXPECT_EQ(back.camera[0].colour, colours::orange);
  EXPECT_EQ(back.hand_cameras[1][0].kind, SeenKind::object);
  EXPECT_TRUE(back.hand_cameras[0].empty());
  EXPECT_EQ(*back.gripped_by, 2);
}

TEST(Codec, WhatARobotDoesNotHaveIsLeftOut) {
  ReadingStore store;
  store.ground = {{0.5}};
  EXPECT_EQ(readingsJson(view(store)), "{\"ground\": [{\"value\": 0.5}]}");
  EXPECT_EQ(readingsJson(Readings{}), "{}");
}

TEST(Codec, CommandsAreWrittenWhole) {
  Commands c;
  c.left_wheel_speed = 0.1;
  c.leds = colours::green;
  c.prey = PreyIntent::release;
  c.message[0] = 0xab;
  c.flight.mode = FlightMode::velocity;
  c.arms.hands[0].claw_closed = true;
  const std::string text = commandsJson(c);
  EXPECT_EQ(text.rfind("{\"left_wheel_speed\": 0.10000000000000001, \"right_wheel_speed\": 0, \"leds\": [0, "
                       "255, 0], \"prey\": \"release\", \"send_message\": false, \"message\": "
                       "\"ab000000000000000000\", ",
                       0),
            0u)
      << text;
  EXPECT_NE(text.find("\"flight\": {\"mode\": \"velocity\", "), std::string::npos);
  EXPECT_NE(text.find("\"rope_length\": \"inf\""), std::string::npos);
  EXPECT_NE(text.find("\"hands\": [{\"reach\": 0, \"angle\": 0, \"claw_closed\": true}, "), std::string::npos);
  EXPECT_TRUE(parseJson(text).value) << text;
  c.prey = static_cast<PreyIntent>(7);  // no such value: written as its number
  EXPECT_NE(commandsJson(c).find("\"prey\": 7,"), std::string::npos);
  // The joint_motor's commands only when some joint is driven: a trace of a
  // robot without joints reads as in 0.2.0.
  EXPECT_EQ(commandsJson(c).find("\"joints\""), std::string::npos);
  EXPECT_TRUE(commandsJson(c).ends_with("\"camera_tilt\": 0}")) << commandsJson(c);
  c.joints[1] = {JointMode::position, 0.5};
  const std::string driven = commandsJson(c);
  EXPECT_NE(driven.find(", \"joints\": [{\"mode\": \"off\", \"target\": 0}, {\"mode\": \"position\", "
                        "\"target\": 0.5}, "),
            std::string::npos)
      << driven;
  EXPECT_TRUE(parseJson(driven).value);
  EXPECT_EQ(statusJson({"harvest", true}),
            "{\"subtask\": \"harvest\", \"perceives_obstacle\": true, \"in_partition_manoeuvre\": false, "
            "\"switching_over\": false, \"finished\": \"\"}");
}

// The one error of reading `text`, formatted.
std::string errorOf(const std::string& text) {
  const auto parsed = parseJson(text);
  EXPECT_TRUE(parsed.value) << parsed.error;
  if (!parsed.value) return "";
  ReadingStore store;
  std::string prey;
  const auto errors = readReadings(*parsed.value, {"stdin", 7, 0, "readings"}, store, prey);
  EXPECT_EQ(errors.size(), 1u) << formatAll(errors);
  return errors.empty() ? "" : errors.front().format();
}

TEST(Codec, BadReadingsAreLocatedByLineAndKeyPath) {
  EXPECT_EQ(errorOf(R"({"proximity": [{"angle": 0, "value": 0}, {"angle": 1, "value": "far"}]})"),
            "stdin:7: readings.proximity[1].value: expected a number (or \"inf\", \"-inf\", \"nan\"), got \"far\"");
  EXPECT_EQ(errorOf(R"({"proximity": [{"angle": 0}]})"), "stdin:7: readings.proximity[0].value: missing");
  EXPECT_EQ(errorOf(R"({"sonar": []})").rfind("stdin:7: readings.sonar: unknown key; valid: proximity, light, ", 0),
            0u);
  EXPECT_EQ(errorOf(R"({"gripper": {"turret_angle": 0, "closed": 1, "gripping": false, "broke": false}})"),
            "stdin:7: readings.gripper.closed: expected true or false, got 1");
  EXPECT_EQ(errorOf(R"({"camera": [{"colour": [255, 256, 0], "angle": 0, "distance": 1}]})"),
            "stdin:7: readings.camera[0].colour[1]: expected an integer from 0 to 255, got 256");
  EXPECT_EQ(errorOf(R"({"downward_camera": [{"kind": "dog", "colour": [0, 0, 0], "x": 0, "y": 0, "forward": 0, "left": 0}]})"),
            "stdin:7: readings.downward_camera[0].kind: expected one of robot, object, shelf, got \"dog\"");
  EXPECT_EQ(errorOf(R"({"range_and_bearing": [{"range": 1, "bearing": 0, "elevation": 0, "data": "0102"}]})"),
            "stdin:7: readings.range_and_bearing[0].data: expected a message of 10 bytes as 20 hex digits, got "
            "\"0102\"");
  EXPECT_EQ(errorOf(R"({"hand_cameras": [[]]})"), "stdin:7: readings.hand_cameras: expected a list of 2, got a list");
  EXPECT_EQ(errorOf(R"({"battery": 0.5, "battery": 0.6})"), "stdin:7: readings.battery: given twice");
  EXPECT_EQ(errorOf(R"({"gripped_by": 1.5})"), "stdin:7: readings.gripped_by: expected an integer, got 1.5");
  EXPECT_EQ(errorOf(R"({"gripped_by": -1, "camera": [{"colour": [-1, 0, 0], "angle": 0, "distance": 1}]})"),
            "stdin:7: readings.camera[0].colour[0]: expected an integer from 0 to 255, got -1");
}

}  // namespace
}  // namespace swarmsim::trace
