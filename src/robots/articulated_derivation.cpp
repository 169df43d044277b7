#include "robots/articulated_derivation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>

#include "control/device_types.h"
#include "robots/device_declarations.h"

namespace swarmsim::robots {

namespace {

using world::ArticulatedJoint;
using world::ArticulatedLink;
using world::ArticulatedSpec;
using world::CollisionShape;

// A link's contact friction when its URDF gives none: Bullet multiplies the
// two sides', and the floor's is 0.5 (world/static_friction.h), as rubber on
// a hard floor.
constexpr double kDefaultFriction = 1.0;

// The link a model is fixed to the world by (Gazebo's and PyBullet's convention).
constexpr std::string_view kWorldLink = "world";

// The inertia of a rigid part, summed about its centre of mass.
struct MassSum {
  double mass = 0;
  Vec3 moment{0, 0, 0};  // sum of mass times position
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // sum of inertias about the part's origin

  void add(double m, const Vec3& at, const Eigen::Matrix3d& about_centre) {
    mass += m;
    moment += m * at;
    second += about_centre + m * (at.squaredNorm() * Eigen::Matrix3d::Identity() - at * at.transpose());
  }
  Vec3 centre() const { return mass > 0 ? Vec3(moment / mass) : Vec3::Zero(); }
  Eigen::Matrix3d aboutCentre() const {
    const Vec3 c = centre();
    return second - mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
};

class Articulation {
 public:
  explicit Articulation(BodyDerivation& body) : body_(body), model_(body.model()) {}

  ArticulatedSpec* run() {
    spec_.fixed_base = model_.root_link == kWorldLink;
    addPart(model_.root_link, Eigen::Isometry3d::Identity(), nullptr, Eigen::Isometry3d::Identity());
    if (!body_.errors().empty()) return nullptr;
    for (std::size_t k = 0; k < spec_.links.size(); ++k) finishPart(k);
    if (!body_.errors().empty()) return nullptr;
    measureExtent();
    auto spec = std::make_shared<ArticulatedSpec>(std::move(spec_));
    model_.body.articulated = spec;
    // Videos draw each part where the world moves it (World::movingLink).
    model_.moving_links.clear();
    for (std::size_t k = 1; k < spec->links.size(); ++k) model_.moving_links.push_back({spec->links[k].name, {}});
    return spec.get();
  }

 private:
  struct Part {
    MassSum mass;
    std::string friction_from;  // the link that gave its friction
    bool has_friction = false;
  };

  // The part `link` starts, at `at_rest` in the root's frame, below `joint`
  // (nullptr: the root), whose frame is `in_parent` in its parent part's.
  void addPart(const std::string& link, const Eigen::Isometry3d& at_rest, const Joint* joint,
               const Eigen::Isometry3d& in_parent) {
    const std::size_t index = spec_.links.size();
    ArticulatedLink& part = spec_.links.emplace_back();
    parts_.emplace_back();
    part.name = link;
    part.at_rest = at_rest;
    if (joint) addJoint(*joint, index, in_parent);
    merge(link, index, Eigen::Isometry3d::Identity());
  }

  void addJoint(const Joint& j, std::size_t child, const Eigen::Isometry3d& in_parent) {
    ArticulatedJoint& out = spec_.joints.emplace_back();
    out.name = j.name;
    out.kind = j.kind == Joint::Kind::prismatic    ? ArticulatedJoint::Kind::prismatic
               : j.kind == Joint::Kind::continuous ? ArticulatedJoint::Kind::continuous
                                                   : ArticulatedJoint::Kind::revolute;
    out.parent = part_of_.at(j.parent);
    out.child = child;
    out.in_parent = in_parent;
    if (j.axis.norm() < 1e-9) body_.error(body_.joint(j.name), "joint '" + j.name + "' has no <axis> direction");
    else out.axis = j.axis.normalized();
    out.lower = j.lower;
    out.upper = j.upper;
    if (out.kind != ArticulatedJoint::Kind::continuous && !(j.lower <= j.upper))
      body_.error(body_.joint(j.name), "joint '" + j.name + "': <limit lower> is above upper");
    out.effort = j.effort;
    out.velocity = j.velocity;
    out.damping = j.damping;
    out.friction = j.friction;
    if (j.damping < 0 || j.friction < 0)
      body_.error(body_.joint(j.name), "joint '" + j.name + "': <dynamics> damping and friction must be 0 or more");
  }

