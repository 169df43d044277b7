// swarmsim_bench: robot control steps per second, one thread, sensors,
// controllers, prey handling, physics and metrics all included; world
// building excluded (docs/benchmarks.md).
//   - E1 narrow nest (s-bots), both levels of detail at N = 10, 40 and
//     1,000, dynamic also at 500 (the larger N in the arena scaled to the
//     density of N = 40);
//   - 40 dynamic study foot-bots in a 5 m x 2 m arena: flat floor, a 0.5 m
//     rough strip of bumps across it, a strip of troughs across it, and as 20
//     gripped pairs against the same 40 robots with their grippers open, also
//     with every wheel stopped;
//   - 20 eye-bots flying in a 10 m x 10 m hall; a hand-bot climbing its rope.
// The dynamic cases take turns run by run; `--only TEXT` picks cases.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "behaviours/builtin_controllers.h"
#include "plugins/catalogue.h"
#include "behaviours/flight.h"
#include "behaviours/harvester_storer.h"
#include "bench_options.h"
#include "scenario/scenario_loader.h"
#include "simulation/prepared_scenario.h"
#include "simulation/simulation.h"

namespace {

using namespace swarmsim;
using simulation::PreparedScenario;

using Prepared = std::shared_ptr<const PreparedScenario>;

struct Case {
  std::string arena;  // what the first column says
  const char* level_of_detail;
  long robots;
  long steps;
  double target = 0;  // x real time the case should reach; 0: none
  std::function<Prepared(std::uint64_t seed, long steps)> build;
  // Robots whose centre lies in [strip_from, strip_to] are on the strip.
  double strip_from = 0, strip_to = -1;
  // 0: the case runs on its own. Consecutive cases with the same nonzero
  // value take turns run by run (run r of each, seed r, then run r + 1), so
  // that a shared machine's drifting speed hits them alike and ratios
  // between them are taken within one such round.
  int round = 0;

  std::string name() const {
    return arena + " " + level_of_detail + " " + std::to_string(robots);
  }
};

// What one run measured besides its time.
struct Run {
  double seconds = 0;          // of stepping, on the wall clock
  double cpu_seconds = 0;      // ... in this thread's CPU time
  double on_strip = 0;         // share of robot-steps with the centre over the strip
  double near_strip = 0;       // ... within 0.25 m of it
  long gripping = 0;           // grippers holding a ring after the last step
  double speed = 0;            // m/s, robots' mean speed over the floor
};

void scale(world::Polygon& polygon, double factor) {
  for (auto& p : polygon.points) p *= factor;
}

// Same density at a larger N: every length in the plane grows by `factor`.
void scaleArena(scenario::ScenarioDefinition& d, double factor) {
  scale(d.world.arena.outline, factor);
  for (auto& zone : d.world.zones) scale(zone.area, factor);
  for (auto& light : d.world.lights) light.position.head<2>() *= factor;
  for (auto& group : d.groups) scale(group.placement, factor);
}

// --- Controllers -----------------------------------------------------------

// harvester_storer, then `Grip`: the gripper stays closed (closing on the
// first step, where the bench placed another robot's ring at the jaw, grips
// it); `Still`: the wheels stay stopped (the controller still decides).
template <bool Grip, bool Still>
class BenchHarvesterStorer final : public Controller {
 public:
  BenchHarvesterStorer(const behaviours::HarvesterStorerParams& params,
                       const ControllerContext& context)
      : inner_(params, context) {}
  void step(const Readings& in, Commands& out) override {
    inner_.step(in, out);
    if (Grip) out.gripper_closed = true;
    if (Still) out.left_wheel_speed = out.right_wheel_speed = 0;
  }
  ControllerStatus status() const override { return inner_.status(); }

