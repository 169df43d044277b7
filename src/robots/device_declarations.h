#pragma once
// The <swarmsim> block of a robot model: the sensors and actuators it
// declares, each checked against its type's registration, and its power.
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "robots/device.h"
#include "robots/robot_model.h"

class TiXmlBase;
class TiXmlElement;

namespace swarmsim::robots {

// Where `node` is written in `file`, naming `key_path`.
SourceLocation xmlLocation(const std::string& file, const TiXmlBase& node,
                           std::string key_path = {});

// Reads `robot`'s <swarmsim> block, if any, into model.sensors,
// model.actuators and model.body.power; errors, located in model.file, are
// added to `errors`.
void readSwarmsimBlock(const TiXmlElement& robot, const DeviceRegistries& devices,
                       RobotModel& model, Diagnostics& errors);

// Where the declaration writes its attribute `name` (or would).
SourceLocation attribute(const DeviceDeclaration& device, const std::string& name);

// The value a declaration gives `param`, or its type's default; empty when
// the type has no such parameter.
template <class Type>
std::string declaredValue(const DeviceDeclaration& device, const Type& type,
                          const std::string& param) {
  for (const ParamEntry& entry : device.params)
    if (entry.key == param) return entry.text;
  for (const ParamInfo& info : type.params)
    if (info.name == param) return info.default_text;
  return {};
}

}  // namespace swarmsim::robots
