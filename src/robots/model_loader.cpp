// Loading a robot model in three passes over one file: TinyXML for syntax,
// locations, the checks urdfdom cannot locate and the <swarmsim> block;
// urdfdom for links and joints; assimp for meshes. Then the body (wheeled,
// flying or climbing) is derived from the result.
#include "robots/model_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>
#include <type_traits>

#include "common/utf8.h"

namespace swarmsim::robots {
namespace {

namespace fs = std::filesystem;

Diagnostic located(SourceLocation where, std::string message) {
  return Diagnostic{std::move(where), std::move(message)};
}

// --- Mesh files ---

// The file a mesh URI names: a path relative to the URDF's directory,
// file:///absolute/path, or package://pkg/rest with `pkg` the nearest
// directory of that name beside the URDF's directory or one of its ancestors.
Result<fs::path> resolveMeshUri(const std::string& uri, const fs::path& urdf_dir,
                                const SourceLocation& where) {
  const std::string file_scheme = "file://", package_scheme = "package://";
  if (uri.starts_with(package_scheme)) {
    const std::string rest = uri.substr(package_scheme.size());
    const std::string package = rest.substr(0, rest.find('/'));
    const std::string inside = rest.size() > package.size() ? rest.substr(package.size() + 1) : "";
    for (fs::path dir = urdf_dir;; dir = dir.parent_path()) {
      // error_code: a path the system refuses (too long) is just not there.
      if (std::error_code ignored; fs::is_directory(dir / package, ignored))
        return (dir / package / inside).lexically_normal();
      if (dir == dir.parent_path()) break;
    }
    return located(where, "mesh '" + uri + "': no directory '" + package + "' in " +
                              urdf_dir.string() + " or any directory above it");
  }
  std::string path = uri;
  if (uri.starts_with(file_scheme))
    path = uri.substr(file_scheme.size());
  else if (uri.find("://") != std::string::npos)
    return located(
        where, "mesh '" + uri + "': unsupported URI scheme (use a path, file:// or package://)");
  return (urdf_dir / path).lexically_normal();  // an absolute path replaces urdf_dir
}

Result<std::shared_ptr<const Mesh>> importMesh(const fs::path& path, const Vec3& scale,
                                               const SourceLocation& where) {
  Assimp::Importer importer;
  // Normals dropped so that identical positions join: we keep positions only.
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_Triangulate | aiProcess_DropNormals |
                         aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    return located(where, "cannot load mesh " + path.string() + ": " + importer.GetErrorString());
  auto mesh = std::make_shared<Mesh>();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& part = *scene->mMeshes[m];
    const auto first = static_cast<std::uint32_t>(mesh->vertices.size());
    for (unsigned v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D& p = part.mVertices[v];
      mesh->vertices.push_back((Vec3(p.x, p.y, p.z).cwiseProduct(scale)).cast<float>());
    }
    for (unsigned f = 0; f < part.mNumFaces; ++f)
      if (part.mFaces[f].mNumIndices == 3)  // lines and points are not surfaces
        for (unsigned i = 0; i < 3; ++i)
          mesh->indices.push_back(first + part.mFaces[f].mIndices[i]);
  }
  if (mesh->indices.empty()) return located(where, "mesh " + path.string() + " has no triangles");
  return std::shared_ptr<const Mesh>(std::move(mesh));
}

// Every model and run shares one copy of each mesh file at each scale:
// assimp's OBJ import alone costs about 40 ms.
Result<std::shared_ptr<const Mesh>> cachedMesh(const fs::path& path, const Vec3& scale,
                                               const SourceLocation& where) {
  static std::mutex mutex;
  static std::map<std::tuple<std::string, double, double, double>, std::shared_ptr<const Mesh>>
      cache;
  const std::lock_guard lock(mutex);
  const auto key = std::make_tuple(path.string(), scale.x(), scale.y(), scale.z());
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  auto mesh = importMesh(path, scale, where);
  if (mesh) cache.emplace(key, *mesh);
  return mesh;
}

// --- urdfdom ---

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

// A unit vector as "(x y z)", to a millionth: a turned axis reads (0 1 0),
// not (6.123233996e-17 1 0).
std::string formatDirection(const Vec3& v) {
  const auto rounded = [](double x) { return formatNumber(std::round(x * 1e6) / 1e6 + 0.0); };
  return "(" + rounded(v.x()) + " " + rounded(v.y()) + " " + rounded(v.z()) + ")";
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
  return out;
}

// The cylinder or box among `geometries` with the largest volume, or nullptr.
const Geometry* largest(const std::vector<Geometry>& geometries, Shape::Kind kind) {
  assert(kind == Shape::Kind::cylinder || kind == Shape::Kind::box);
  const Geometry* best = nullptr;
  const auto volume = [](const Geometry& g) {
    return g.shape.kind == Shape::Kind::box ? g.shape.box_size.prod()
                                            : g.shape.radius * g.shape.radius * g.shape.length;
  };
  for (const auto& g : geometries)
    if (g.shape.kind == kind && (!best || volume(g) > volume(*best))) best = &g;
  return best;
}

// What the body model needs from one wheel; both wheels must agree.
struct WheelSpec {
  double radius, width, mass, effort;
  double velocity;  // rad/s, the motor's no-load speed; 0 = not given
  friend bool operator==(const WheelSpec&, const WheelSpec&) = default;
};

struct Wheel {
  WheelSpec spec;
  Vec3 position;  // of the joint, in the root link frame
};

// Devices that read or drive a flying body's parts.
const std::set<std::string> kFlightDevices = {"altimeter", "optical_flow", "battery",
                                              "ceiling_magnet"};
// Devices that read or drive a climbing body's parts.
const std::set<std::string> kClimbingDevices = {"rope", "fans", "arms", "arm_encoders"};
// What a robot moves with: one of these at most.
const std::vector<std::string> kLocomotion = {"differential_drive", "flight", "rope_launcher"};

// What a one-body model (flying, climbing) takes from the root link's
// <inertial>: the centre of mass's height and the principal moments.
struct RigidMass {
  double centre_height;
  Vec3 inertia;  // kg m^2, about the centre of mass, along the body's axes
};

// What the arms model needs from one arm; both arms must agree, mirrored.
struct ArmSide {
  Vec3 hand;                  // the hand's centre in the root frame, the arm at 0
  double lower, upper;        // m, the arm joint's limits
  double speed, force;        // the arm joint's motor: m/s, N
  double hand_speed, hand_torque;  // the hand joint's motor: rad/s, N m
  double hand_mass;
  Vec3 hand_size;
  friend bool operator==(const ArmSide&, const ArmSide&) = default;
};

// --- The loader ---

class Loader {
 public:
  Loader(const std::string& urdf_path, const DeviceRegistries& devices)
      : file_(fs::absolute(urdf_path).lexically_normal().string()),
        dir_(fs::path(file_).parent_path()),
        devices_(devices) {}

