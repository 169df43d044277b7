#include "robots/model_file.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <set>

#include "common/utf8.h"
#include "robots/device_declarations.h"
#include "robots/mesh_files.h"

namespace swarmsim::robots {
namespace {

namespace fs = std::filesystem;

// urdfdom says why it rejects an element only through console_bridge, and
// it keeps going after some errors (a malformed <visual> is dropped), so any
// error it logs fails the model.
class UrdfdomErrors : public console_bridge::OutputHandler {
 public:
  explicit UrdfdomErrors(console_bridge::OutputHandler* previous) : previous_(previous) {}
  void log(const std::string& text, console_bridge::LogLevel level, const char* filename,
           int line) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      messages.push_back(text);
    else if (previous_)
      previous_->log(text, level, filename, line);
  }
  std::vector<std::string> messages;

 private:
  console_bridge::OutputHandler* previous_;
};

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& xml, std::vector<std::string>& errors) {
  static std::mutex mutex;  // console_bridge has one output handler per process
  const std::lock_guard lock(mutex);
  UrdfdomErrors handler(console_bridge::getOutputHandler());
  console_bridge::useOutputHandler(&handler);
  auto model = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  errors = std::move(handler.messages);
  if (!model && errors.empty()) errors.push_back("urdfdom rejected the model");
  return errors.empty() ? model : nullptr;
}

Vec3 toVec3(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Pose3 toPose(const urdf::Pose& pose) {
  const auto& q = pose.rotation;
  return Pose3{toVec3(pose.position), Eigen::Quaterniond(q.w, q.x, q.y, q.z)};
}

Joint::Kind toJointKind(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return Joint::Kind::revolute;
    case urdf::Joint::CONTINUOUS:
      return Joint::Kind::continuous;
    case urdf::Joint::PRISMATIC:
      return Joint::Kind::prismatic;
    case urdf::Joint::FLOATING:
      return Joint::Kind::floating;
    case urdf::Joint::PLANAR:
      return Joint::Kind::planar;
    default:
      return Joint::Kind::fixed;  // urdfdom rejects UNKNOWN
  }
}

Joint toJoint(const urdf::Joint& in) {
  Joint out{.name = in.name,
            .kind = toJointKind(in.type),
            .parent = in.parent_link_name,
            .child = in.child_link_name,
            .origin = toPose(in.parent_to_joint_origin_transform),
            .axis = toVec3(in.axis)};
  if (in.limits) {
    out.lower = in.limits->lower;
    out.upper = in.limits->upper;
    out.effort = in.limits->effort;
    out.velocity = in.limits->velocity;
  }
  if (in.dynamics) {
    out.damping = in.dynamics->damping;
    out.friction = in.dynamics->friction;
  }
  return out;
}

class Reader {
 public:
  Reader(const std::string& urdf_path, const DeviceRegistries& devices)
      : file_(fs::absolute(urdf_path).lexically_normal().string()),
        dir_(fs::path(file_).parent_path()),
        devices_(devices) {}

  Result<ModelFile> read(std::string text) {
    text_ = std::move(text);
    if (!checkText() || !readXml()) return errors_;
    const TiXmlElement& robot = *doc_.RootElement();
    indexNamed(robot, "link", links_);
    indexNamed(robot, "joint", joints_);
    checkJointLinks();
    checkMaterials(robot);
    resolveMeshes();
    readSwarmsimBlock(robot, devices_, out_.model, errors_);
    if (!errors_.empty() || !readUrdf()) return errors_;
    fillModel(robot);
    if (!errors_.empty()) return errors_;
    locateParts();
    return std::move(out_);
  }

 private:
  SourceLocation location(int line = 0, int column = 0) const {
    return SourceLocation{file_, line, column, {}};
  }
  SourceLocation at(const TiXmlBase& node) const { return xmlLocation(file_, node); }
  void error(SourceLocation where, std::string message) {
    errors_.push_back(Diagnostic{std::move(where), std::move(message)});
  }
  void error(const TiXmlBase& node, std::string message) { error(at(node), std::move(message)); }

