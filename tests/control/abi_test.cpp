// The plugin ABI as a contract (docs/sdk.md, "Compatibility"): the layout
// of every struct a plugin and swarmsim exchange, against the layout this
// minor version published (tests/control/abi_MAJOR.MINOR.txt). A struct
// that swarmsim builds and a plugin only reads through a reference may gain
// members at its end in a patch release ("grows"); every other is frozen.
// SWARMSIM_WRITE_ABI=FILE writes the current layout to FILE, for a new
// minor version's file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "control/controller.h"
#include "control/observer.h"
#include "control/plugin.h"
#include "control/readings.h"
#include "swarmsim/version.h"

namespace swarmsim {
namespace {

struct Layout {
  std::string name;
  bool grows;
  std::size_t size;
  std::vector<std::string> members;  // "name offset size"
};

template <class S>
Layout layoutOf(const std::string& name, bool grows) {
  Layout layout{name, grows, sizeof(S), {}};
  const S s{};
  forEachField<S>([&](const auto& f) {
    const auto* base = reinterpret_cast<const char*>(&s);
    const auto* member = reinterpret_cast<const char*>(&(s.*f.member));
    layout.members.push_back(std::string(f.name) + " " + std::to_string(member - base) + " " +
                             std::to_string(sizeof(s.*f.member)));
  });
  return layout;
}

// The stamp has no field list: it is read before anything else is known.
Layout stampLayout() {
  const PluginStamp s{};
  const auto* base = reinterpret_cast<const char*>(&s);
  const auto at = [&](const char* name, const auto& member) {
    return std::string(name) + " " + std::to_string(reinterpret_cast<const char*>(&member) - base) + " " +
           std::to_string(sizeof member);
  };
  return {"PluginStamp", true, sizeof s,
          {at("magic", s.magic), at("stamp_version", s.stamp_version), at("major", s.major),
           at("minor", s.minor), at("patch", s.patch), at("readings_size", s.readings_size),
           at("commands_size", s.commands_size), at("standard_library", s.standard_library),
           at("cxx11_abi", s.cxx11_abi), at("checked_containers", s.checked_containers),
           at("compiler", s.compiler)}};
}

std::vector<Layout> currentLayouts() {
  return {
      // Built by swarmsim, read by the plugin through a reference: they may grow.
      layoutOf<Readings>("Readings", true),
      layoutOf<Commands>("Commands", true),
      layoutOf<ControllerContext>("ControllerContext", true),
      layoutOf<RunView>("RunView", true),
      layoutOf<ObserverContext>("ObserverContext", true),
      layoutOf<Surroundings>("Surroundings", true),
      stampLayout(),
      // Elements of lists, members of other structs, returned values: frozen.
      layoutOf<ProximityReading>("ProximityReading", false),
      layoutOf<LightReading>("LightReading", false),
      layoutOf<GroundReading>("GroundReading", false),
      layoutOf<CameraBlob>("CameraBlob", false),
      layoutOf<RangeAndBearingPacket>("RangeAndBearingPacket", false),
      layoutOf<ImageBlob>("ImageBlob", false),
      layoutOf<ViewBlob>("ViewBlob", false),
      layoutOf<PanTiltReading>("PanTiltReading", false),
      layoutOf<OverheadBlob>("OverheadBlob", false),
      layoutOf<ScanReading>("ScanReading", false),
      layoutOf<GripperReading>("GripperReading", false),
      layoutOf<ForceReading>("ForceReading", false),
      layoutOf<AltimeterReading>("AltimeterReading", false),
      layoutOf<OpticalFlowReading>("OpticalFlowReading", false),
      layoutOf<RopeReading>("RopeReading", false),
      layoutOf<HandReading>("HandReading", false),
      layoutOf<ArmsReading>("ArmsReading", false),
      layoutOf<JointReading>("JointReading", false),  // 0.2.1
      layoutOf<FlightCommand>("FlightCommand", false),
      layoutOf<HandCommand>("HandCommand", false),
      layoutOf<ArmsCommand>("ArmsCommand", false),
      layoutOf<JointCommand>("JointCommand", false),  // 0.2.1
      layoutOf<Colour>("Colour", false),
      layoutOf<ControllerStatus>("ControllerStatus", false),
      layoutOf<RobotView>("RobotView", false),
      layoutOf<ObjectView>("ObjectView", false),
      layoutOf<ZoneView>("ZoneView", false),
      layoutOf<Point2>("Point2", false),
      layoutOf<ObserverMetric>("ObserverMetric", false),
      // What a plugin's own code fills or runs: registrations, parameters,
      // its random stream (inlined into the plugin).
      layoutOf<ParamInfo>("ParamInfo", false),
      layoutOf<ParamEntry>("ParamEntry", false),
      layoutOf<ParamError>("ParamError", false),
      layoutOf<MisfitParam>("MisfitParam", false),
      layoutOf<ControllerRegistry::Type>("ControllerRegistry::Type", false),
      layoutOf<ObserverRegistry::Type>("ObserverRegistry::Type", false),
      {"ControllerRegistry", false, sizeof(ControllerRegistry), {}},
      {"PluginRegistry", false, sizeof(PluginRegistry), {}},
      {"RandomStream", false, sizeof(RandomStream), {}},
  };
}

std::string text(const std::vector<Layout>& layouts) {
  std::ostringstream out;
  out << "# The plugin ABI of swarmsim " << kVersionMajor << "." << kVersionMinor
      << " (docs/sdk.md, \"Compatibility\"): each struct's size, then each member's offset and size.\n"
      << "# A struct that \"grows\" may gain members at its end in " << kVersionMajor << "."
      << kVersionMinor << ".x; a \"frozen\" one may not change.\n";
  for (const Layout& l : layouts) {
    out << l.name << " " << (l.grows ? "grows" : "frozen") << " " << l.size << "\n";
    for (const auto& m : l.members) out << "  " << m << "\n";
  }
  return out.str();
}

std::vector<Layout> parse(const std::string& published) {
  std::vector<Layout> layouts;
  std::istringstream in(published);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("  ", 0) == 0) {
      layouts.back().members.push_back(line.substr(2));
      continue;
    }
    std::istringstream fields(line);
    Layout l;
    std::string kind;
    fields >> l.name >> kind >> l.size;
    l.grows = kind == "grows";
    layouts.push_back(l);
  }
  return layouts;
}

