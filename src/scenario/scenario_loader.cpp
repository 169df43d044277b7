#include "scenario/scenario_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/fnv1a.h"
#include "common/install_paths.h"
#include "scenario/cameras.h"
#include "scenario/ceiling_reader.h"
#include "scenario/event_reader.h"
#include "scenario/parameters.h"
#include "scenario/regions.h"
#include "scenario/shelf_reader.h"
#include "scenario/task_reader.h"
#include "scenario/terrain_reader.h"
#include "scenario/yaml_reader.h"

namespace swarmsim::scenario {

namespace fs = std::filesystem;

namespace {

// What reading a robot group needs besides its own node.
struct GroupContext {
  const world::Polygon& arena;
  fs::path scenario_dir;
  const std::vector<std::string>& model_path;
  const ControllerRegistry& controllers;
  // A plugin of the scenario could not be loaded: names it would have
  // given are not reported unknown too (one error, not three).
  bool plugins_missing = false;
};

Keys concat(Keys keys, const Keys& more) {
  keys.insert(keys.end(), more.begin(), more.end());
  return keys;
}

fs::path absolutePath(const fs::path& path) {
  std::error_code ignored;
  return fs::absolute(path, ignored).lexically_normal();
}

void readPhysics(Reader& r, const Field& f, world::PhysicsSettings& physics) {
  if (!r.map(f, {"control_step", "substeps", "gravity", "on_fault"}, {})) return;
  r.read(f["control_step"], physics.control_step, Range::positive(10));
  r.read(f["substeps"], physics.substeps, {1, 1000});
  r.read(f["gravity"], physics.gravity, {0, 100});
}

void readArena(Reader& r, const Field& f, world::ArenaDefinition& arena) {
  if (!r.map(f, {"outline", "rectangle", "wall_height", "wall_thickness", "floor_ground"}, {}))
    return;
  r.read(f["wall_height"], arena.wall_height, Range::positive(10));
  r.read(f["wall_thickness"], arena.wall_thickness, Range::positive(1));
  r.read(f["floor_ground"], arena.floor_ground, {0, 1});
  const auto shape = r.oneOf(f, {"outline", "rectangle"});
  world::Vec2 size{0, 0};
  if (shape == "outline") {
    if (auto outline = readPolygon(r, f["outline"])) arena.outline = *outline;
  } else if (shape == "rectangle" && r.read(f["rectangle"], size, Range::positive())) {
    arena.outline = world::Polygon::rectangle({0, 0}, size);
  }
}

void readZones(Reader& r, const Field& f, const world::Polygon& arena,
               std::vector<world::ZoneDefinition>& zones) {
  if (!r.list(f)) return;
  static const Keys keys = concat({"name", "role", "ground", "colour", "prey"}, regionKeys());
  TakenNames taken;
  for (const auto& item : f.items()) {
    if (!r.map(item, keys, {"name", "ground"})) continue;
    world::ZoneDefinition zone;
    readName(r, item["name"], zone.name, taken);
    r.choice(item["role"], zone.role,
             {{"source", world::ZoneRole::source}, {"exchange", world::ZoneRole::exchange},
              {"nest", world::ZoneRole::nest}, {"plain", world::ZoneRole::plain}});
    r.read(item["ground"], zone.ground, {0, 1});
    if (r.read(item["prey"], zone.prey) && zone.role != world::ZoneRole::source)
      r.error(item["prey"], "prey names the type of prey a source gives; zone '" + zone.name +
                                "' is not a source");
    if (world::Vec3 colour; r.read(item["colour"], colour, {0, 1})) zone.colour = colour;
    if (auto area = readRegion(r, item, arena)) zone.area = *area;
    zones.push_back(std::move(zone));
  }
}

void readLights(Reader& r, const Field& f, std::vector<world::LightDefinition>& lights) {
  if (!r.list(f)) return;
  for (const auto& item : f.items()) {
    if (!r.map(item, {"position", "intensity"}, {"position"})) continue;
    world::LightDefinition light;
    r.read(item["position"], light.position);
    r.read(item["intensity"], light.intensity, {0, 1e6});
    lights.push_back(light);
  }
}

// After the shelves, whose names `taken` holds, and on whose boards
// obstacles may stand.
void readObstacles(Reader& r, const Field& f, world::WorldDefinition& world, TakenNames& taken) {
  if (!r.list(f)) return;
  const world::Polygon& arena = world.arena.outline;
  const auto items = f.items();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Field& item = items[i];
    if (!r.map(item)) continue;
    world::ObstacleDefinition obstacle;
    r.choice(item["shape"], obstacle.cylinder, {{"box", false}, {"cylinder", true}});
    const Keys size_keys = obstacle.cylinder ? Keys{"diameter", "height"} : Keys{"size"};
    if (!r.map(item,
               concat({"name", "shape", "position", "on", "yaw", "mass", "friction", "colour", "type"},
                      size_keys),
               concat({"position"}, size_keys)))
      continue;
    if (item["name"].present()) {
      readName(r, item["name"], obstacle.name, taken);
    } else {
      obstacle.name = "obstacle" + std::to_string(i);
      if (const auto [first, fresh] = taken.emplace(obstacle.name, item.path); !fresh)
        r.error(item, "its default name '" + obstacle.name + "' is already used by " +
                          first->second + "; give it a name");
    }
    if (obstacle.cylinder) {
      r.read(item["diameter"], obstacle.size.x(), Range::positive());
      obstacle.size.y() = obstacle.size.x();
      r.read(item["height"], obstacle.size.z(), Range::positive());
    } else {
      r.read(item["size"], obstacle.size, Range::positive());
    }
    const bool placed = r.read(item["position"], obstacle.position);
    if (item["on"].present())
      readOnShelf(r, item["on"], item["position"], placed, world.shelves, obstacle);
    else if (placed && !arena.points.empty() && !arena.contains(obstacle.position))
      r.error(item["position"], "the obstacle's centre must be inside the arena");
    r.read(item["yaw"], obstacle.yaw);
    r.read(item["mass"], obstacle.mass, Range::atLeast(0));
    r.read(item["friction"], obstacle.friction, Range::atLeast(0));
    if (world::Vec3 colour; r.read(item["colour"], colour, {0, 1})) obstacle.colour = colour;
    if (r.read(item["type"], obstacle.type) && obstacle.mass == 0)
      r.error(item["type"], "a type marks an object to be taken and stored; '" + obstacle.name +
                                "' is fixed in place (mass 0)");
    world.obstacles.push_back(std::move(obstacle));
  }
}

// A name is looked up as NAME.urdf along the model path, then among the
// shipped models; a file name is taken relative to the scenario.
std::vector<fs::path> modelCandidates(const std::string& model, const GroupContext& context) {
  if (fs::path(model).extension() == ".urdf") return {context.scenario_dir / model};
  std::vector<fs::path> out;
  for (const auto& dir : context.model_path) out.push_back(fs::path(dir) / (model + ".urdf"));
  out.push_back(dataDirectory() / "models" / "urdf" / (model + ".urdf"));
  return out;
}

void readModel(Reader& r, const Field& f, const GroupContext& context,
               RobotGroupDefinition& group) {
  std::string model;
  if (!r.read(f, model)) return;
  group.model_where = r.where(f);
  std::vector<std::string> tried;
  for (const auto& candidate : modelCandidates(model, context)) {
    std::error_code ignored;
    if (fs::is_regular_file(candidate, ignored)) {
      group.model = absolutePath(candidate).string();
      return;
    }
    tried.push_back(absolutePath(candidate).string());
  }
  r.error(f, "model '" + model + "' not found; tried " + joinNames(tried, ", "));
}

void readController(Reader& r, const Field& f, const ControllerRegistry& registry,
                    bool plugins_missing, ControllerDefinition& controller) {
  if (!r.map(f, {"name", "params"}, {"name"})) return;
  readParamEntries(r, f["params"], controller.params, controller.params_where);
  if (!r.read(f["name"], controller.name)) return;
  controller.where = r.where(f["name"]);
  const auto* type = registry.find(controller.name);
  if (!type && plugins_missing) return;
  if (!type) {
    const auto names = registry.names();
    return r.error(f["name"], "unknown controller '" + controller.name + "'; valid: " +
                                  (names.empty() ? "(none)" : joinNames(names, ", ")));
  }
  for (const auto& e : type->check(controller.params))
    r.report({controller.params_where[e.entry], e.message});
}

void readGroups(Reader& r, const Field& f, const GroupContext& context,
                std::vector<RobotGroupDefinition>& groups) {
  if (!r.list(f)) return;
  if (f.items().empty()) r.error(f, "expected at least one robot group");
  TakenNames taken;
  for (const auto& item : f.items()) {
    if (!r.map(item,
               {"group", "model", "count", "placement", "heading", "level_of_detail",
                "wheel_torque", "controller"},
               {"group", "model", "count", "placement", "controller"}))
      continue;
    RobotGroupDefinition group;
    readName(r, item["group"], group.name, taken);
    readModel(r, item["model"], context, group);
    r.read(item["count"], group.count, {0, 100000});
    group.placement_where = r.where(item["placement"]);
    if (r.map(item["placement"], regionKeys(), {}))
      if (auto placement = readRegion(r, item["placement"], context.arena))
        group.placement = *placement;
    if (double heading = 0; r.read(item["heading"], heading, {-M_PI, M_PI})) group.heading = heading;
    r.choice(item["level_of_detail"], group.level_of_detail,
             {{"kinematic", world::LevelOfDetail::kinematic},
              {"dynamic", world::LevelOfDetail::dynamic}});
    // Checked on the final level of detail: a kinematic robot has no motors.
    if (double torque = 0; r.read(item["wheel_torque"], torque, Range::positive())) {
      group.wheel_torque = torque;
      if (group.level_of_detail != world::LevelOfDetail::dynamic)
        r.error(item["wheel_torque"],
                "wheel_torque needs level_of_detail: dynamic (kinematic robots have no motors" +
                    std::string(item["level_of_detail"].present() ? ")" : "; the default is kinematic)"));
    }
    readController(r, item["controller"], context.controllers, context.plugins_missing, group.controller);
    groups.push_back(std::move(group));
  }
}

void readCameras(Reader& r, const Field& f, const world::Polygon& arena, long robot_count,
                 std::vector<CameraDefinition>& cameras) {
  using Kind = CameraDefinition::Kind;
  if (!r.map(f)) return;
  // Where an orbit circles unless told: over the middle of the arena.
  world::Vec3 arena_centre{0, 0, 0};
  if (!arena.points.empty()) {
    const world::Box2 bounds = arena.bounds();
    arena_centre.head<2>() = (bounds.min + bounds.max) / 2;
  }
  for (const auto& [key, item] : f.entries()) {
    CameraDefinition c;
    if (!r.read(key, c.name)) continue;
    if (isBuiltinCameraName(c.name))
      r.error(key, "'" + c.name + "' is a built-in camera name; choose another");
    if (!r.map(item, {"type", "position", "target", "fov", "robot", "distance", "height",
                      "period", "azimuth", "margin"},
               {"type"}))
      continue;
    c.where = r.where(key);
    r.choice(item["type"], c.kind,
             {{"top_down", Kind::top_down}, {"perspective", Kind::perspective},
              {"follow", Kind::follow}, {"orbit", Kind::orbit}});
    // clang 14 cannot capture a structured binding, only a copy of it.
    const auto only = [&, item = item](const char* name, std::initializer_list<Kind> kinds) {
      if (item[name].present() && std::find(kinds.begin(), kinds.end(), c.kind) == kinds.end())
        r.error(item[name], std::string("'") + name + "' does not apply to this camera type");
    };
    only("position", {Kind::perspective});
    only("target", {Kind::perspective, Kind::orbit});
    only("fov", {Kind::perspective, Kind::follow, Kind::orbit});
    only("robot", {Kind::follow});
    only("distance", {Kind::follow, Kind::orbit});
    only("height", {Kind::follow, Kind::orbit});
    only("period", {Kind::orbit});
    only("azimuth", {Kind::orbit});
    only("margin", {Kind::top_down});
    if (c.kind == Kind::perspective && !item["position"].present())
      r.error(item, "a perspective camera needs 'position'");
    if (c.kind == Kind::follow && !item["robot"].present())
      r.error(item, "a follow camera needs 'robot'");
    c.fit_arena = c.kind == Kind::orbit && !item["target"].present() &&
                  !item["distance"].present() && !item["height"].present();
    r.read(item["position"], c.position);
    if (c.kind == Kind::orbit) c.target = arena_centre;
    r.read(item["target"], c.target);
    r.read(item["fov"], c.fov, {1, 170});
    if (c.kind == Kind::follow && robot_count == 0)
      r.error(item, "a follow camera needs a robot, and the scenario has none");
    r.read(item["robot"], c.robot, {0, static_cast<double>(std::max(0L, robot_count - 1))});
    r.read(item["distance"], c.distance, Range::positive(1000));
    r.read(item["height"], c.height, {0, 1000});
    r.read(item["period"], c.period, Range::atLeast(0));
    r.read(item["azimuth"], c.azimuth, {-360, 360});
    r.read(item["margin"], c.margin, {0, 1});
    if (c.kind == Kind::perspective && (c.position - c.target).norm() < 1e-6)
      r.error(item["target"], "a camera cannot look at its own position");
    cameras.push_back(std::move(c));
  }
}

void readOverlay(Reader& r, const Field& f, std::vector<OverlayCounter>& overlay) {
  using Value = OverlayCounter::Value;
  if (!f.present()) {
    overlay = {{"", Value::each_subtask, ""}, {"prey delivered", Value::delivered, ""}};
    return;
  }
  if (!r.list(f)) return;
  for (const auto& item : f.items()) {
    if (!r.map(item, {"label", "count", "subtask"}, {})) continue;
    OverlayCounter counter;
    const auto what = r.oneOf(item, {"count", "subtask"});
    std::string unlabelled;  // what a counter without a label is called
    if (what == "count" &&
        r.choice(item["count"], counter.value,
                 {{"delivered", Value::delivered}, {"carrying", Value::carrying},
                  {"robots", Value::robots}, {"each_subtask", Value::each_subtask}})) {
      r.read(item["count"], unlabelled);
    } else if (what == "subtask") {
      counter.value = Value::subtask;
      r.read(item["subtask"], counter.subtask);
      unlabelled = counter.subtask;
    }
    if (!r.read(item["label"], counter.label) && counter.value != Value::each_subtask)
      counter.label = unlabelled;
    overlay.push_back(std::move(counter));
  }
}

void readVideo(Reader& r, const Field& f, const ScenarioDefinition& s, VideoDefinition& video) {
  if (!r.map(f, {"file", "camera", "width", "height", "fps", "speed", "from", "to"}, {})) return;
  video.where = r.where(f);
  r.read(f["file"], video.file);
  for (const auto& [key, value, max] :
       {std::tuple{"width", &video.width, 7680.0}, {"height", &video.height, 4320.0}})
    if (r.read(f[key], *value, {16, max}) && *value % 2)
      r.error(f[key], "must be even (H.264 halves the colour resolution)");
  r.read(f["fps"], video.fps, Range::positive(240));
  r.read(f["speed"], video.speed, Range::positive(1e6));
  const double length = s.control_steps * s.world.physics.control_step;
  r.read(f["from"], video.from, {0, length});
  // Beyond the run's end is fine: the video stops there (runs may be shortened).
  if (r.read(f["to"], video.to, Range::positive()) && video.to <= video.from)
    r.error(f["to"], "must be after 'from'");
  const double shown = (video.to > 0 ? std::min(video.to, length) : length) - video.from;
  if (shown * video.fps / video.speed > 1e6)
    r.error(f["speed"].present() ? f["speed"] : f, "the video would have more than a million frames");
  if (r.read(f["camera"], video.camera)) {
    const auto found = findCamera(s.cameras, video.camera, s.robotCount());
    if (const auto* problem = std::get_if<std::string>(&found)) r.error(f["camera"], *problem);
  }
}

void readOutputs(Reader& r, const Field& f, ScenarioDefinition& s) {
  auto& outputs = s.outputs;
  if (!r.map(f,
             {"timeseries_every", "interference_map", "interference_cell", "convergence",
              "division_of_labour", "video"},
             {}))
    return;
  r.read(f["timeseries_every"], outputs.timeseries_every, Range::atLeast(1));
  if (r.map(f["convergence"], {"tolerance", "window"}, {})) {
    r.read(f["convergence"]["tolerance"], outputs.convergence.tolerance, Range::positive(1));
    r.read(f["convergence"]["window"], outputs.convergence.window, Range::positive());
  }
  r.read(f["interference_map"], outputs.interference_map);
  r.read(f["interference_cell"], outputs.interference_cell, Range::positive(1));
  r.read(f["division_of_labour"], outputs.division_of_labour);
  if (f["video"].present()) readVideo(r, f["video"], s, outputs.video.emplace());
}

// A top-level key whose items are Bullet bodies, and whether it has any.
struct BodiesKey {
  std::string_view key;
  bool present;
};

// Terrain, shelves and obstacles are Bullet bodies: kinematic robots would
// glide over a flat floor through them, and the abstract tier has no bodies.
void checkRobotsForBodies(Reader& r, const Field& doc, const ScenarioDefinition& s,
                           std::initializer_list<BodiesKey> keys) {
  std::vector<std::string> present;
  for (const auto& [key, any] : keys)
    if (any) present.emplace_back(key);
  if (present.empty()) return;
  std::string what = present.back();
  if (present.size() > 1)
    what = joinNames({present.begin(), present.end() - 1}, ", ") + " and " + what;
  what += present.size() == 1 && present[0] == "terrain" ? ", which needs" : ", which need";
  if (s.tier == Tier::abstract)
    r.error(doc[present[0]],
            "the scenario has " + what + " tier: physics (the abstract tier has no bodies)");
  const auto items = doc["robots"].items();
  if (items.size() != s.groups.size()) return;  // a group was bad: reported
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (s.groups[i].level_of_detail == world::LevelOfDetail::dynamic) continue;
    const Field lod = items[i]["level_of_detail"];
    r.error(lod.present() ? lod : items[i],
            "the scenario has " + what + " level_of_detail: dynamic (" +
                (lod.present() ? "" : "the default is kinematic; ") +
                "kinematic robots move on a flat floor and pass through obstacles)");
  }
}

