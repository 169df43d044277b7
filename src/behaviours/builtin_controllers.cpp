#include "behaviours/builtin_controllers.h"

#include "control/controller.h"

namespace swarmsim::behaviours {

const ControllerRegistry& builtinControllers() {
  static const ControllerRegistry registry = [] {
    ControllerRegistry r;
    // One line per controller: r.add<Type, Params>(name, description, schema).
    return r;
  }();
  return registry;
}

}  // namespace swarmsim::behaviours