 private:
  behaviours::HarvesterStorer inner_;
};

// An eye-bot that flies all the time: up to 0.8-1.7 m (by robot id, so
// that neighbours rarely meet), then lawnmower sweeps of the 1.5 m square
// ahead and left of its start, over and over.
class BenchPatrol final : public Controller {
 public:
  struct Params {};
  BenchPatrol(const Params&, const ControllerContext& context)
      : altitude_(0.8 + 0.1 * (context.robot_id % 10)),
        control_step_(context.control_step),
        plan_(sweep()) {}
  void step(const Readings& in, Commands& out) override {
    if (plan_.finished()) plan_ = sweep();
    plan_.step(in, out);
  }
  ControllerStatus status() const override { return {plan_.subtask()}; }

 private:
  behaviours::FlightPlan sweep() const {
    std::vector<std::unique_ptr<behaviours::Manoeuvre>> plan;
    plan.push_back(behaviours::takeOff(altitude_));
    plan.push_back(behaviours::searchRegion({0, 0, 0}, {1.5, 1.5, 0}, altitude_, 0.5));
    return behaviours::FlightPlan(std::move(plan), behaviours::land(0.2), control_step_);
  }
  double altitude_, control_step_;
  behaviours::FlightPlan plan_;
};

// A hand-bot that climbs all the time: rope up, then 1 m up and down its
// rope at the winch's speed, its arms reaching out and in on the way.
class BenchClimber final : public Controller {
 public:
  struct Params {};
  BenchClimber(const Params&, const ControllerContext& context) : step_(context.control_step) {}
  void step(const Readings& in, Commands& out) override {
    out.rope_launched = true;
    if (!in.rope || !in.rope->attached) return;
    if (launch_length_ == 0) launch_length_ = in.rope->length;
    // 24 s a cycle: 10 s up, 2 s there, 10 s down, 2 s on the floor.
    const double t = std::fmod(time_ += step_, 24.0);
    const double lift = t < 10 ? 0.1 * t : t < 12 ? 1.0 : t < 22 ? 1.0 - 0.1 * (t - 12) : 0.0;
    out.rope_length = launch_length_ - lift - 0.01;
    out.arms.nose = 0.5 * std::sin(time_ / 3);
    for (auto& hand : out.arms.hands) hand.reach = 0.275 + 0.075 * std::sin(time_ / 2);
  }
  ControllerStatus status() const override { return {"climbing"}; }