  Result<RobotModel> load() {
    std::ifstream in(file_);
    if (!in) {
      error(location(), "cannot read the robot model file");
      return errors_;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return load(text.str());
  }

  Result<RobotModel> load(std::string text) {
    text_ = std::move(text);
    if (!checkText() || !readXml()) return errors_;
    const TiXmlElement& robot = *doc_.RootElement();
    indexNamed(robot, "link", links_);
    indexNamed(robot, "joint", joints_);
    checkJointLinks();
    checkMaterials(robot);
    resolveMeshes();
    readSwarmsimBlock(robot);
    if (!errors_.empty() || !readUrdf()) return failure();
    fillModel(robot);
    if (errors_.empty()) deriveBody();
    if (!errors_.empty()) return failure();
    return std::move(model_);
  }

 private:
  SourceLocation location(int line = 0, int column = 0, std::string key_path = {}) const {
    return SourceLocation{file_, line, column, std::move(key_path)};
  }
  SourceLocation at(const TiXmlBase& node, std::string key_path = {}) const {
    return location(node.Row(), node.Column(), std::move(key_path));
  }
  void error(SourceLocation where, std::string message) {
    errors_.push_back(located(std::move(where), std::move(message)));
  }
  void error(const TiXmlBase& node, std::string message) { error(at(node), std::move(message)); }

  Diagnostics failure() {
    std::stable_sort(errors_.begin(), errors_.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return std::tie(a.where.line, a.where.column) < std::tie(b.where.line, b.where.column);
    });
    return std::move(errors_);
  }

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
    error(location(1 + static_cast<int>(std::count(text_.begin(), text_.begin() + bad, '\n')), column),
          text_[bad] == '\0' ? std::string("a NUL byte: a robot model is XML text")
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
    model_.file = file_;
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
    if (errors_.empty()) checkTree();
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
      for (auto up = parent_joint.find(joints_.at(joint)->FirstChildElement("parent")->Attribute("link"));
           up != parent_joint.end();
           up = parent_joint.find(joints_.at(up->second)->FirstChildElement("parent")->Attribute("link")))
        if (!seen.insert(up->first).second) {
          error(*joints_.at(joint), "joint '" + joint + "' closes a loop of links through '" + link + "'");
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

  // --- The <swarmsim> block ---

  void readSwarmsimBlock(const TiXmlElement& robot) {
    const TiXmlElement* block = robot.FirstChildElement("swarmsim");
    if (!block) return;
    if (const auto* second = block->NextSiblingElement("swarmsim"))
      error(*second,
            "a second <swarmsim> block; the first is at line " + std::to_string(block->Row()));
    for (const auto* e = block->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (e->ValueStr() == "sensor")
        declare(*e, devices_.sensors, model_.sensors);
      else if (e->ValueStr() == "actuator")
        declare(*e, devices_.actuators, model_.actuators);
      else if (e->ValueStr() == "power")
        readPower(*e);
      else
        error(at(*e, "swarmsim/" + e->ValueStr()),
              "unknown element <" + e->ValueStr() + ">; valid: sensor, actuator, power");
    }
  }

  // <power idle="W" motor_efficiency="0..1"/>: what the robot spends
  // besides flying (docs/physics.md, "Energy").
  void readPower(const TiXmlElement& e) {
    if (const auto* second = e.NextSiblingElement("power"))
      error(at(*second, "swarmsim/power"), "a second <power>; the first is at line " + std::to_string(e.Row()));
    world::PowerSpec& power = model_.body.power;
    for (const auto* a = e.FirstAttribute(); a; a = a->Next()) {
      const std::string key = "swarmsim/power." + a->NameTStr();
      const std::optional<double> value = parseNumber(a->ValueStr());
      if (a->NameTStr() == "idle") {
        if (value && *value >= 0)
          power.idle = *value;
        else
          error(at(e, key), "idle: '" + a->ValueStr() + "' is not a power in W (0 or more)");
      } else if (a->NameTStr() == "motor_efficiency") {
        if (value && *value > 0 && *value <= 1)
          power.motor_efficiency = *value;
        else
          error(at(e, key), "motor_efficiency: '" + a->ValueStr() + "' is not a share in (0, 1]");
      } else {
        error(at(e, key), "unknown attribute '" + a->NameTStr() + "'; valid: idle, motor_efficiency");
      }
    }
  }

  template <class Registry>
  void declare(const TiXmlElement& e, const Registry& registry,
               std::vector<DeviceDeclaration>& out) {
    const std::string path = "swarmsim/" + e.ValueStr() + "[" + std::to_string(out.size()) + "]";
    DeviceDeclaration& device = out.emplace_back(DeviceDeclaration{{}, {}, at(e, path)});
    constexpr bool kSensor = std::is_same_v<Registry, SensorRegistry>;
    for (const auto* a = e.FirstAttribute(); a; a = a->Next()) {
      if (a->NameTStr() == "type")
        device.type = a->ValueStr();
      else if (kSensor && a->NameTStr() == "noise")
        device.noise = sensorNoise(device, a->ValueStr());
      else
        device.params.push_back(ParamEntry{a->NameTStr(), a->ValueStr()});
    }
    const auto* type = registry.find(device.type);
    if (!type) {
      const std::string problem =
          device.type.empty() ? "needs a type" : "unknown type '" + device.type + "'";
      return error(attribute(device, "type"), "<" + e.ValueStr() + "> " + problem +
                                                  "; valid: " + joinNames(registry.names(), ", "));
    }
    for (const auto& problem : type->check(device.params))
      error(attribute(device, device.params[problem.entry].key),
            device.type + ": " + problem.message);
    refuseTwin(e.ValueStr(), *type, out);
  }

  // The value a declaration gives `param`, or the type's default.
  template <class Type>
  static std::string valueOf(const DeviceDeclaration& device, const Type& type,
                             const std::string& param) {
    for (const ParamEntry& entry : device.params)
      if (entry.key == param) return entry.text;
    for (const ParamInfo& info : type.params)
      if (info.name == param) return info.default_text;
    return {};
  }

  // Two devices of one type would write the same readings or commands, the
  // second silently overwriting the first: refused, unless the type allows
  // several that differ in one parameter (the hand-bot's cameras, by mount).
  template <class Type>
  void refuseTwin(const std::string& element, const Type& type,
                  const std::vector<DeviceDeclaration>& declared) {
    const DeviceDeclaration& device = declared.back();
    for (std::size_t k = 0; k + 1 < declared.size(); ++k) {
      const DeviceDeclaration& earlier = declared[k];
      if (earlier.type != device.type) continue;
      const std::string first = " (the first is at line " + std::to_string(earlier.where.line) + ")";
      if (type.one_per.empty())
        return error(attribute(device, "type"),
                     "a second <" + element + " type=\"" + device.type + "\">" + first +
                         "; a robot has at most one, as the second would overwrite the first's " +
                         (element == "sensor" ? "readings" : "commands"));
      const std::string value = valueOf(device, type, type.one_per);
      if (valueOf(earlier, type, type.one_per) == value)
        return error(attribute(device, type.one_per),
                     "a second <" + element + " type=\"" + device.type + "\"> with " + type.one_per +
                         " \"" + value + "\"" + first + "; each must have its own " + type.one_per);
    }
  }

  // A sensor's own noise: a share in [0, 1]; NaN when malformed (reported).
  double sensorNoise(const DeviceDeclaration& device, const std::string& text) {
    const std::optional<double> noise = parseNumber(text);
    if (noise && *noise >= 0 && *noise <= 1) return *noise;
    error(attribute(device, "noise"),
          "noise: '" + text + "' is not a relative noise in [0, 1] (0.01 is +/-1 %)");
    return std::numeric_limits<double>::quiet_NaN();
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
    model_.name = urdf_->getName();
    model_.root_link = urdf_->getRoot()->name;
    for (const auto* e = robot.FirstChildElement("link"); e; e = e->NextSiblingElement("link"))
      model_.links.push_back(toLink(*urdf_->getLink(e->Attribute("name"))));
    for (const auto* e = robot.FirstChildElement("joint"); e; e = e->NextSiblingElement("joint"))
      model_.joints.push_back(toJoint(*urdf_->getJoint(e->Attribute("name"))));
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
        if (auto loaded = cachedMesh(file.path, out.mesh_scale, file.where))
          out.mesh = *loaded;
        else
          errors_.push_back(loaded.errors().front());
        break;
      }
    }
    return out;
  }