const std::string kPublished = std::string(SWARMSIM_SOURCE_DIR "/tests/control/abi_") +
                               std::to_string(kVersionMajor) + "." + std::to_string(kVersionMinor) + ".txt";

TEST(Abi, TheLayoutsAreThoseThisMinorVersionPublished) {
  const auto current = currentLayouts();
  if (const char* file = std::getenv("SWARMSIM_WRITE_ABI")) std::ofstream(file) << text(current);
  std::ifstream in(kPublished);
  ASSERT_TRUE(in) << kPublished << " is missing: a new minor version publishes its layout; write it with "
                  << "SWARMSIM_WRITE_ABI=" << kPublished << " build/tests/control_tests";
  std::stringstream published_text;
  published_text << in.rdbuf();
  const std::string advice =
      ": a plugin built against " + std::to_string(kVersionMajor) + "." + std::to_string(kVersionMinor) +
      ".0 would misread it. Add members at the end of a growing struct only, or raise the minor version "
      "(CMakeLists.txt) and publish its layout (docs/sdk.md, \"Compatibility\")";
  for (const Layout& was : parse(published_text.str())) {
    const auto now = std::find_if(current.begin(), current.end(), [&](const Layout& l) { return l.name == was.name; });
    ASSERT_NE(now, current.end()) << was.name << " is gone" << advice;
    if (!was.grows) {
      EXPECT_EQ(now->size, was.size) << was.name << " changed size" << advice;
      EXPECT_EQ(now->members, was.members) << was.name << " changed" << advice;
      continue;
    }
    EXPECT_GE(now->size, was.size) << was.name << " shrank" << advice;
    ASSERT_GE(now->members.size(), was.members.size()) << was.name << " lost members" << advice;
    for (std::size_t k = 0; k < was.members.size(); ++k)
      EXPECT_EQ(now->members[k], was.members[k]) << was.name << " changed before its end" << advice;
  }
}

// The field lists name each member once, in order (their count is checked
// at compile time): offsets that only grow.
TEST(Abi, EveryFieldListNamesTheMembersInOrder) {
  for (const Layout& layout : currentLayouts()) {
    long last = -1;
    for (const auto& member : layout.members) {
      std::istringstream fields(member);
      std::string name;
      long offset = 0;
      fields >> name >> offset;
      EXPECT_GT(offset, last) << layout.name << "." << name << " is not after the member before it";
      last = offset;
    }
  }
}

TEST(Abi, APluginsStampIsThisBuildsVersionAndLayouts) {
  constexpr PluginStamp stamp = thisBuildsStamp();
  EXPECT_EQ(stamp.magic, kPluginMagic);
  EXPECT_EQ(stamp.major, kVersionMajor);
  EXPECT_EQ(stamp.minor, kVersionMinor);
  EXPECT_EQ(stamp.readings_size, sizeof(Readings));
  EXPECT_EQ(stamp.standard_library, StandardLibrary::libstdcxx);
  EXPECT_EQ(stamp.cxx11_abi, 1u);
}

}  // namespace
}  // namespace swarmsim
