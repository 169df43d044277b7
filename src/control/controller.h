#pragma once
// The controller API: the one interface between a robot's decision making and
// its body. A controller reads its own robot's Readings and writes its own
// robot's Commands, once per control step, and nothing else; it never sees the
// world, other robots' state or global counters.
#include <cstdint>
#include <memory>
#include <string_view>
#include <tuple>

#include "random.h"
#include "readings.h"

namespace swarmsim {

// What the controller reports about itself each step, for the experiment's
// metrics (never read back by any controller).
struct ControllerStatus {
  std::string_view subtask;             // atomic subtask it works on, e.g. "harvest"
  bool perceives_obstacle = false;      // counts into T_int
  bool in_partition_manoeuvre = false;  // waiting to pass/receive prey or passing: T_part
  bool switching_over = false;          // switched, not yet able to work on it (finding a partner and gripping, letting go): t_TSD
  // The subtask of which it finished a unit this step (prey handed on,
  // prey delivered, an object put down), usually `subtask`; empty: none.
  // Subtasks' throughputs and task graphs' ratios count these.
  std::string_view finished = {};
  static constexpr auto fields() {
    using S = ControllerStatus;
    return std::tuple{field("subtask", &S::subtask),
        field("perceives_obstacle", &S::perceives_obstacle),
        field("in_partition_manoeuvre", &S::in_partition_manoeuvre),
        field("switching_over", &S::switching_over), field("finished", &S::finished)};
  }
};

// Given to a controller when it is created.
struct ControllerContext {
  std::uint32_t robot_id;  // the robot's id in the run (0-based)
  double control_step;     // s between two step() calls
  RandomStream* random;    // the robot's own seeded stream, outlives the controller
  static constexpr auto fields() {
    using C = ControllerContext;
    return std::tuple{field("robot_id", &C::robot_id), field("control_step", &C::control_step),
        field("random", &C::random)};
  }
};

static_assert(describesEveryMember<ControllerStatus>() && describesEveryMember<ControllerContext>());

class Controller {
 public:
  virtual ~Controller() = default;
  // One control step: decide from `in`, write `out` (pre-filled with the
  // previous step's commands).
  virtual void step(const Readings& in, Commands& out) = 0;
  virtual ControllerStatus status() const = 0;
};

}  // namespace swarmsim
