#include "robots/sensor_mounts.h"

#include <algorithm>

#include "robots/device.h"
#include "robots/device_declarations.h"

namespace swarmsim::robots {

namespace {

Pose3 toPose(const Eigen::Isometry3d& t) {
  return {t.translation(), Eigen::Quaterniond(t.rotation())};
}

// The link's frame in the root link's frame, when fixed joints alone join
// them; nullopt when a movable joint lies between.
std::optional<Eigen::Isometry3d> fixedToRoot(const RobotModel& model, const std::string& link) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (std::string at = link; at != model.root_link;) {
    const auto up = std::ranges::find(model.joints, at, &Joint::child);
    if (up == model.joints.end() || up->kind != Joint::Kind::fixed) return std::nullopt;
    pose = up->origin.isometry() * pose;
    at = up->parent;
  }
  return pose;
}

}  // namespace

void mountSensors(BodyDerivation& body) {
  RobotModel& model = body.model();
  if (!body.errors().empty()) return;  // the body is not what its file says
  for (DeviceDeclaration& sensor : model.sensors) {
    const std::string link = body.sensorParam(sensor, "link");
    if (link.empty()) continue;
    if (!model.link(link)) {
      body.error(attribute(sensor, "link"), sensor.type + ": no link named '" + link + "'");
      continue;
    }
    if (const auto& spec = model.body.articulated) {
      for (std::size_t part = 0; part < spec->links.size(); ++part)
        for (const auto& [name, frame] : spec->links[part].urdf_links)
          if (name == link)
            // The body's frame is its root link's, lowered to the floor.
            sensor.mount = SensorMount{
                part, toPose(part == 0 ? Eigen::Translation3d(0, 0, spec->root_height) * frame : frame)};
      continue;
    }
    // A tuned body moves as one: its root link's frame is on the floor.
    if (const auto frame = fixedToRoot(model, link))
      sensor.mount = SensorMount{0, toPose(*frame)};
    else
      body.error(attribute(sensor, "link"),
                 sensor.type + ": link '" + link +
                     "' moves on a joint of this tuned body; a sensor's link must be fixed to its root");
  }
}

world::LinkPose mountPose(const world::World& world, world::BodyId body, const SensorMount& mount) {
  const world::LinkPose part = mount.part == 0 ? world::LinkPose{world.position(body), world.orientation(body)}
                                               : world.movingLink(body, mount.part - 1);
  return {part.position + part.orientation * mount.in_part.position,
          part.orientation * mount.in_part.orientation};
}

}  // namespace swarmsim::robots
