#include "simulation/capture.h"

#include <algorithm>
#include <cassert>
#include <map>

namespace swarmsim::simulation {

using recording::BodyKind;
using recording::BodyPose;
using recording::Ceiling;
using recording::Frame;
using recording::Obstacle;
using recording::quantise;
using recording::quantisePlanar;
using recording::Rgb;
using recording::RobotState;
using recording::Scene;
using recording::VisualPart;
using recording::Zone;

namespace {

Eigen::Vector2f toFloat(const world::Vec2& p) { return p.cast<float>(); }

Rgb rgb(const world::Vec3& c) {
  return {static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())};
}

Rgb zoneColour(const world::ZoneDefinition& zone) {
  return rgb(zone.colour.value_or(world::Vec3::Constant(zone.ground)));
}

// Each link's pose in the root link's frame, moving joints at zero.
std::map<std::string, Eigen::Isometry3d> linkPoses(const robots::RobotModel& model) {
  std::map<std::string, Eigen::Isometry3d> poses{{model.root_link, Eigen::Isometry3d::Identity()}};
  // Joints may be listed in any order; a URDF tree has at most links - 1 of them.
  for (std::size_t pass = 0; pass < model.joints.size(); ++pass)
    for (const auto& joint : model.joints)
      if (const auto parent = poses.find(joint.parent);
          parent != poses.end() && !poses.contains(joint.child))
        poses[joint.child] = parent->second * joint.origin.isometry();
  return poses;
}

// The index of `link` in model.moving_links, -1 if the world does not move it.
int movingIndex(const robots::RobotModel& model, const std::string& link) {
  const auto& moving = model.moving_links;
  const auto at = std::find_if(moving.begin(), moving.end(),
                               [&](const robots::MovingLink& m) { return m.link == link; });
  return at == moving.end() ? -1 : static_cast<int>(at - moving.begin());
}

// The first moving link in the joint tree below `link`, -1 if none.
int movingBelow(const robots::RobotModel& model, const std::string& link) {
  for (const auto& joint : model.joints) {
    if (joint.parent != link) continue;
    if (const int m = movingIndex(model, joint.child); m >= 0) return m;
    if (const int m = movingBelow(model, joint.child); m >= 0) return m;
  }
  return -1;
}

// The moving link whose frame `link` is drawn in, -1 for the body's: a
// moving link's own; a link on a fixed joint, its parent's; a link on a
// joint the world does not simulate, the first moving link below it (an arm
// slides with its hand), or else its parent's (wheels stay on the body).
int drawnWith(const robots::RobotModel& model, const std::string& link) {
  if (const int m = movingIndex(model, link); m >= 0) return m;
  const auto joint = std::find_if(model.joints.begin(), model.joints.end(),
                                  [&](const robots::Joint& j) { return j.child == link; });
  if (joint == model.joints.end()) return -1;  // the root
  if (joint->kind != robots::Joint::Kind::fixed)
    if (const int m = movingBelow(model, link); m >= 0) return m;
  return drawnWith(model, joint->parent);
}

// The top of `part` placed at `pose` in the body frame.
float topOf(const VisualPart& part, const Eigen::Isometry3f& pose, const Scene& scene) {
  float top = -1e30f;
  if (part.kind != VisualPart::Kind::mesh) {
    const Eigen::Vector3f half = part.size / 2;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3f c((corner & 1 ? 1 : -1) * half.x(), (corner & 2 ? 1 : -1) * half.y(),
                              (corner & 4 ? 1 : -1) * half.z());
      top = std::max(top, (pose * c).z());
    }
    return top;
  }
  for (const auto& v : scene.meshes[part.mesh].vertices) top = std::max(top, (pose * v).z());
  return top;
}