  // --- The body ---

  void deriveBody() {
    world::BodySpec& body = model_.body;
    body.mass = 0;
    for (const auto& link : model_.links) body.mass += link.mass;
    const Geometry* footprint =
        largest(model_.link(model_.root_link)->collisions, Shape::Kind::cylinder);
    if (footprint) {
      body.radius = footprint->shape.radius;
      // The root frame is on the floor, so the cylinder's top is the height.
      body.height = footprint->origin.position.z() + footprint->shape.length / 2;
    }
    deriveGripping();
    requireBody(kFlightDevices, "flight", "a flying body");
    requireBody(kClimbingDevices, "rope_launcher", "a climbing body");
    needsActuator("ceiling_magnet", "ceiling_magnet");
    needsActuator("arm_encoders", "arms");
    needsActuator("arm_camera", "arms");
    if (!oneLocomotion()) return;
    deriveFlight();
    deriveClimbing(footprint);
    const auto* drive = declared(model_.actuators, "differential_drive");
    if (!drive) return;
    if (!footprint)
      return error(*links_.at(model_.root_link),
                   "root link '" + model_.root_link +
                       "' needs a collision cylinder: the body of the differential_drive");
    deriveWheels(*drive);
  }

  static const DeviceDeclaration* declared(const std::vector<DeviceDeclaration>& devices,
                                           std::string_view type) {
    const auto it = std::find_if(devices.begin(), devices.end(),
                                 [&](const auto& d) { return d.type == type; });
    return it == devices.end() ? nullptr : &*it;
  }

