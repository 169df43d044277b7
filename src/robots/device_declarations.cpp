#include "robots/device_declarations.h"

#include <tinyxml.h>

#include <limits>
#include <optional>
#include <type_traits>

namespace swarmsim::robots {
namespace {

class Declarations {
 public:
  Declarations(const DeviceRegistries& devices, RobotModel& model, Diagnostics& errors)
      : devices_(devices), model_(model), errors_(errors) {}

  void read(const TiXmlElement& robot) {
    const TiXmlElement* block = robot.FirstChildElement("swarmsim");
    if (!block) return;
    if (const auto* second = block->NextSiblingElement("swarmsim"))
      error(at(*second),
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

 private:
  SourceLocation at(const TiXmlBase& node, std::string key_path = {}) const {
    return xmlLocation(model_.file, node, std::move(key_path));
  }
  void error(SourceLocation where, std::string message) {
    errors_.push_back(Diagnostic{std::move(where), std::move(message)});
  }

  // <power idle="W" motor_efficiency="0..1"/>: what the robot spends
  // besides flying (docs/physics.md, "Energy").
  void readPower(const TiXmlElement& e) {
    if (const auto* second = e.NextSiblingElement("power"))
      error(at(*second, "swarmsim/power"),
            "a second <power>; the first is at line " + std::to_string(e.Row()));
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
        error(at(e, key),
              "unknown attribute '" + a->NameTStr() + "'; valid: idle, motor_efficiency");
      }
    }
  }

  template <class Registry>
  void declare(const TiXmlElement& e, const Registry& registry,
               std::vector<DeviceDeclaration>& out) {
    const std::string path = "swarmsim/" + e.ValueStr() + "[" + std::to_string(out.size()) + "]";
    DeviceDeclaration& device = out.emplace_back();
    device.where = at(e, path);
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
      const std::string first =
          " (the first is at line " + std::to_string(earlier.where.line) + ")";
      if (type.one_per.empty())
        return error(attribute(device, "type"),
                     "a second <" + element + " type=\"" + device.type + "\">" + first +
                         "; a robot has at most one, as the second would overwrite the first's " +
                         (element == "sensor" ? "readings" : "commands"));
      const std::string value = declaredValue(device, type, type.one_per);
      if (declaredValue(earlier, type, type.one_per) == value)
        return error(attribute(device, type.one_per),
                     "a second <" + element + " type=\"" + device.type + "\"> with " +
                         type.one_per + " \"" + value + "\"" + first + "; each must have its own " +
                         type.one_per);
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

  const DeviceRegistries& devices_;
  RobotModel& model_;
  Diagnostics& errors_;
};

}  // namespace

SourceLocation xmlLocation(const std::string& file, const TiXmlBase& node, std::string key_path) {
  return SourceLocation{file, node.Row(), node.Column(), std::move(key_path)};
}

void readSwarmsimBlock(const TiXmlElement& robot, const DeviceRegistries& devices,
                       RobotModel& model, Diagnostics& errors) {
  Declarations(devices, model, errors).read(robot);
}

SourceLocation attribute(const DeviceDeclaration& device, const std::string& name) {
  SourceLocation where = device.where;
  where.key_path += "." + name;
  return where;
}

}  // namespace swarmsim::robots