BodyKind bodyKind(const robots::RobotModel& model, Scene& scene,
                  std::map<const robots::Mesh*, std::uint32_t>& mesh_index) {
  BodyKind kind;
  kind.name = model.name;
  kind.radius = static_cast<float>(model.body.radius);
  const auto poses = linkPoses(model);
  // The body's frame and each moving link's world frame, in the root
  // link's frame at rest.
  // (An articulated body's frame is below its root link's, on the floor.)
  const double root_height = model.body.articulated ? model.body.articulated->root_height : 0;
  std::vector<Eigen::Isometry3d> frames{Eigen::Isometry3d(Eigen::Translation3d(0, 0, -root_height))};
  for (const auto& moving : model.moving_links) {
    kind.moving_links.push_back(moving.link);
    frames.push_back(poses.at(moving.link) * moving.frame.isometry());
  }
  for (const auto& link : model.links) {
    const auto pose = poses.find(link.name);
    if (pose == poses.end()) continue;
    const int drawn_with = drawnWith(model, link.name);
    const Eigen::Isometry3d in_frame = frames[drawn_with + 1].inverse() * pose->second;
    for (const auto& visual : link.visuals) {
      const Eigen::Isometry3d t = in_frame * visual.origin.isometry();
      VisualPart part;
      part.link = drawn_with;
      part.position = t.translation().cast<float>();
      part.orientation = Eigen::Quaternionf(t.rotation().cast<float>());
      std::copy_n(visual.rgba, 4, part.rgba.begin());
      part.shows_leds = visual.material == "led_ring";
      const auto& shape = visual.shape;
      using Kind = robots::Shape::Kind;
      switch (shape.kind) {
        case Kind::box:
          part.kind = VisualPart::Kind::box;
          part.size = shape.box_size.cast<float>();
          break;
        case Kind::cylinder:
          part.kind = VisualPart::Kind::cylinder;
          part.size = Eigen::Vector3d(2 * shape.radius, 2 * shape.radius, shape.length).cast<float>();
          break;
        case Kind::sphere:
          part.kind = VisualPart::Kind::sphere;
          part.size = Eigen::Vector3f::Constant(static_cast<float>(2 * shape.radius));
          break;
        case Kind::mesh: {
          if (!shape.mesh) continue;
          part.kind = VisualPart::Kind::mesh;
          part.size = Eigen::Vector3f::Ones();
          const auto [at, fresh] = mesh_index.emplace(
              shape.mesh.get(), static_cast<std::uint32_t>(scene.meshes.size()));
          if (fresh) scene.meshes.push_back({shape.mesh->vertices, shape.mesh->indices});
          part.mesh = at->second;
          break;
        }
      }
      const Eigen::Isometry3d at_rest = pose->second * visual.origin.isometry();
      kind.height = std::max(kind.height, topOf(part, at_rest.cast<float>(), scene));
      kind.parts.push_back(std::move(part));
    }
  }
  return kind;
}

// Calls `f(id, group)` for every robot the run may have, in id order:
// events add robots after the groups' own.
template <class F>
void forEachRobot(const simulation::Simulation& simulation, F&& f) {
  const auto& groups = simulation.scenario().groups;
  std::size_t id = 0;
  const auto cast = [&](const simulation::PreparedGroup& group, long count) {
    for (long k = 0; k < count; ++k) f(id++, group);
  };
  for (const auto& group : groups) cast(group, group.definition->count);
  for (const auto& event : simulation.scenario().definition.events)
    cast(groups[event.group], event.robotsAdded());
}

}  // namespace

Scene captureScene(const simulation::Simulation& simulation) {
  const auto& definition = simulation.scenario().definition;
  const auto& world = definition.world;
  Scene scene;
  scene.scenario = definition.name;
  scene.scenario_hash = definition.hash;
  scene.seed = definition.seed;
  scene.control_step = world.physics.control_step;
  scene.control_steps = definition.control_steps;
  for (const auto& p : world.arena.outline.points) scene.arena.push_back(toFloat(p));
  scene.wall_height = static_cast<float>(world.arena.wall_height);
  scene.wall_thickness = static_cast<float>(world.arena.wall_thickness);
  const float floor = static_cast<float>(world.arena.floor_ground);
  scene.floor_colour = {floor, floor, floor};
  for (const auto& zone : world.zones) {
    Zone z{zone.name, {}, zoneColour(zone)};
    for (const auto& p : zone.area.points) z.outline.push_back(toFloat(p));
    scene.zones.push_back(std::move(z));
  }
  scene.terrain = world.terrain;
  for (const auto& o : world.obstacles) {
    Obstacle obstacle{o.name, o.cylinder, o.size.cast<float>(), rgb(o.shownColour())};
    scene.obstacles.push_back(std::move(obstacle));
  }
  if (world.ceiling.present) {
    Ceiling ceiling{static_cast<float>(world.ceiling.height), {}};
    if (world.ceiling.all_ferromagnetic)
      ceiling.ferromagnetic.push_back(scene.arena);
    else
      for (const auto& region : world.ceiling.ferromagnetic) {
        auto& patch = ceiling.ferromagnetic.emplace_back();
        for (const auto& p : region.points) patch.push_back(toFloat(p));
      }
    scene.ceiling = std::move(ceiling);
  }
  for (const auto& light : world.lights)
    scene.lights.push_back({light.position.cast<float>(), static_cast<float>(light.intensity)});
  std::map<const robots::RobotModel*, std::uint32_t> kind_index;
  std::map<const robots::Mesh*, std::uint32_t> mesh_index;
  forEachRobot(simulation, [&](std::size_t, const simulation::PreparedGroup& group) {
    const auto& model = *group.hardware->model;
    const auto [at, fresh] =
        kind_index.emplace(&model, static_cast<std::uint32_t>(scene.kinds.size()));
    if (fresh) scene.kinds.push_back(bodyKind(model, scene, mesh_index));
    scene.robots.push_back({at->second, group.definition->name});
  });
  scene.cameras = definition.cameras;
  scene.overlay = definition.overlay;
  return scene;
}