 private:
  double step_, time_ = 0, launch_length_ = 0;
};

// The controller names of the bench's pair cases.
std::string pairController(bool grip, bool still) {
  if (!grip && !still) return "harvester_storer";
  return std::string("bench_") + (grip ? "gripping" : "") + (grip && still ? "_" : "") +
         (still ? "still" : "");
}

// The built-in controllers and the bench's; outlives every run.
plugins::Catalogue& catalogue() {
  static const ControllerRegistry registry = [] {
    using behaviours::HarvesterStorerParams;
    ControllerRegistry r = behaviours::builtinControllers();
    r.add<BenchHarvesterStorer<true, false>, HarvesterStorerParams>(
        pairController(true, false), "harvester_storer, gripper closed (swarmsim_bench)",
        HarvesterStorerParams::schema());
    r.add<BenchHarvesterStorer<false, true>, HarvesterStorerParams>(
        pairController(false, true), "harvester_storer, wheels stopped (swarmsim_bench)",
        HarvesterStorerParams::schema());
    r.add<BenchHarvesterStorer<true, true>, HarvesterStorerParams>(
        pairController(true, true),
        "harvester_storer, gripper closed, wheels stopped (swarmsim_bench)",
        HarvesterStorerParams::schema());
    r.add<BenchClimber, BenchClimber::Params>("bench_climber",
                                              "hand-bot climbing up and down its rope (swarmsim_bench)",
                                              ParamSchema<BenchClimber::Params>());
    r.add<BenchPatrol, BenchPatrol::Params>("bench_patrol",
                                            "eye-bot sweeping a square forever (swarmsim_bench)",
                                            ParamSchema<BenchPatrol::Params>());
    return r;
  }();
  static plugins::Catalogue catalogue(registry);
  // The bench's plugin (tools/bench_plugin.cpp): harvester_storer and an observer.
  [[maybe_unused]] static const bool loaded =
      (bench::orExit(catalogue.load(SWARMSIM_BENCH_PLUGIN, {"swarmsim_bench", 0, 0, "plugin"}, true)), true);
  return catalogue;
}

// --- Scenarios -------------------------------------------------------------

Prepared prepareOrExit(scenario::ScenarioDefinition definition) {
  return bench::orExit(simulation::prepare(std::move(definition), catalogue()));
}

// E1 narrow_nest (or --scenario), its arena scaled by `factor`.
Prepared e1(const std::string& file, const char* level_of_detail, long robots, double factor,
            std::uint64_t seed, long steps) {
  scenario::LoadOptions options;
  options.parameters = {{"robots", std::to_string(robots)}, {"level_of_detail", level_of_detail}};
  options.seed = seed;
  auto definition = bench::orExit(scenario::loadScenario(file, options));
  definition.control_steps = steps;
  scaleArena(definition, factor);
  return prepareOrExit(std::move(definition));
}

// E1 narrow_nest with N kinematic robots, their harvester_storer built in or
// the plugin's, and the run observed by the plugin's pose reader or not.
std::function<Prepared(std::uint64_t, long)> e1Plugin(const std::string& file, long robots,
                                                      bool plugin, bool observed) {
  return [file, robots, plugin, observed](std::uint64_t seed, long steps) {
    scenario::LoadOptions options;
    options.parameters = {{"robots", std::to_string(robots)}, {"level_of_detail", "kinematic"}};
    options.seed = seed;
    options.catalogue = &catalogue();
    auto definition = bench::orExit(scenario::loadScenario(file, options));
    definition.control_steps = steps;
    if (plugin) definition.groups[0].controller.name = "plugin_harvester_storer";
    if (observed) definition.observers.push_back({"bench_pose_reader", "poses", {}, {}, {}});
    return prepareOrExit(std::move(definition));
  };
}

// E6 as shipped, all dynamic: `file` in scenarios/warehouse/, the full one
// (10 eye-bots, 10 hand-bots, 40 foot-bots) or the reduced one (2, 2, 8).
std::function<Prepared(std::uint64_t, long)> warehouse(std::string file) {
  return [file](std::uint64_t seed, long steps) {
    scenario::LoadOptions options;
    options.seed = seed;
    auto definition = bench::orExit(
        scenario::loadScenario(SWARMSIM_SOURCE_DIR "/scenarios/warehouse/" + file, options));
    definition.control_steps = steps;
    return prepareOrExit(std::move(definition));
  };
}

// The rough strip: 0.5 m across the 5 m x 2 m arena, also its exchange zone.
constexpr double kStripFrom = 2.25, kStripTo = 2.75;

// 5 m x 2 m, E1's zones and light along x (source, exchange on the strip,
// nest), the study foot-bots (dynamic) running harvester_storer, placed at
// random from x = 1 to 4 (6 m2: E1's density at N = 40). `terrain` is the
// scenario's terrain list, as a scenario file writes it.
constexpr const char* k5x2 = R"(name: bench_5x2
description: swarmsim_bench, study foot-bots in a 5 m x 2 m arena
parameters:
  robots: 40
  model: footbot_study
sensor_noise: 0.1
physics:
  control_step: 0.2
arena:
  outline: [[0, 0], [5, 0], [5, 2], [0, 2]]
  wall_height: 0.2
  floor_ground: 1.0
zones:
  - {name: source, role: source, ground: 0.0, stripe: [0, 0.25]}
  - {name: exchange, role: exchange, ground: 0.5, stripe: [2.25, 2.75]}
  - {name: nest, role: nest, ground: 0.25, stripe: [4.75, 5]}
lights:
  - {position: [5, 1, 0.3], intensity: 1.0}
robots:
  - group: footbots
    model: ${model}
    count: ${robots}
    placement: {stripe: [1, 4]}
    level_of_detail: dynamic
    controller: {name: harvester_storer}
outputs:
  timeseries_every: 1
  interference_map: true
  interference_cell: 0.01
)";