  // The gripper and the ring are parts of the body: the world makes the
  // grips, the devices only drive and read them.
  void deriveGripping() {
    world::BodySpec& body = model_.body;
    if (const auto* ring = declared(model_.sensors, "grippable_ring"))
      body.ring = grippableRing(ring->params);
    needsActuator("gripper", "gripper");
    const auto* gripper = declared(model_.actuators, "gripper");
    if (!gripper) return;
    body.gripper = gripperSpec(gripper->params);
    if (body.gripper.reach <= body.radius)
      error(attribute(*gripper, "reach"),
            "gripper: the jaw at " + formatNumber(body.gripper.reach) +
                " m from the axis is inside the body's " + formatNumber(body.radius) + " m radius");
    if (body.gripper.height > body.height)
      error(attribute(*gripper, "height"),
            "gripper: the jaw at " + formatNumber(body.gripper.height) +
                " m is above the body's top at " + formatNumber(body.height) + " m");
  }

  // Parts of a flying or climbing body need the actuator that makes the
  // body one.
  void requireBody(const std::set<std::string>& parts, const std::string& maker,
                   const std::string& body) {
    if (declared(model_.actuators, maker)) return;
    for (const auto* devices : {&model_.sensors, &model_.actuators})
      for (const auto& device : *devices)
        if (parts.contains(device.type))
          error(device.where, device.type + " needs <actuator type=\"" + maker +
                                  "\">: it is part of " + body);
  }

