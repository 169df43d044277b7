// The record descriptions: a field added to one is written, read back and
// checked with no other edit, and errors name where they are.
#include "recording/recording_layout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "recording/recording.h"
#include "recording/recording_archives.h"

namespace swarmsim::recording {
namespace {

// The scene as a later format version might store it: two fields more, each
// one line in its description.
struct ExtendedScene {
  Scene scene;
  float fog = 0;  // m^-1
  std::vector<Light> beacons;
};

constexpr auto kExtended = [](auto& a, auto& e) {
  describeScene(a, e.scene);
  a.field("fog density", e.fog, positive);
  a.list("beacons", "beacon", e.beacons, [](auto& a, auto& beacon) {
    a.field("position", beacon.position);
    a.field("intensity", beacon.intensity);
  });
};

// Reads `bytes` as an ExtendedScene: what the reader finds wrong, or "".
std::string readError(const std::vector<std::uint8_t>& bytes) {
  codec::ByteReader r(bytes, 0, bytes.size());
  ExtendedScene e;
  try {
    codec::read(r, e, kExtended);
  } catch (const codec::Corrupt& c) {
    return c.what;
  }
  return "";
}

std::vector<std::uint8_t> bytesOf(const ExtendedScene& e) {
  std::vector<std::uint8_t> bytes;
  codec::ByteWriter w(bytes);
  codec::write(w, e, kExtended);
  return bytes;
}

ExtendedScene sample() {
  ExtendedScene e;
  e.scene.scenario = "fog";
  e.scene.zones = {{"nest", {{0, 0}, {1, 0}, {1, 1}}, {0.2f, 0.3f, 0.4f}}};
  e.fog = 0.25f;
  e.beacons = {{{1, 2, 3}, 0.5f}, {{-1, 0, 2}, 2}};
  return e;
}

TEST(RecordingLayout, AFieldAddedToADescriptionIsWrittenReadAndChecked) {
  const ExtendedScene e = sample();
  const std::vector<std::uint8_t> bytes = bytesOf(e);
  // The scene's own bytes first, as recordings have them; then the new fields.
  std::vector<std::uint8_t> scene_bytes;
  codec::ByteWriter scene_writer(scene_bytes);
  codec::writeScene(scene_writer, e.scene);
  ASSERT_EQ(bytes.size(), scene_bytes.size() + 4 + 1 + 2 * 16);
  EXPECT_TRUE(std::equal(scene_bytes.begin(), scene_bytes.end(), bytes.begin()));

  ExtendedScene back;
  codec::ByteReader r(bytes, 0, bytes.size());
  codec::read(r, back, kExtended);
  EXPECT_EQ(r.remaining(), 0u);
  EXPECT_EQ(back.scene.scenario, "fog");
  EXPECT_EQ(back.scene.zones[0].outline, e.scene.zones[0].outline);
  EXPECT_EQ(back.fog, 0.25f);
  ASSERT_EQ(back.beacons.size(), 2u);
  EXPECT_EQ(back.beacons[1].position, e.beacons[1].position);
  EXPECT_EQ(back.beacons[1].intensity, 2);

  EXPECT_EQ(codec::problem(e, kExtended), "");
  ExtendedScene broken = e;
  broken.fog = 0;
  EXPECT_EQ(codec::problem(broken, kExtended), "the fog density is not positive");
  broken.fog = std::nanf("");
  EXPECT_EQ(codec::problem(broken, kExtended), "the fog density is not finite");
  broken = e;
  broken.beacons[1].position.y() = std::numeric_limits<float>::infinity();
  EXPECT_EQ(codec::problem(broken, kExtended), "beacon 1's position has a number that is not finite");

  // Cut short in the beacons: the table is refused by its length, before
  // anything is read.
  const std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 2);
  EXPECT_EQ(readError(cut), "2 beacons cannot fit in the bytes left");
}

TEST(RecordingLayout, TheReaderNamesWhatItWasReading) {
  const ExtendedScene e = sample();
  std::vector<std::uint8_t> bytes = bytesOf(e);
  // The first zone's name: its length after the name "fog" (4), three u64
  // and f64 (24), the run length (1), the empty arena (1), walls (8), floor
  // colour (12) and the zone count (1).
  const std::size_t name_at = 4 + 24 + 1 + 1 + 8 + 12 + 1;
  ASSERT_EQ(bytes[name_at], 4);  // "nest"
  bytes[name_at] = 0x7f;
  EXPECT_EQ(readError(bytes), "zone 0's name: a length runs past the end of its section");
  // And once it has the name, with it.
  bytes[name_at] = 4;
  bytes[name_at + 5] = 0x7f;  // the outline's length
  EXPECT_EQ(readError(bytes), "zone 0 (nest)'s outline: 127 entries cannot fit in the bytes left");
}

TEST(RecordingLayout, TheCheckerNamesTheRecordAndTheField) {
  Scene s = sample().scene;
  s.zones.push_back({"source", {{2, 0}, {3, 0}, {3, 1}}, {0.8f, 0.7f, 0.1f}});
  EXPECT_EQ(codec::sceneProblem(s), "");
  s.zones[1].colour[2] = std::nanf("");
  EXPECT_EQ(codec::sceneProblem(s), "zone 1 (source)'s colour has a number that is not finite");
  s.zones[1].colour[2] = 0;
  s.control_step = -0.1;
  EXPECT_EQ(codec::sceneProblem(s), "the control step is not positive");
  s.control_step = 0.1;
  s.overlay = {{"prey", static_cast<scenario::OverlayCounter::Value>(9), ""}};
  EXPECT_EQ(codec::sceneProblem(s), "overlay counter 0 (prey)'s value is unknown: 9");

  // The writer refuses what the checker finds, in the same words.
  const auto refused = RecordingWriter::create(
      (std::filesystem::temp_directory_path() / "never.rec").string(), s);
  ASSERT_FALSE(refused);
  EXPECT_NE(formatAll(refused.errors())
                .find("cannot record this scene: overlay counter 0 (prey)'s value is unknown: 9"),
            std::string::npos)
      << formatAll(refused.errors());
}

TEST(RecordingLayout, TableLengthsAreBoundedByTheirEntriesSmallestEncoding) {
  // A zone takes at least 14 bytes (an empty name and outline, three floats):
  // a length of zones that 13 bytes per zone would hold is refused.
  Scene s;
  s.lights.resize(10);
  std::vector<std::uint8_t> bytes;
  codec::ByteWriter w(bytes);
  codec::writeScene(w, s);
  // The zone count follows the fixed fields and the empty arena.
  const std::size_t zones_at = 1 + 8 + 8 + 8 + 1 + 1 + 4 + 4 + 12;
  ASSERT_EQ(bytes[zones_at], 0);
  const std::size_t left = bytes.size() - zones_at - 1;
  bytes[zones_at] = static_cast<std::uint8_t>(left / 13);
  ASSERT_GT(bytes[zones_at] * 14u, left);
  codec::ByteReader r(bytes, 0, bytes.size());
  try {
    codec::readScene(r);
    FAIL() << "read an impossible table";
  } catch (const codec::Corrupt& c) {
    EXPECT_EQ(c.what, std::to_string(bytes[zones_at]) + " zones cannot fit in the bytes left");
  }
}

}  // namespace
}  // namespace swarmsim::recording
