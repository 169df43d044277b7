#pragma once
// Prey as a flag a robot carries: picked up over a source, dropped over a
// nest, handed over between two touching robots that agree (one releases,
// the other grabs). Decided from the state at the start of the stage, so the
// order of robots does not matter.
#include <span>

#include "robots/device.h"
#include "world/world.h"

namespace swarmsim::simulation {

struct PreyEvents {
  long picked = 0;
  long delivered = 0;
  long passed = 0;
};

PreyEvents handlePrey(const world::World& world, std::span<robots::Signals> signals,
                      double handover_distance);

}  // namespace swarmsim::simulation