  // A sensor that reads what an actuator declares.
  void needsActuator(const std::string& sensor, const std::string& actuator) {
    if (const auto* reader = declared(model_.sensors, sensor);
        reader && !declared(model_.actuators, actuator))
      error(reader->where, "the " + sensor + " sensor needs <actuator type=\"" + actuator +
                               "\"> to read");
  }

  // A robot drives, flies or climbs: the second of those declared is an error.
  bool oneLocomotion() {
    const DeviceDeclaration* first = nullptr;
    for (const auto& device : model_.actuators) {
      if (std::find(kLocomotion.begin(), kLocomotion.end(), device.type) == kLocomotion.end())
        continue;
      if (first) {
        error(device.where, device.type + ": a robot either drives, flies or climbs; this one "
                                          "also declares " + first->type);
        return false;
      }
      first = &device;
    }
    return true;
  }

  // A flying body: the flight and ceiling_magnet declarations, and the root
  // link's inertia about its centre of mass (the flight model is one rigid
  // body; other links add their mass only).
  void deriveFlight() {
    const auto* flight = declared(model_.actuators, "flight");
    if (!flight) return;
    world::FlightSpec& spec = model_.body.flight;
    spec = flightSpec(flight->params);
    if (const auto* magnet = declared(model_.actuators, "ceiling_magnet"))
      ceilingMagnet(magnet->params, spec);
    if (const auto mass = rigidMass("flight", "flying body")) {
      spec.inertia = mass->inertia;
      spec.centre_height = mass->centre_height;
    }
  }

  // The root link's <inertial> turned into the body's axes, for the one
  // rigid body that `device` makes the robot; nullopt after an error.
  std::optional<RigidMass> rigidMass(const std::string& device, const std::string& body) {
    const Link& root = *model_.link(model_.root_link);
    const Eigen::Matrix3d turn = root.inertial_origin.orientation.toRotationMatrix();
    const Eigen::Matrix3d inertia = turn * root.inertia * turn.transpose();  // in the body's axes
    const TiXmlElement& link = *links_.at(model_.root_link);
    const TiXmlElement* inertial = link.FirstChildElement("inertial");
    if (!(inertia.diagonal().minCoeff() > 0)) {
      error(inertial ? *inertial : link, device + ": root link '" + root.name +
                                             "' needs an <inertial> with positive moments: the " +
                                             body + "'s");
      return std::nullopt;
    }
    const double product = std::max({std::abs(inertia(0, 1)), std::abs(inertia(0, 2)),
                                     std::abs(inertia(1, 2))});
    if (product > 0.01 * inertia.diagonal().maxCoeff()) {
      error(*inertial, device + ": root link '" + root.name + "' has a product of inertia of " +
                           formatNumber(product) + " kg m^2; the " + body +
                           " needs its principal axes along the body's axes");
      return std::nullopt;
    }
    return RigidMass{root.inertial_origin.position.z(), inertia.diagonal()};
  }

  // A climbing body: the rope_launcher, fans and arms declarations, the
  // root link's inertia about its centre of mass, and its shape: a round
  // base (`base`, the footprint) from the floor up, under a box-shaped upper
  // body.
  void deriveClimbing(const Geometry* base) {
    const auto* launcher = declared(model_.actuators, "rope_launcher");
    if (!launcher) return;
    world::BodySpec& body = model_.body;
    world::ClimbingSpec& spec = body.climbing;
    spec = climbingSpec(launcher->params);
    if (const auto* fans = declared(model_.actuators, "fans"))
      climbingFans(fans->params, spec);
    else
      spec.fan_torque = 0;  // no fans turn it
    if (const auto mass = rigidMass("rope_launcher", "climbing body")) {
      spec.inertia = mass->inertia;
      spec.centre_height = mass->centre_height;
    }
    const Geometry* upper = largest(model_.link(model_.root_link)->collisions, Shape::Kind::box);
    constexpr double kFit = 1e-3;  // m
    if (!base || !upper || std::abs(base->origin.position.z() - base->shape.length / 2) > kFit ||
        upper->origin.position.head<2>().norm() > kFit ||
        !upper->origin.orientation.isApprox(Eigen::Quaterniond::Identity()) ||
        std::abs(upper->origin.position.z() - upper->shape.box_size.z() / 2 - body.height) > kFit)
      return error(*links_.at(model_.root_link),
                   "rope_launcher: root link '" + model_.root_link +
                       "' needs the climbing body's collision shapes: a cylinder from the floor "
                       "up (the base) and an upright box centred on its axis standing on it (the "
                       "upper body)");
    spec.base_height = body.height;  // the base's top, from the footprint
    spec.body_depth = upper->shape.box_size.x();
    spec.body_width = upper->shape.box_size.y();
    body.height = upper->origin.position.z() + upper->shape.box_size.z() / 2;
    if (const auto* arms = declared(model_.actuators, "arms")) deriveArms(*arms);
  }