// The abstract tier has no bodies, so no motors to weaken.
void checkTierForWheelTorque(Reader& r, const Field& doc, const ScenarioDefinition& s) {
  if (s.tier != Tier::abstract) return;
  for (const auto& item : doc["robots"].items())
    if (item.node.IsMap() && item["wheel_torque"].present())
      r.error(item["wheel_torque"], "wheel_torque needs tier: physics (the abstract tier has no bodies)");
}

// Plugin libraries, relative to the scenario's folder, loaded into the
// catalogue before any controller or observer name is looked up.
// False when one could not be loaded.
bool readPlugins(Reader& r, const Field& f, const fs::path& scenario_dir,
                 plugins::Catalogue& catalogue, std::vector<std::string>& out) {
  if (!r.list(f)) return !f.present();
  bool all = true;
  for (const auto& item : f.items()) {
    std::string path;
    if (!r.read(item, path)) continue;
    if (path.empty()) {
      r.error(item, "expected the path of a plugin library (a .so file)");
      all = false;
      continue;
    }
    const std::string absolute = absolutePath(scenario_dir / path).string();
    const auto loaded = catalogue.load(absolute, r.where(item));
    for (auto e : loaded.errors()) {
      if (e.message.ends_with(")") && e.message.find("' not found (looked for ") != std::string::npos)
        e.message += "; build it first, or correct the path (relative to the scenario file)";
      r.report(e);
    }
    if (loaded) out.push_back((*loaded)->path);
    all = all && loaded.ok();
  }
  return all;
}