  // TinyXML trusts a UTF-8 lead byte: a sequence the text's end cuts short
  // sends it reading past the end (found by the robot_model fuzzer).
  bool checkText() {
    const std::size_t bad = std::min(text_.find('\0'), firstMalformedUtf8(text_));
    if (bad == std::string::npos) return true;
    const std::size_t line_start = text_.rfind('\n', bad) + 1;  // npos + 1 is 0
    int column = 1;
    for (std::size_t i = line_start; i < bad; ++column) nextCodePoint(text_, i);
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text_[bad]));
    error(location(1 + static_cast<int>(std::count(text_.begin(), text_.begin() + bad, '\n')),
                   column),
          text_[bad] == '\0'
              ? std::string("a NUL byte: a robot model is XML text")
              : std::string("byte ") + byte + " is not UTF-8, which robot models are written in");
    return false;
  }

  bool readXml() {
    doc_.SetTabSize(1);  // columns count characters, as compilers do
    doc_.Parse(text_.c_str());
    if (doc_.Error()) {
      error(location(doc_.ErrorRow(), doc_.ErrorCol()),
            std::string("XML error: ") + doc_.ErrorDesc());
      return false;
    }
    if (!doc_.RootElement()) {  // a declaration, comments or text only
      error(location(1, 1), "expected a <robot> element, found none");
      return false;
    }
    if (doc_.RootElement()->ValueStr() != "robot") {
      error(*doc_.RootElement(),
            "expected <robot>, found <" + doc_.RootElement()->ValueStr() + ">");
      return false;
    }
    out_.model.file = file_;
    return true;
  }

  // Indexes the named <kind> children of <robot> (links or joints).
  void indexNamed(const TiXmlElement& robot, const std::string& kind,
                  std::map<std::string, const TiXmlElement*>& index) {
    for (const auto* e = robot.FirstChildElement(kind); e; e = e->NextSiblingElement(kind)) {
      const std::string name = e->Attribute("name") ? e->Attribute("name") : "";
      if (name.empty()) {
        error(*e, "<" + kind + "> needs a name");
      } else if (const auto [it, added] = index.emplace(name, e); !added) {
        error(*e, kind + " '" + name + "' is defined twice; first at line " +
                      std::to_string(it->second->Row()));
      }
    }
  }

  void checkJointLinks() {
    for (const auto& [name, joint] : joints_)
      for (const char* end : {"parent", "child"}) {
        const TiXmlElement* e = joint->FirstChildElement(end);
        const char* link = e ? e->Attribute("link") : nullptr;
        if (!link)
          error(e ? *e : *joint, "joint '" + name + "' needs <" + end + " link=\"...\"/>");
        else if (!links_.contains(link))
          error(*e, "joint '" + name + "': " + end + " link '" + link + "' is not defined");
      }
    checkLimits();
    if (errors_.empty()) checkTree();
  }

  // urdfdom refuses these without saying where: a revolute or prismatic
  // joint needs a <limit>, and a <limit> needs its effort and velocity.
  void checkLimits() {
    for (const auto& [name, joint] : joints_) {
      const std::string type = joint->Attribute("type") ? joint->Attribute("type") : "";
      const TiXmlElement* limit = joint->FirstChildElement("limit");
      if (!limit && (type == "revolute" || type == "prismatic")) {
        error(*joint, "joint '" + name + "' is " + type +
                          ": it needs <limit lower=\"...\" upper=\"...\" effort=\"...\" velocity=\"...\"/>");
        continue;
      }
      if (!limit) continue;
      for (const char* attribute : {"effort", "velocity"})
        if (!limit->Attribute(attribute))
          error(*limit, "joint '" + name + "': <limit> needs " + attribute + "=\"...\" (" +
                            (std::string(attribute) == "effort" ? "N m or N, the motor's force" : "rad/s or m/s") +
                            "; URDF requires it)");
    }
  }

  // Links joined into a tree: urdfdom leaks the links of a loop (found by
  // fuzzing, tests/fuzz/corpus/robot_model/joint_loop.urdf).
  void checkTree() {
    std::map<std::string, std::string> parent_joint;  // by child link
    for (const auto& [name, joint] : joints_) {
      const TiXmlElement& child = *joint->FirstChildElement("child");
      const auto [taken, fresh] = parent_joint.emplace(child.Attribute("link"), name);
      if (!fresh)
        error(child, "link '" + taken->first + "' is the child of joints '" + taken->second +
                         "' and '" + name + "'");
    }
    if (!errors_.empty()) return;
    for (const auto& [link, joint] : parent_joint) {
      std::set<std::string> seen{link};
      for (auto up =
               parent_joint.find(joints_.at(joint)->FirstChildElement("parent")->Attribute("link"));
           up != parent_joint.end();
           up = parent_joint.find(
               joints_.at(up->second)->FirstChildElement("parent")->Attribute("link")))
        if (!seen.insert(up->first).second) {
          error(*joints_.at(joint),
                "joint '" + joint + "' closes a loop of links through '" + link + "'");
          return;
        }
    }
  }

  template <class F>
  void forEachVisualAndCollision(F&& f) const {
    for (const auto& [name, link] : links_)
      for (const auto* part = link->FirstChildElement(); part; part = part->NextSiblingElement())
        if (part->ValueStr() == "visual" || part->ValueStr() == "collision") f(*part);
  }

  // urdfdom only warns about a visual naming an undefined material, and
  // draws it grey.
  void checkMaterials(const TiXmlElement& robot) {
    std::set<std::string> defined;
    std::vector<const TiXmlElement*> references;
    const auto classify = [&](const TiXmlElement* material) {
      if (!material || !material->Attribute("name")) return;  // urdfdom reports a nameless one
      if (material->FirstChildElement("color") || material->FirstChildElement("texture"))
        defined.insert(material->Attribute("name"));
      else
        references.push_back(material);
    };
    for (const auto* m = robot.FirstChildElement("material"); m;
         m = m->NextSiblingElement("material"))
      classify(m);
    forEachVisualAndCollision(
        [&](const TiXmlElement& part) { classify(part.FirstChildElement("material")); });
    for (const auto* m : references)
      if (!defined.contains(m->Attribute("name")))
        error(*m, std::string("material '") + m->Attribute("name") + "' is not defined");
  }

  // Resolves every <mesh> of every link's visuals and collisions, so that a
  // missing file is reported at its element.
  void resolveMeshes() {
    forEachVisualAndCollision([&](const TiXmlElement& part) {
      const TiXmlElement* geometry = part.FirstChildElement("geometry");
      const TiXmlElement* mesh = geometry ? geometry->FirstChildElement("mesh") : nullptr;
      if (mesh) resolveMesh(*mesh);
    });
  }

  void resolveMesh(const TiXmlElement& mesh) {
    const std::string uri = mesh.Attribute("filename") ? mesh.Attribute("filename") : "";
    if (uri.empty()) return error(mesh, "<mesh> needs a filename");
    if (mesh_files_.contains(uri)) return;
    auto path = resolveMeshUri(uri, dir_, at(mesh));
    if (!path) return error(path.errors().front().where, path.errors().front().message);
    if (std::error_code ignored; !fs::is_regular_file(*path, ignored))
      return error(mesh, "mesh file '" + uri + "' not found (tried " + path->string() + ")");
    mesh_files_.emplace(uri, MeshFile{*path, at(mesh)});
  }

  // --- urdfdom and the model ---

  bool readUrdf() {
    std::vector<std::string> messages;
    urdf_ = parseUrdf(text_, messages);
    for (const auto& message : messages) error(location(), "urdfdom: " + message);
    return urdf_ != nullptr;
  }

  // Links and joints in file order, not urdfdom's (alphabetical) order.
  void fillModel(const TiXmlElement& robot) {
    out_.model.name = urdf_->getName();
    out_.model.root_link = urdf_->getRoot()->name;
    for (const auto* e = robot.FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
      out_.model.links.push_back(toLink(*urdf_->getLink(e->Attribute("name"))));
      readContact(*e, out_.model.links.back());
    }
    for (const auto* e = robot.FirstChildElement("joint"); e; e = e->NextSiblingElement("joint"))
      out_.model.joints.push_back(toJoint(*urdf_->getJoint(e->Attribute("name"))));
  }

  Link toLink(const urdf::Link& in) {
    Link out;
    out.name = in.name;
    if (const auto& inertial = in.inertial) {
      out.mass = inertial->mass;
      out.inertial_origin = toPose(inertial->origin);
      out.inertia << inertial->ixx, inertial->ixy, inertial->ixz,  //
          inertial->ixy, inertial->iyy, inertial->iyz,             //
          inertial->ixz, inertial->iyz, inertial->izz;
    }
    for (const auto& visual : in.visual_array) {
      Geometry& g = out.visuals.emplace_back();
      g.shape = toShape(*visual->geometry);
      g.origin = toPose(visual->origin);
      if (visual->material) {
        g.material = visual->material->name;
        const auto& c = visual->material->color;
        const float rgba[4] = {c.r, c.g, c.b, c.a};
        std::copy_n(rgba, 4, g.rgba);
      }
    }
    for (const auto& collision : in.collision_array) {
      Geometry& g = out.collisions.emplace_back();
      g.shape = toShape(*collision->geometry);
      g.origin = toPose(collision->origin);
    }
    return out;
  }

  // PyBullet's extension, which urdfdom skips: <contact><lateral_friction
  // value="..."/></contact> in a link.
  void readContact(const TiXmlElement& link, Link& out) {
    const TiXmlElement* contact = link.FirstChildElement("contact");
    const TiXmlElement* friction = contact ? contact->FirstChildElement("lateral_friction") : nullptr;
    if (!friction) return;
    const char* value = friction->Attribute("value");
    const auto number = value ? parseNumber(value) : std::nullopt;
    if (!number || *number < 0)
      return error(*friction, "<lateral_friction> needs value=\"...\", a friction coefficient of 0 or more");
    out.friction = *number;
  }

  Shape toShape(const urdf::Geometry& in) {
    Shape out;
    switch (in.type) {
      case urdf::Geometry::BOX:
        out.box_size = toVec3(static_cast<const urdf::Box&>(in).dim);
        break;
      case urdf::Geometry::SPHERE:
        out.kind = Shape::Kind::sphere;
        out.radius = static_cast<const urdf::Sphere&>(in).radius;
        break;
      case urdf::Geometry::CYLINDER:
        out.kind = Shape::Kind::cylinder;
        out.radius = static_cast<const urdf::Cylinder&>(in).radius;
        out.length = static_cast<const urdf::Cylinder&>(in).length;
        break;
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(in);
        const MeshFile& file = mesh_files_.at(mesh.filename);  // resolved by resolveMeshes()
        out.kind = Shape::Kind::mesh;
        out.mesh_file = file.path.string();
        out.mesh_scale = toVec3(mesh.scale);
        if (auto loaded = loadMesh(file.path, out.mesh_scale, file.where))
          out.mesh = *loaded;
        else
          errors_.push_back(loaded.errors().front());
        break;
      }
    }
    return out;
  }

  // Where each link, joint and link's <inertial> is written, for the
  // derivations' errors.
  void locateParts() {
    for (const auto& [name, link] : links_) {
      out_.links.emplace(name, at(*link));
      if (const TiXmlElement* inertial = link->FirstChildElement("inertial"))
        out_.inertials.emplace(name, at(*inertial));
    }
    for (const auto& [name, joint] : joints_) out_.joints.emplace(name, at(*joint));
  }

  struct MeshFile {
    fs::path path;
    SourceLocation where;  // of the first <mesh> naming it
  };

  std::string file_;
  fs::path dir_;
  const DeviceRegistries& devices_;
  std::string text_;
  TiXmlDocument doc_;
  Diagnostics errors_;
  std::map<std::string, const TiXmlElement*> links_, joints_;  // by name
  std::map<std::string, MeshFile> mesh_files_;                 // by URI as written
  urdf::ModelInterfaceSharedPtr urdf_;
  ModelFile out_;
};

}  // namespace

Result<ModelFile> readModelFile(const std::string& text, const std::string& urdf_path,
                                const DeviceRegistries& devices) {
  return Reader(urdf_path, devices).read(text);
}

}  // namespace swarmsim::robots
