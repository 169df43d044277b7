#pragma once
// The self-assembly building block on its own: robots pair up, each pair
// goes towards the light, the follower pulled along by its leader, and the
// pair disbands on a floor zone. For trying assembly on terrain and for
// its tests; the foraging experiments assemble inside harvester_storer.
#include <array>
#include <string_view>

#include "behaviours/avoidance.h"
#include "behaviours/self_assembly.h"
#include "control/controller.h"

namespace swarmsim::behaviours {

struct AssemblyPhototaxisParams {
  double speed = 0.07;         // m/s, a leader towards the light
  double disband_ground = -1;  // floor grey level where pairs disband; < 0: never
  double search_bearing = 3.14159;  // rad from the light: where robots look for partners
  SelfAssemblyParams assembly;

  static ParamSchema<AssemblyPhototaxisParams> schema();
};

class AssemblyPhototaxis final : public Controller {
 public:
  static constexpr std::array<std::string_view, 2> kSubtasks{"alone", "assembled"};
  AssemblyPhototaxis(const AssemblyPhototaxisParams& params, const ControllerContext& context);
  void step(const Readings& in, Commands& out) override;
  ControllerStatus status() const override;

 private:
  AssemblyPhototaxisParams params_;
  SelfAssembly assembly_;
  Avoidance avoidance_;
  bool disbanding_ = false;
};

}  // namespace swarmsim::behaviours