// docs/scenario.md, "terrain": bumps up to 2 cm, about 12 cm apart, sampled
// every cm (51 x 201 samples) over the strip.
constexpr const char* kBumps =
    "terrain:\n"
    "  - {type: bumps, stripe: [2.25, 2.75], amplitude: 0.02, wavelength: 0.12, spacing: 0.01, "
    "seed: 1}\n";
// Three troughs 7 cm wide and 6 cm deep (as tests/world/rough_terrain_test.cpp),
// over the same strip: single robots that drive in stay there.
constexpr const char* kTroughs =
    "terrain:\n"
    "  - {type: trough, stripe: [2.25, 2.32], depth: 0.06}\n"
    "  - {type: trough, stripe: [2.465, 2.535], depth: 0.06}\n"
    "  - {type: trough, stripe: [2.68, 2.75], depth: 0.06}\n";

// 20 eye-bots in a 10 m x 10 m hall under a 3 m ceiling, each sweeping its
// own square.
constexpr const char* kEyebots = R"(name: bench_eyebots
description: swarmsim_bench, eye-bots flying
sensor_noise: 0.1
physics:
  control_step: 0.2
arena:
  rectangle: [10, 10]
  wall_height: 0.3
ceiling: {height: 3}
robots:
  - group: eyebots
    model: eyebot
    count: 20
    placement: {rectangle: {min: [0.5, 0.5], max: [8, 8]}}
    heading: 0
    level_of_detail: dynamic
    controller: {name: bench_patrol}
outputs:
  timeseries_every: 1
  interference_map: false
)";

// One hand-bot climbing in a 3 m hall under a 2.5 m ceiling, beside a shelf.
constexpr const char* kHandbot = R"(name: bench_handbot
description: swarmsim_bench, a hand-bot climbing
sensor_noise: 0.1
physics:
  control_step: 0.2
arena:
  rectangle: [3, 3]
  wall_height: 0.3
ceiling: {height: 2.5}
shelves:
  - {name: shelf, position: [2.0, 1.5], yaw: 3.14159265, width: 0.6, depth: 0.3, boards: [0.5, 1.0]}
robots:
  - group: handbots
    model: handbot
    count: 1
    placement: {rectangle: {min: [1.0, 1.4], max: [1.1, 1.6]}}
    heading: 0
    level_of_detail: dynamic
    controller: {name: bench_climber}
outputs:
  timeseries_every: 1
  interference_map: false
)";

Prepared benchScenario(const char* text, const char* file, std::uint64_t seed, long steps) {
  scenario::LoadOptions options;
  options.seed = seed;
  options.catalogue = &catalogue();
  auto definition = bench::orExit(scenario::loadScenarioText(text, file, options));
  definition.control_steps = steps;
  return prepareOrExit(std::move(definition));
}

Prepared eyebots(std::uint64_t seed, long steps) {
  return benchScenario(kEyebots, SWARMSIM_SOURCE_DIR "/tools/bench_eyebots.yaml", seed, steps);
}

Prepared handbot(std::uint64_t seed, long steps) {
  return benchScenario(kHandbot, SWARMSIM_SOURCE_DIR "/tools/bench_handbot.yaml", seed, steps);
}

scenario::ScenarioDefinition load5x2(const std::string& terrain, long robots,
                                     std::uint64_t seed, long steps,
                                     const std::string& model = "footbot_study") {
  scenario::LoadOptions options;
  options.parameters = {{"robots", std::to_string(robots)}, {"model", model}};
  options.seed = seed;
  options.catalogue = &catalogue();
  auto definition = bench::orExit(scenario::loadScenarioText(
      std::string(k5x2) + terrain, SWARMSIM_SOURCE_DIR "/tools/bench_5x2.yaml", options));
  definition.control_steps = steps;
  return definition;
}

