#pragma once
// The subtasks of the sequential foraging task (prey harvested at the
// source, passed on in the exchange zone, stored in the nest), as
// ControllerStatus::subtask names them: a run whose robots report these
// gets the allocation outputs (the storer/harvester split and when it
// settled, docs/outputs.md "Allocation"), whichever controller reports them.
#include <string_view>

namespace swarmsim::sequential_task {

inline constexpr std::string_view kHarvest = "harvest";
inline constexpr std::string_view kStore = "store";

}  // namespace swarmsim::sequential_task