  // The arms: the claws from the declaration, the rest from the joints it
  // names: a revolute nose, prismatic arms on the nose's link, revolute or
  // continuous hands on the arms' links, all about or along the body's
  // forward axis (x). Their limits are the motors' ranges, speeds and forces.
  void deriveArms(const DeviceDeclaration& arms) {
    using Kind = Joint::Kind;
    const Joint* nose = armJoint(arms, "nose_joint", {Kind::revolute}, "revolute");
    const Joint* left_arm = armJoint(arms, "left_arm_joint", {Kind::prismatic}, "prismatic");
    const Joint* right_arm = armJoint(arms, "right_arm_joint", {Kind::prismatic}, "prismatic");
    const Joint* left_hand = armJoint(arms, "left_hand_joint", {Kind::revolute, Kind::continuous},
                                      "revolute or continuous");
    const Joint* right_hand = armJoint(arms, "right_hand_joint",
                                       {Kind::revolute, Kind::continuous}, "revolute or continuous");
    if (!nose || !left_arm || !right_arm || !left_hand || !right_hand) return;
    // All four are checked, so that every joint out of place is reported.
    const bool hung[] = {hangsFrom(*left_arm, *nose, "the nose's"),
                         hangsFrom(*right_arm, *nose, "the nose's"),
                         hangsFrom(*left_hand, *left_arm, "its arm's"),
                         hangsFrom(*right_hand, *right_arm, "its arm's")};
    if (!std::ranges::all_of(hung, [](bool h) { return h; })) return;
    if (!(nose->upper > 0) || nose->lower != -nose->upper)
      return error(*joints_.at(nose->name),
                   "arms: the nose joint '" + nose->name +
                       "' needs limits lower = -upper: the nose turns as far either way");
    const auto left = armSide(*left_arm, *left_hand);
    const auto right = armSide(*right_arm, *right_hand);
    if (!left || !right) return;
    ArmSide mirrored = *right;
    mirrored.hand.y() = -mirrored.hand.y();
    if (!(*left == mirrored))
      return error(attribute(arms, "right_arm_joint"),
                   "arms: the two arms differ (joint limits, hand mass or collision box, or "
                   "places not mirrored about the body's axis); the arms model needs identical "
                   "arms");
    if (!(left->hand.y() > 0))
      return error(attribute(arms, "left_arm_joint"),
                   "arms: the left hand is at y = " + formatNumber(left->hand.y()) +
                       " m; it must be on the body's left (y > 0)");
    const double nose_height = poseInRoot(*nose).translation().z();
    if (std::abs(left->hand.z() - nose_height) > 1e-6)
      return error(*joints_.at(left_hand->name),
                   "arms: the hands' centres are at " + formatNumber(left->hand.z()) +
                       " m; the arms model puts them at the nose's height, " +
                       formatNumber(nose_height) + " m");
    world::ArmsSpec& spec = model_.body.climbing.arms;
    spec = armsSpec(arms.params);
    spec.nose_height = nose_height;
    spec.arm_spacing = 2 * left->hand.y();
    spec.min_reach = left->hand.x() + left->lower;
    spec.max_reach = left->hand.x() + left->upper;
    spec.nose_range = nose->upper;
    spec.nose_speed = nose->velocity;
    spec.nose_torque = nose->effort;
    spec.arm_speed = left->speed;
    spec.arm_force = left->force;
    spec.hand_speed = left->hand_speed;
    spec.hand_torque = left->hand_torque;
    spec.hand_mass = left->hand_mass;
    spec.hand_size = left->hand_size;
    // The arms model mounts the nose's axis at the upper body's front face
    // and moves the hands by their centres, all with the body's axes.
    const double front = model_.body.climbing.body_depth / 2;
    model_.moving_links = {movingLink(*nose, Vec3(front, 0, nose_height)),
                           movingLink(*left_hand, left->hand),
                           movingLink(*right_hand, right->hand)};
  }