  // Adds `link`, at `in_part` in part `index`'s frame, and every link fixed
  // to it; the links on its movable joints start parts of their own.
  void merge(const std::string& name, std::size_t index, const Eigen::Isometry3d& in_part) {
    part_of_[name] = index;
    spec_.links[index].urdf_links.emplace_back(name, in_part);
    const Link& link = *model_.link(name);
    checkInertia(link);
    Part& part = parts_[index];
    if (link.mass > 0) {
      const Eigen::Isometry3d inertial = in_part * link.inertial_origin.isometry();
      const Eigen::Matrix3d turn = inertial.rotation();
      part.mass.add(link.mass, inertial.translation(), turn * link.inertia * turn.transpose());
    }
    for (const Geometry& g : link.collisions) addCollision(g, in_part * g.origin.isometry(), index);
    if (!std::isnan(link.friction)) {
      if (part.has_friction && spec_.links[index].friction != link.friction)
        body_.error(body_.link(name), "link '" + name + "' gives a <lateral_friction> other than link '" +
                                          part.friction_from +
                                          "', fixed to it: one rigid part has one friction; join them by a "
                                          "movable joint or give both the same");
      spec_.links[index].friction = link.friction;
      part.has_friction = true;
      part.friction_from = name;
    }
    for (const Joint& j : model_.joints) {
      if (j.parent != name) continue;
      const Eigen::Isometry3d joint_in_part = in_part * j.origin.isometry();
      switch (j.kind) {
        case Joint::Kind::fixed:
          merge(j.child, index, joint_in_part);
          break;
        case Joint::Kind::revolute:
        case Joint::Kind::continuous:
        case Joint::Kind::prismatic:
          addPart(j.child, spec_.links[index].at_rest * joint_in_part, &j, joint_in_part);
          break;
        case Joint::Kind::floating:
        case Joint::Kind::planar:
          body_.error(body_.joint(j.name), "joint '" + j.name + "' is " +
                                               (j.kind == Joint::Kind::floating ? "floating" : "planar") +
                                               ": swarmsim simulates revolute, continuous, prismatic and "
                                               "fixed joints only");
          break;
      }
    }
  }

  // A link's inertia must be one a rigid body can have: positive moments
  // that satisfy the triangle inequality (a thin rod or disc reaches it).
  void checkInertia(const Link& link) {
    const auto where = [&] { return body_.inertial(link.name); };
    if (link.mass < 0) return body_.error(where(), "link '" + link.name + "' has a negative mass");
    if (link.mass == 0) return;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(link.inertia);
    const Vec3 m = solver.eigenvalues();
    const double tolerance = 1e-9 * std::max(m.maxCoeff(), 0.0);
    if (!(m.minCoeff() > 0))
      body_.error(where(), "link '" + link.name + "': its inertia is not positive (principal moments " +
                               formatNumber(m.x()) + ", " + formatNumber(m.y()) + ", " + formatNumber(m.z()) +
                               " kg m^2)");
    else if (m.x() + m.y() < m.z() - tolerance)
      body_.error(where(), "link '" + link.name + "': its inertia is not a rigid body's: the principal moments " +
                               formatNumber(m.x()) + " + " + formatNumber(m.y()) + " < " + formatNumber(m.z()) +
                               " kg m^2 (no mass distribution gives that)");
  }

  void addCollision(const Geometry& g, const Eigen::Isometry3d& origin, std::size_t index) {
    CollisionShape c;
    c.origin = origin;
    switch (g.shape.kind) {
      case Shape::Kind::box:
        c.kind = CollisionShape::Kind::box;
        c.size = g.shape.box_size;
        break;
      case Shape::Kind::cylinder:
        c.kind = CollisionShape::Kind::cylinder;
        c.size = {g.shape.radius, g.shape.radius, g.shape.length};
        break;
      case Shape::Kind::sphere:
        c.kind = CollisionShape::Kind::sphere;
        c.size = Vec3::Constant(g.shape.radius);
        break;
      case Shape::Kind::mesh:
        c.kind = CollisionShape::Kind::convex_hull;
        if (g.shape.mesh)
          for (const auto& v : g.shape.mesh->vertices) c.points.push_back(v.cast<double>());
        if (c.points.size() < 4) return;  // the mesh's own error says why
        break;
    }
    spec_.links[index].collisions.push_back(std::move(c));
  }

  // The part's centre of mass and principal axes, and its mass checked.
  void finishPart(std::size_t k) {
    ArticulatedLink& link = spec_.links[k];
    const MassSum& sum = parts_[k].mass;
    if (k == 0 && spec_.fixed_base) {
      link.mass = 0;  // Bullet's static body: it does not move
      return;
    }
    if (!(sum.mass > 0)) {
      const std::string why = k == 0 ? "it is the root" : "it moves on joint '" + spec_.joints[k - 1].name + "'";
      return body_.error(body_.link(link.name), "link '" + link.name + "' has no mass (" + why +
                                                    "): give it an <inertial> with a mass and inertia");
    }
    link.mass = sum.mass;
    const Eigen::Matrix3d inertia = sum.aboutCentre();
    link.inertial = Eigen::Isometry3d::Identity();
    link.inertial.translation() = sum.centre();
    const double off = std::max({std::abs(inertia(0, 1)), std::abs(inertia(0, 2)), std::abs(inertia(1, 2))});
    if (off <= 1e-12 * inertia.trace()) {
      link.inertia = inertia.diagonal();
    } else {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
      Eigen::Matrix3d axes = solver.eigenvectors();
      if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
      link.inertial.linear() = axes;
      link.inertia = solver.eigenvalues();
    }
    if (!(link.inertia.minCoeff() > 0))
      body_.error(body_.link(link.name), "link '" + link.name +
                                             "' has no rotational inertia about some axis: give its <inertial> "
                                             "positive moments");
  }