// The study foot-bot as a generic body of its links and joints (its
// differential_drive's body="links", without the gripper and the ring,
// which are the tuned body's), written once to a temporary file: the
// generic body's cost beside the tuned one's.
const std::string& genericFootBot() {
  static const std::string path = [] {
    std::ifstream in(SWARMSIM_SOURCE_DIR "/models/urdf/footbot_study.urdf");
    std::string text, line;
    while (std::getline(in, line)) {
      if (line.find("\"gripper\"") != std::string::npos || line.find("grippable_ring") != std::string::npos ||
          line.find("\"traction\"") != std::string::npos || line.find("turret_speed") != std::string::npos)
        continue;
      const auto treels = line.find("body=\"treels\"");
      if (treels != std::string::npos) line.replace(treels, 14, "body=\"links\"");
      text += line + "\n";
    }
    const auto file = std::filesystem::temp_directory_path() /
                      ("swarmsim_bench_generic_footbot_" + std::to_string(getpid()) + ".urdf");
    std::ofstream(file) << text;
    return file.string();
  }();
  return path;
}

// Centre distance of a gripped pair of study foot-bots: the jaw (0.071 m
// from the axis) on the other's ring (radius 0.06).
constexpr double kPairSpacing = 0.071 + 0.06;

// 20 pairs in the 5 m x 2 m arena, flat: grippers on a 5 x 4 grid over
// x = 1.3 to 3.7, each facing the robot placed `kPairSpacing` ahead of it.
// Each robot is a group of one placed in a 1 mm square, grippers first; a
// robot's heading is drawn when it is placed, so a first world of grippers
// alone tells where their partners go (the same seed draws the same
// headings). `gripped`: the grippers close on the first step.
Prepared pairs(bool gripped, bool still, std::uint64_t seed, long steps) {
  constexpr int kPairs = 20;
  const auto base = load5x2("", 1, seed, steps);
  auto dot = [](world::Vec2 at) {
    const world::Vec2 half(0.0005, 0.0005);
    return world::Polygon::rectangle(at - half, at + half);
  };
  std::vector<world::Vec2> grippers;
  for (int k = 0; k < kPairs; ++k)
    grippers.emplace_back(1.3 + 0.6 * (k % 5), 0.3 + (1.4 / 3) * (k / 5));
  auto definition = base;
  definition.groups.clear();
  for (int k = 0; k < kPairs; ++k) {
    auto& group = definition.groups.emplace_back(base.groups[0]);
    group.name = "gripper" + std::to_string(k);
    group.count = 1;
    group.placement = dot(grippers[k]);
    group.controller.name = pairController(gripped, still);
  }
  const auto alone = bench::orExit(simulation::Simulation::create(prepareOrExit(definition)));
  std::vector<double> headings;
  for (int k = 0; k < kPairs; ++k) headings.push_back(alone->world().pose(k).yaw);
  for (int k = 0; k < kPairs; ++k) {
    auto& group = definition.groups.emplace_back(base.groups[0]);
    group.name = "held" + std::to_string(k);
    group.count = 1;
    group.controller.name = pairController(false, still);
    group.placement = dot(grippers[k] + kPairSpacing * world::Vec2(std::cos(headings[k]),
                                                                   std::sin(headings[k])));
  }
  auto prepared = prepareOrExit(std::move(definition));
  // Check that the headings came out the same.
  const auto check = bench::orExit(simulation::Simulation::create(prepared));
  for (int k = 0; k < kPairs; ++k)
    if (check->world().pose(k).yaw != headings[k]) {
      std::fprintf(stderr, "swarmsim_bench: pair %d: the gripper's heading changed\n", k);
      std::exit(2);
    }
  return prepared;
}

// --- Timing ----------------------------------------------------------------

double threadSeconds();