  // `joint`'s child link, which the world moves with a frame whose origin
  // is `origin` (root frame, every joint at 0), its axes the body's.
  MovingLink movingLink(const Joint& joint, const Vec3& origin) const {
    const Eigen::Isometry3d frame = poseInRoot(joint).inverse() * Eigen::Translation3d(origin);
    return {joint.child, {frame.translation(), Eigen::Quaterniond(frame.linear())}};
  }

  // The joint the arms declaration names under `key`, of one of `kinds`, with
  // its axis along the body's x and its motor's limits; nullptr after an
  // error.
  const Joint* armJoint(const DeviceDeclaration& arms, const std::string& key,
                        std::initializer_list<Joint::Kind> kinds, const std::string& kind_names) {
    const std::string name = actuatorParam(arms, key);
    const Joint* joint = model_.joint(name);
    if (!joint) {
      error(attribute(arms, key), name.empty()
                                      ? "arms needs " + key + ": the URDF joint it drives"
                                      : "arms: no joint named '" + name + "' (" + key + ")");
      return nullptr;
    }
    const TiXmlElement& element = *joints_.at(name);
    if (std::find(kinds.begin(), kinds.end(), joint->kind) == kinds.end()) {
      error(element, "arms: joint '" + name + "' (" + key + ") must be " + kind_names);
      return nullptr;
    }
    const Vec3 axis = poseInRoot(*joint).linear() * joint->axis.normalized();
    if (!(axis.dot(Vec3::UnitX()) > 1 - 1e-6)) {
      error(element, "arms: joint '" + name + "' has its axis along " + formatDirection(axis) +
                         " in the body's frame; the arms model needs it along x (1 0 0)");
      return nullptr;
    }
    if (!(joint->effort > 0 && joint->velocity > 0)) {
      error(element, "arms: joint '" + name +
                         "' needs <limit effort=\"...\" velocity=\"...\">: its motor's force "
                         "or torque, and speed");
      return nullptr;
    }
    return joint;
  }

  // True when `joint` hangs from `parent`'s child link (`whose` names it).
  bool hangsFrom(const Joint& joint, const Joint& parent, const std::string& whose) {
    if (joint.parent == parent.child) return true;
    error(*joints_.at(joint.name), "arms: joint '" + joint.name + "' must hang from " + whose +
                                       " link '" + parent.child + "', not '" + joint.parent + "'");
    return false;
  }

  // One arm's joints and hand, to compare with the other's; nullopt after an
  // error.
  std::optional<ArmSide> armSide(const Joint& arm, const Joint& hand) {
    const Link& link = *model_.link(hand.child);
    const Geometry* box = largest(link.collisions, Shape::Kind::box);
    if (!box || !(link.mass > 0)) {
      error(*links_.at(link.name),
            "arms: hand link '" + link.name + "' needs a collision box and a mass: the hand");
      return std::nullopt;
    }
    return ArmSide{poseInRoot(hand) * box->origin.position,
                   arm.lower,
                   arm.upper,
                   arm.velocity,
                   arm.effort,
                   hand.velocity,
                   hand.effort,
                   link.mass,
                   box->shape.box_size};
  }

  void deriveWheels(const DeviceDeclaration& drive) {
    if (actuatorParam(drive, "left_joint") == actuatorParam(drive, "right_joint"))
      return error(attribute(drive, "right_joint"),
                   "differential_drive: left and right wheel are the same joint");
    const auto left = wheel(drive, "left_joint");
    const auto right = wheel(drive, "right_joint");
    if (!left || !right) return;
    if (!(left->spec == right->spec))
      return error(
          attribute(drive, "right_joint"),
          "differential_drive: the two wheels differ (collision cylinder, mass, effort or velocity); "
          "the body model needs identical wheels");
    world::BodySpec& body = model_.body;
    body.wheel_radius = left->spec.radius;
    body.wheel_width = left->spec.width;
    body.wheel_mass = left->spec.mass;
    body.max_wheel_torque = left->spec.effort;
    body.wheel_separation = (left->position - right->position).norm();
    if (const auto max_speed = parseNumber(actuatorParam(drive, "max_speed")))
      body.max_wheel_speed = *max_speed;
    else
      error(attribute(drive, "max_speed"), "differential_drive needs max_speed (m/s)");
    // The joint's velocity limit is the motor's no-load speed: its torque
    // falls to 0 there. None given: an ideal motor, full torque at any speed.
    if (left->spec.velocity > 0) {
      body.no_load_wheel_speed = left->spec.velocity * body.wheel_radius;
      if (body.no_load_wheel_speed <= body.max_wheel_speed)
        error(*joints_.at(actuatorParam(drive, "left_joint")),
              "wheel joint velocity " + formatNumber(left->spec.velocity) +
                  " rad/s (the motor's no-load speed) must exceed max_speed / wheel radius = " +
                  formatNumber(body.max_wheel_speed / body.wheel_radius) + " rad/s");
    }
    checkBody(drive);
  }