  // Where the body stands and how far it reaches, for the floor and for
  // the kinematic level of detail's footprint.
  void measureExtent() {
    double lowest = INFINITY, highest = -INFINITY, reach = 0;
    const auto point = [&](const Vec3& p) {
      lowest = std::min(lowest, p.z());
      highest = std::max(highest, p.z());
      reach = std::max(reach, p.head<2>().norm());
    };
    for (const ArticulatedLink& link : spec_.links)
      for (const CollisionShape& c : link.collisions) {
        const Eigen::Isometry3d t = link.at_rest * c.origin;
        switch (c.kind) {
          case CollisionShape::Kind::box:
            for (int corner = 0; corner < 8; ++corner)
              point(t * Vec3(c.size.cwiseProduct(Vec3((corner & 1) - 0.5, (corner >> 1 & 1) - 0.5,
                                                      (corner >> 2 & 1) - 0.5))));
            break;
          case CollisionShape::Kind::cylinder: {
            // Its rims, finely enough for the lowest point and the reach.
            for (int k = 0; k < 64; ++k) {
              const double a = 2 * M_PI * k / 64;
              for (double z : {-c.size.z() / 2, c.size.z() / 2})
                point(t * Vec3(c.size.x() * std::cos(a), c.size.x() * std::sin(a), z));
            }
            break;
          }
          case CollisionShape::Kind::sphere: {
            const Vec3 centre = t.translation();
            const double r = c.size.x();
            lowest = std::min(lowest, centre.z() - r);
            highest = std::max(highest, centre.z() + r);
            reach = std::max(reach, centre.head<2>().norm() + r);
            break;
          }
          case CollisionShape::Kind::convex_hull:
            for (const Vec3& p : c.points) point(t * p);
            break;
        }
      }
    world::BodySpec& body = model_.body;  // its mass: every link's (body_derivation.cpp)
    if (!std::isfinite(lowest)) {  // nothing to collide with
      spec_.root_height = 0;
      return;
    }
    spec_.root_height = spec_.fixed_base ? 0 : -lowest;
    body.radius = std::max(reach, 1e-3);
    body.height = std::max(highest + spec_.root_height, 1e-3);
  }

  BodyDerivation& body_;
  RobotModel& model_;
  ArticulatedSpec spec_;
  std::vector<Part> parts_;
  std::map<std::string, std::size_t> part_of_;
};

}  // namespace

world::ArticulatedSpec* deriveArticulated(BodyDerivation& body) { return Articulation(body).run(); }

std::vector<std::string> jointNames(const std::string& list) {
  std::vector<std::string> out;
  for (std::size_t at = 0; (at = list.find_first_not_of(' ', at)) != std::string::npos;) {
    const std::size_t end = std::min(list.find(' ', at), list.size());
    out.push_back(list.substr(at, end - at));
    at = end;
  }
  return out;
}

void checkJointDevices(BodyDerivation& body) {
  for (const auto& [device, motor] : {std::pair{body.actuator(device_types::kJointMotor), true},
                                     std::pair{body.sensor(device_types::kJointState), false}}) {
    if (!device) continue;
    const auto& spec = body.model().body.articulated;
    if (!spec) {
      body.error(device->where, device->type + " needs a body of links and joints; this model's body is " +
                                    "one of the tuned kinds (a differential_drive with body=\"treels\", "
                                    "flight, rope_launcher), whose joints are their own");
      continue;
    }
    const std::string list = motor ? body.actuatorParam(*device, "joints") : body.sensorParam(*device, "joints");
    const auto joints = jointNames(list);
    if (joints.empty()) body.error(attribute(*device, "joints"), device->type + " names no joints");
    if (joints.size() > kMaxMotorJoints)
      body.error(attribute(*device, "joints"), device->type + " names " + std::to_string(joints.size()) +
                                                   " joints; at most " + std::to_string(kMaxMotorJoints));
    for (const std::string& name : joints) {
      const std::size_t k = spec->joint(name);
      if (k == spec->joints.size()) {
        body.error(attribute(*device, "joints"),
                   device->type + ": no movable joint named '" + name + "'" +
                       (body.model().joint(name) ? " (it is fixed: its links are one rigid part)" : ""));
        continue;
      }
      if (motor && !(spec->joints[k].effort > 0))
        body.error(body.joint(name), "joint '" + name +
                                         "' needs <limit effort=\"...\">: the joint_motor's force (N m or N)");
    }
  }
}

}  // namespace swarmsim::robots