void readObservers(Reader& r, const Field& f, const ObserverRegistry& registry, bool plugins_missing,
                   std::vector<ObserverDefinition>& out) {
  if (!r.list(f)) return;
  TakenNames taken;
  for (const auto& item : f.items()) {
    if (!r.map(item, {"type", "name", "params"}, {"type"})) continue;
    ObserverDefinition observer;
    if (!r.read(item["type"], observer.type)) continue;
    observer.where = r.where(item["type"]);
    const auto* type = registry.find(observer.type);
    if (!type && plugins_missing) continue;
    if (!type) {
      const auto names = registry.names();
      r.error(item["type"], "unknown observer '" + observer.type + "'; valid: " +
                                (names.empty() ? "(none: observers come from plugins)" : joinNames(names, ", ")));
      continue;
    }
    // Its name prefixes its metrics and columns: plain, and without '.'.
    const auto badName = [](const std::string& name) {
      return plugins::plainNameProblem(name).has_value() || name.find('.') != std::string::npos;
    };
    const std::string rule = "an observer's name prefixes its metrics and columns: letters, digits, '_' and '-' only";
    if (item["name"].present()) {
      if (readName(r, item["name"], observer.name, taken) && badName(observer.name))
        r.error(item["name"], rule);
    } else {
      observer.name = observer.type;
      if (badName(observer.name))
        r.error(item, "its default name, the type '" + observer.type + "', cannot be used: " + rule + "; give it a name");
      else if (const auto [first, fresh] = taken.emplace(observer.name, item.path); !fresh)
        r.error(item, "its default name '" + observer.name + "' is already taken by " + first->second +
                          "; give it a name");
    }
    readParamEntries(r, item["params"], observer.params, observer.params_where);
    for (const auto& e : type->check(observer.params))
      r.report({observer.params_where[e.entry], e.message});
    out.push_back(std::move(observer));
  }
}