Run timeRun(const Case& c, std::uint64_t seed) {
  const auto simulation = bench::orExit(simulation::Simulation::create(c.build(seed, c.steps)));
  const world::World& world = simulation->world();
  const auto robots = static_cast<world::BodyId>(simulation->robots().size());
  Run run;
  long on = 0, near = 0;
  double path = 0;
  std::vector<world::Vec2> last(robots);
  for (world::BodyId id = 0; id < robots; ++id) last[id] = {world.pose(id).x, world.pose(id).y};
  while (!simulation->finished()) {
    const auto start = bench::Clock::now();
    const double cpu_start = threadSeconds();
    simulation->step();
    run.cpu_seconds += threadSeconds() - cpu_start;
    run.seconds += bench::since(start);
    for (world::BodyId id = 0; id < robots; ++id) {
      const world::Vec2 p(world.pose(id).x, world.pose(id).y);
      path += (p - last[id]).norm();
      last[id] = p;
    }
    if (c.strip_to < c.strip_from) continue;
    for (world::BodyId id = 0; id < robots; ++id) {
      const double x = world.pose(id).x;
      on += x >= c.strip_from && x <= c.strip_to;
      near += x >= c.strip_from - 0.25 && x <= c.strip_to + 0.25;
    }
  }
  const double robot_steps = static_cast<double>(robots) * c.steps;
  run.on_strip = on / robot_steps;
  run.near_strip = near / robot_steps;
  run.speed = path / (robots * c.steps * 0.2);
  for (world::BodyId id = 0; id < robots; ++id)
    if (const auto* gripper = world.part<world::GripperControl>(id)) run.gripping += gripper->state().gripping;
  return run;
}

// This thread's CPU time: on a shared machine, the wall clock also counts the
// time other jobs had the core.
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

}  // namespace