  // What both levels of detail need of a wheeled body to be physical.
  void checkBody(const DeviceDeclaration& drive) {
    const world::BodySpec& b = model_.body;
    if (b.wheel_separation < 1e-3)
      return error(attribute(drive, "right_joint"),
                   "differential_drive: the wheels are " + formatNumber(b.wheel_separation) +
                       " m apart; they need to be apart to steer");
    if (b.wheel_separation / 2 + b.wheel_width / 2 > b.radius)
      error(attribute(drive, "right_joint"),
            "differential_drive: the wheels reach " +
                formatNumber(b.wheel_separation / 2 + b.wheel_width / 2) +
                " m from the centre, outside the body's " + formatNumber(b.radius) + " m radius");
    if (b.height <= b.wheel_radius)
      error(attribute(drive, "right_joint"),
            "differential_drive: the body is no taller than its wheels' radius");
  }

  std::optional<Wheel> wheel(const DeviceDeclaration& drive, const std::string& key_name) {
    const std::string name = actuatorParam(drive, key_name);
    const Joint* joint = model_.joint(name);
    if (!joint) {
      error(attribute(drive, key_name), "differential_drive: no joint named '" + name + "'");
      return std::nullopt;
    }
    const TiXmlElement& joint_element = *joints_.at(name);
    if (joint->kind != Joint::Kind::continuous && joint->kind != Joint::Kind::revolute) {
      error(joint_element, "wheel joint '" + name + "' must be continuous or revolute");
      return std::nullopt;
    }
    if (joint->effort <= 0) {
      error(joint_element,
            "wheel joint '" + name + "' needs <limit effort=\"...\"> (N m): the motor torque");
      return std::nullopt;
    }
    const Link& link = *model_.link(joint->child);
    const Geometry* tyre = largest(link.collisions, Shape::Kind::cylinder);
    if (!tyre) {
      error(*links_.at(link.name), "wheel link '" + link.name + "' needs a collision cylinder");
      return std::nullopt;
    }
    return Wheel{{tyre->shape.radius, tyre->shape.length, link.mass, joint->effort, joint->velocity},
                 poseInRoot(*joint).translation()};
  }

  // The joint's frame in the root link frame, through any intermediate links
  // (every joint at 0).
  Eigen::Isometry3d poseInRoot(const Joint& joint) const {
    Eigen::Isometry3d pose = joint.origin.isometry();
    for (std::string link = joint.parent; link != model_.root_link;) {
      const auto up = std::find_if(model_.joints.begin(), model_.joints.end(),
                                   [&](const Joint& j) { return j.child == link; });
      assert(up != model_.joints.end());  // urdfdom built the tree
      pose = up->origin.isometry() * pose;
      link = up->parent;
    }
    return pose;
  }

  // The actuator's attribute as written, or the registry's default for it.
  std::string actuatorParam(const DeviceDeclaration& device, const std::string& name) const {
    for (const auto& p : device.params)
      if (p.key == name) return p.text;
    for (const auto& info : devices_.actuators.find(device.type)->params)
      if (info.name == name) return info.default_text;
    return "";
  }

  static SourceLocation attribute(const DeviceDeclaration& device, const std::string& name) {
    SourceLocation where = device.where;
    where.key_path += "." + name;
    return where;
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
  RobotModel model_;
};

}  // namespace

Result<RobotModel> loadRobotModel(const std::string& urdf_path, const DeviceRegistries& devices) {
  return Loader(urdf_path, devices).load();
}

Result<RobotModel> loadRobotModelText(const std::string& text, const std::string& urdf_path,
                                      const DeviceRegistries& devices) {
  return Loader(urdf_path, devices).load(text);
}

}  // namespace swarmsim::robots