void readScenario(Reader& r, const Field& doc, const LoadOptions& options, ScenarioDefinition& s) {
  r.read(doc["name"], s.name);
  r.read(doc["description"], s.description);
  r.read(doc["seed"], s.seed, Range::atLeast(0));
  if (options.seed) s.seed = *options.seed;
  r.read(doc["control_steps"], s.control_steps, Range::atLeast(1));
  r.read(doc["sensor_noise"], s.sensor_noise, {0, 1});
  readPhysics(r, doc["physics"], s.world.physics);
  // Renamed: a disabled robot stays in the world (events), this one leaves it.
  const Field on_fault = doc["physics"]["on_fault"];
  if (on_fault.node.IsScalar() && on_fault.node.Scalar() == "disable")
    r.error(on_fault, "'disable' is now called 'remove' (the robot leaves the world)");
  else
    r.choice(on_fault, s.on_physics_fault,
             {{"stop", OnPhysicsFault::stop}, {"remove", OnPhysicsFault::remove}});
  if (r.map(doc["prey"], {"handover_distance"}, {}))
    r.read(doc["prey"]["handover_distance"], s.handover_distance, {0, 0.5});
  readArena(r, doc["arena"], s.world.arena);
  readZones(r, doc["zones"], s.world.arena.outline, s.world.zones);
  readLights(r, doc["lights"], s.world.lights);
  plugins::Catalogue& catalogue = options.catalogue ? *options.catalogue : plugins::processCatalogue();
  const bool plugins_loaded = readPlugins(r, doc["plugins"], fs::path(s.file).parent_path(), catalogue, s.plugins);
  const GroupContext context{s.world.arena.outline, fs::path(s.file).parent_path(),
                             options.model_path, catalogue.controllers(), !plugins_loaded};
  readTerrain(r, doc["terrain"], s.world.arena.outline, context.scenario_dir, s.world.terrain);
  readCeiling(r, doc["ceiling"], s.world.arena, s.world.terrain, s.world.ceiling);
  TakenNames obstacle_names;  // shelves' and their parts' too
  readShelves(r, doc["shelves"], s.world, obstacle_names);
  const std::size_t shelf_parts = s.world.obstacles.size();
  readObstacles(r, doc["obstacles"], s.world, obstacle_names);
  readGroups(r, doc["robots"], context, s.groups);
  readEvents(r, doc["events"], context.controllers, s);
  const bool sound = !r.failed();
  readTasks(r, doc["tasks"], s.world.obstacles, s.tasks);
  if (sound && !r.failed() && !s.tasks.empty()) checkRoles(r, s.tasks, s.groups, context.controllers);
  if (doc["tier"].present()) s.tier_where = r.where(doc["tier"]);
  r.choice(doc["tier"], s.tier, {{"physics", Tier::physics}, {"abstract", Tier::abstract}});
  checkRobotsForBodies(r, doc, s,
                        {{"terrain", !s.world.terrain.empty()},
                         {"shelves", !s.world.shelves.empty()},
                         {"obstacles", s.world.obstacles.size() > shelf_parts}});
  checkTierForWheelTorque(r, doc, s);
  checkEventsForTier(r, s);
  readObservers(r, doc["observers"], catalogue.observers(), context.plugins_missing, s.observers);
  if (s.tier == Tier::abstract && !s.observers.empty())
    r.error(doc["observers"], "observers need tier: physics (the abstract tier has no bodies to observe)");
  readCameras(r, doc["cameras"], s.world.arena.outline, s.robotCount(), s.cameras);
  readOverlay(r, doc["overlay"], s.overlay);
  readOutputs(r, doc["outputs"], s);
}