int main(int argc, char** argv) {
  plugins::setProcessBuiltins(behaviours::builtinControllers());
  // --only TEXT: the cases whose "arena detail robots" line contains TEXT.
  std::vector<std::string> only;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && !std::strcmp(argv[i], "--only") && i + 1 < argc)
      only.emplace_back(argv[++i]);
    else
      rest.push_back(argv[i]);
  }
  const bench::Options options = bench::parseOptions(
      static_cast<int>(rest.size()), rest.data(), "swarmsim_bench",
      "  --only TEXT      only the cases whose `arena detail robots` contain TEXT\n"
      "                   (repeatable: any of them), e.g. --only 5x2 --only \"dynamic 500\"\n");
  const std::string& file = options.scenario;
  const bool quick = options.quick;
  const int runs = options.runs;
  const long k = quick ? 10 : 1;
  const long k_5x2 = quick ? 20 : 1;  // the 5x2 cases: 25 steps in a smoke test
  auto onE1 = [&file](const char* detail, long robots, double factor) {
    return [&file, detail, robots, factor](std::uint64_t seed, long steps) {
      return e1(file, detail, robots, factor, seed, steps);
    };
  };
  auto on5x2 = [](const char* terrain) {
    return [terrain](std::uint64_t seed, long steps) {
      return prepareOrExit(load5x2(terrain, 40, seed, steps));
    };
  };
  auto generic5x2 = [](std::uint64_t seed, long steps) {
    return prepareOrExit(load5x2("", 40, seed, steps, genericFootBot()));
  };
  auto paired = [](bool gripped, bool still) {
    return [gripped, still](std::uint64_t seed, long steps) {
      return pairs(gripped, still, seed, steps);
    };
  };
  const double to500 = std::sqrt(500.0 / 40);
  const std::vector<Case> cases = {
      // Taking turns: the same controller built in and as a plugin, and observed.
      {"E1 built-in", "kinematic", 40, 18000 / k, 0, e1Plugin(file, 40, false, false), 0, -1, 2},
      {"E1 plugin", "kinematic", 40, 18000 / k, 0, e1Plugin(file, 40, true, false), 0, -1, 2},
      {"E1 observed", "kinematic", 40, 18000 / k, 0, e1Plugin(file, 40, false, true), 0, -1, 2},
      {"E1", "kinematic", 10, 18000 / k, 0, onE1("kinematic", 10, 1)},
      {"E1", "kinematic", 40, 18000 / k, 0, onE1("kinematic", 40, 1)},
      {"E1 x5", "kinematic", 1000, 1000 / k, 0, onE1("kinematic", 1000, 5)},
      {"E1", "dynamic", 10, 1500 / k, 0, onE1("dynamic", 10, 1), 0, -1, 1},
      {"E1", "dynamic", 40, 500 / k, 25, onE1("dynamic", 40, 1), 0, -1, 1},
      {"E1 x3.54", "dynamic", 500, 50 / k, 1.5, onE1("dynamic", 500, to500), 0, -1, 1},
      {"E1 x5", "dynamic", 1000, 20 / k, 0, onE1("dynamic", 1000, 5), 0, -1, 1},
      {"5x2 flat", "dynamic", 40, 500 / k_5x2, 25, on5x2(""), 0, -1, 1},
      // The same robots as their links and joints (issue 25: at most x 1.5).
      {"5x2 flat links", "dynamic", 40, 500 / k_5x2, 0, generic5x2, 0, -1, 1},
      {"5x2 bumps", "dynamic", 40, 500 / k_5x2, 3, on5x2(kBumps), kStripFrom, kStripTo, 1},
      {"5x2 troughs", "dynamic", 40, 500 / k_5x2, 3, on5x2(kTroughs), kStripFrom, kStripTo, 1},
      {"5x2 pairs open", "dynamic", 40, 500 / k_5x2, 0, paired(false, false), 0, -1, 1},
      {"5x2 pairs gripped", "dynamic", 40, 500 / k_5x2, 0, paired(true, false), 0, -1, 1},
      {"5x2 pairs open still", "dynamic", 40, 500 / k_5x2, 0, paired(false, true), 0, -1, 1},
      {"5x2 pairs gripped still", "dynamic", 40, 500 / k_5x2, 0, paired(true, true), 0, -1, 1},
      {"10x10 eye-bots flying", "dynamic", 20, 600 / k_5x2, 20, eyebots},
      {"3x3 hand-bot climbing", "dynamic", 1, 1200 / k_5x2, 5, handbot},
      {"E6 small", "dynamic", 12, 1500 / k_5x2, 10, warehouse("delivery_line_small.yaml")},
      {"E6", "dynamic", 60, 1500 / k_5x2, 1, warehouse("delivery_line.yaml")},
  };
  std::vector<const Case*> chosen;
  for (const Case& c : cases) {
    if (only.empty() || std::any_of(only.begin(), only.end(), [&](const std::string& text) {
          return c.name().find(text) != std::string::npos;
        }))
      chosen.push_back(&c);
  }
  std::printf("%-23s %-9s %6s %6s %13s %13s %14s %11s %7s %10s\n", "arena", "detail", "robots",
              "steps", "robot-steps/s", "us/robot-step", "ms/robot/sim-s", "x real time", "target",
              "x rt (CPU)");
  std::map<std::string, std::vector<Run>> runs_of;  // by Case::name()
  std::vector<std::string> notes;
  for (std::size_t first = 0; first < chosen.size();) {
    std::size_t end = first + 1;
    while (end < chosen.size() && chosen[end]->round == chosen[first]->round && chosen[first]->round)
      ++end;
    for (int r = 0; r < runs; ++r)
      for (std::size_t i = first; i < end; ++i)
        runs_of[chosen[i]->name()].push_back(timeRun(*chosen[i], 1 + r));
    for (std::size_t i = first; i < end; ++i) {
      const Case& c = *chosen[i];
      const auto& measured = runs_of[c.name()];
      std::vector<double> seconds, cpu_seconds, on, near, speed;
      long least_gripping = c.robots;
      for (const Run& run : measured) {
        seconds.push_back(run.seconds);
        cpu_seconds.push_back(run.cpu_seconds);
        on.push_back(run.on_strip);
        near.push_back(run.near_strip);
        speed.push_back(run.speed);
        least_gripping = std::min(least_gripping, run.gripping);
      }
      const double t = bench::median(seconds);
      const double robot_steps = static_cast<double>(c.robots) * c.steps;
      const double simulated = c.steps * 0.2;
      char target[16] = "";
      if (c.target > 0) std::snprintf(target, sizeof target, ">= %g", c.target);
      std::printf("%-23s %-9s %6ld %6ld %13.0f %13.2f %14.3f %11.1f %7s %10.1f\n", c.arena.c_str(),
                  c.level_of_detail, c.robots, c.steps, robot_steps / t, 1e6 * t / robot_steps,
                  1e3 * t / (c.robots * simulated), simulated / t, target,
                  simulated / bench::median(cpu_seconds));
      std::fflush(stdout);
      if (c.level_of_detail != std::string("dynamic")) continue;
      char note[240];
      std::snprintf(note, sizeof note, "%s: robots' mean speed %.3f m/s", c.name().c_str(),
                    mean(speed));
      if (c.strip_to >= c.strip_from)
        std::snprintf(note + std::strlen(note), sizeof note - std::strlen(note),
                      "; %.0f %% of robot-steps on the strip (x %g to %g), %.0f %% within "
                      "0.25 m of it",
                      100 * mean(on), c.strip_from, c.strip_to, 100 * mean(near));
      if (c.arena.find("gripped") != std::string::npos)
        std::snprintf(note + std::strlen(note), sizeof note - std::strlen(note),
                      "; at least %ld of the 20 grips held to the last step", least_gripping);
      notes.push_back(note);
    }
    first = end;
  }
  std::printf(
      "(median of %d runs each; one thread; x rt (CPU): x real time in the thread's CPU time, "
      "nearer what an idle core gives)\n",
      runs);
  if (!notes.empty()) std::printf("(means over the runs)\n");
  for (const auto& note : notes) std::printf("%s\n", note.c_str());
  // Case `a` against case `b`, each in CPU time per robot and simulated s:
  // the median over the rounds of a's over b's, and of the difference.
  auto compare = [&](const std::string& a, const std::string& b, bool per_pair = false) {
    const auto ra = runs_of.find(a), rb = runs_of.find(b);
    if (ra == runs_of.end() || rb == runs_of.end()) return;
    auto robotSeconds = [&](const std::string& name) {
      const Case& c = **std::find_if(chosen.begin(), chosen.end(),
                                     [&](const Case* x) { return x->name() == name; });
      return c.robots * c.steps * 0.2;
    };
    const double per_a = 1e3 / robotSeconds(a), per_b = 1e3 / robotSeconds(b);
    std::vector<double> ratio, extra;
    for (std::size_t r = 0; r < ra->second.size() && r < rb->second.size(); ++r) {
      const double ms_a = ra->second[r].cpu_seconds * per_a, ms_b = rb->second[r].cpu_seconds * per_b;
      ratio.push_back(ms_a / ms_b);
      extra.push_back(ms_a - ms_b);
    }
    std::printf("%s: x %.2f the cost of %s, %+.3f ms per robot per simulated s", a.c_str(),
                bench::median(ratio), b.c_str(), bench::median(extra));
    if (per_pair) std::printf(" (%+.3f per pair)", 2 * bench::median(extra));
    std::printf("\n");
  };
  std::printf("(CPU time; medians over the rounds of each round's ratio and difference)\n");
  compare("E1 plugin kinematic 40", "E1 built-in kinematic 40");
  compare("E1 observed kinematic 40", "E1 built-in kinematic 40");
  compare("5x2 flat dynamic 40", "E1 dynamic 40");
  compare("5x2 flat links dynamic 40", "5x2 flat dynamic 40");
  compare("5x2 bumps dynamic 40", "5x2 flat dynamic 40");
  compare("5x2 troughs dynamic 40", "5x2 flat dynamic 40");
  compare("5x2 pairs gripped dynamic 40", "5x2 pairs open dynamic 40", true);
  compare("5x2 pairs gripped still dynamic 40", "5x2 pairs open still dynamic 40", true);
  return 0;
}