void captureFrame(const simulation::Simulation& simulation, Frame& frame) {
  const auto& world = simulation.world();
  const auto& robots = simulation.robots();
  const auto& signals = simulation.signals();
  frame.step = simulation.stepsDone();
  frame.delivered = simulation.metrics().preyDelivered();
  // Robots not yet added stay absent, their moving links at 0.
  RobotState absent;
  absent.present = false;
  frame.robots.assign(static_cast<std::size_t>(simulation.scenario().definition.robotCapacity()),
                      absent);
  forEachRobot(simulation, [&](std::size_t id, const simulation::PreparedGroup& group) {
    frame.robots[id].moving_links.resize(group.hardware->model->moving_links.size());
  });
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto& robot = robots[i];
    RobotState& state = frame.robots[i];
    BodyPose& pose = state;
    if (world.spec(robot.body).level_of_detail == world::LevelOfDetail::kinematic) {
      const world::Pose2 planar = world.pose(robot.body);
      pose = quantisePlanar(planar.x, planar.y, planar.yaw);
    } else {
      pose = quantise(world.position(robot.body), world.orientation(robot.body));
    }
    // The model's moving links are the world's, in its order; a removed
    // robot's stay at 0.
    const std::size_t links = world.movingLinkCount(robot.body);
    assert(links <= state.moving_links.size());
    for (std::size_t k = 0; k < links; ++k) {
      const world::LinkPose link = world.movingLink(robot.body, k);
      state.moving_links[k] = quantise(link.position, link.orientation);
    }
    state.leds = signals[i].leds;
    state.carrying = signals[i].carrying_prey;
    state.prey_zone = -1;
    const auto& zones = simulation.scenario().definition.world.zones;
    if (state.carrying && !signals[i].prey_type.empty())
      for (std::size_t z = 0; z < zones.size(); ++z)
        if (zones[z].role == world::ZoneRole::source && zones[z].prey == signals[i].prey_type) {
          state.prey_zone = static_cast<std::int16_t>(z);
          break;
        }
    state.subtask = -1;
    state.present = robot.presence != simulation::Presence::removed;
    const auto subtask = robot.status.subtask;
    if (subtask.empty() || robot.presence != simulation::Presence::working) continue;
    auto known = std::find(frame.subtasks.begin(), frame.subtasks.end(), subtask);
    if (known == frame.subtasks.end()) known = frame.subtasks.emplace(frame.subtasks.end(), subtask);
    state.subtask = static_cast<std::int16_t>(known - frame.subtasks.begin());
  }
  frame.obstacles.resize(world.definition().obstacles.size());
  for (std::size_t i = 0; i < frame.obstacles.size(); ++i)
    frame.obstacles[i] = quantise(world.obstaclePosition(i), world.obstacleOrientation(i));
}

Result<bool> CaptureObserver::observe() {
  captureFrame(simulation_, frame_);
  for (auto* sink : sinks_)
    if (auto added = sink->add(frame_); !added) return added;
  return true;
}

Result<bool> CaptureObserver::finish() {
  for (auto* sink : sinks_)
    if (auto finished = sink->finish(); !finished) return finished;
  return true;
}

}  // namespace swarmsim::simulation