// The document as it was run: final parameter values and seed written in,
// so that loading it again gives the same definition.
std::string resolvedYaml(YAML::Node document, const ScenarioDefinition& s) {
  for (const auto& [name, value] : s.parameters) document["parameters"][name] = value;
  // Absolute, so that the file runs again from the run's folder.
  if (!s.plugins.empty()) {
    YAML::Node plugins(YAML::NodeType::Sequence);
    for (const auto& plugin : s.plugins) plugins.push_back(plugin);
    document["plugins"] = plugins;
  }
  document["seed"] = std::to_string(s.seed);
  YAML::Emitter out;
  out << document;
  return out.c_str();
}

Result<ScenarioDefinition> load(const std::string& text, const std::string& file,
                                const LoadOptions& options) {
  const YAML::Node root = YAML::Load(text);
  Reader r(file);
  const Field doc = r.root(root);
  if (!root.IsMap()) {
    r.error(doc, "expected a mapping of scenario keys");
    return r.diagnostics();
  }
  ScenarioDefinition s;
  s.file = absolutePath(file).string();
  s.parameters = readParameters(r, doc["parameters"], options.parameters);
  substituteParameters(r, doc, s.parameters);
  // Unsubstituted ${} would only cause confusing follow-up errors.
  if (r.failed()) return r.diagnostics();
  r.map(doc,
        {"name", "description", "parameters", "seed", "control_steps", "sensor_noise", "physics",
         "prey", "tier", "plugins", "arena", "zones", "lights", "terrain", "shelves", "obstacles",
         "ceiling", "tasks", "robots", "events", "observers", "cameras", "overlay", "outputs"},
        {"name", "arena", "robots"});
  readScenario(r, doc, options, s);
  if (r.failed()) return r.diagnostics();
  s.resolved_yaml = resolvedYaml(root, s);
  s.hash = fnv1a(s.resolved_yaml);
  return s;
}

}  // namespace

std::vector<std::string> modelPathFromEnvironment() {
  std::vector<std::string> path;
  if (const char* env = std::getenv("SWARMSIM_MODEL_PATH")) {
    const std::string all = env;
    for (std::size_t start = 0; start <= all.size();) {
      const auto end = std::min(all.find(':', start), all.size());
      if (end > start) path.push_back(all.substr(start, end - start));
      start = end + 1;
    }
  }
  return path;
}

Result<ScenarioDefinition> loadScenarioText(const std::string& text, const std::string& file,
                                            const LoadOptions& options) {
  try {
    return load(text, file, options);
  } catch (const YAML::Exception& e) {
    return Diagnostic{{file, e.mark.line + 1, e.mark.column + 1, ""}, e.msg};
  }
}

Result<ScenarioDefinition> loadScenario(const std::string& file, const LoadOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Diagnostic{{file, 0, 0, ""}, "cannot read the scenario file"};
  std::stringstream text;
  text << in.rdbuf();
  return loadScenarioText(text.str(), file, options);
}

}  // namespace swarmsim::scenario
