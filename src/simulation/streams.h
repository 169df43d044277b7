#pragma once
// The random streams of a run, one per robot and purpose, derived from the
// run seed, so that every tier draws each robot's numbers the same way.
// Stream::placement with index 0 places the groups' robots; index 1 + k
// the robots event k adds.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "control/random.h"
#include "scenario/scenario.h"
#include "world/geometry.h"

namespace swarmsim::simulation {

enum class Stream : std::uint64_t {
  placement = 1,
  sensor_noise = 2,
  controller = kControllerStreams,
  events = 4
};

inline std::uint64_t streamSeed(std::uint64_t run_seed, Stream purpose, std::uint64_t robot) {
  return runStreamSeed(run_seed, static_cast<std::uint64_t>(purpose), robot);
}

// Where the robots an event adds are placed: a stream of its own per event,
// so that placing them (which takes more draws in some tiers) leaves the
// draws of robots to remove the same in every tier.
inline RandomStream additionPlacement(const scenario::ScenarioDefinition& scenario,
                                      const scenario::EventDefinition& event) {
  const auto index = static_cast<std::uint64_t>(&event - scenario.events.data());
  return RandomStream(streamSeed(scenario.seed, Stream::placement, 1 + index));
}

// A point drawn uniformly from `region` that `accept`s it (rejection
// sampling over its bounding box), or nullopt after many tries.
template <class Accept>
std::optional<world::Vec2> drawPoint(const world::Polygon& region, RandomStream& random,
                                     Accept accept) {
  constexpr int kAttempts = 100000;
  const world::Box2 box = region.bounds();
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const world::Vec2 p{random.uniform(box.min.x(), box.max.x()),
                        random.uniform(box.min.y(), box.max.y())};
    if (region.contains(p) && accept(p)) return p;
  }
  return std::nullopt;
}

// `count` of `candidates` (or all of them, if fewer), by a partial
// Fisher-Yates shuffle: the same draw for the same stream in every tier.
template <class T>
std::vector<T> drawWithoutReplacement(std::vector<T> candidates, std::size_t count,
                                      RandomStream& random) {
  count = std::min(count, candidates.size());
  for (std::size_t k = 0; k < count; ++k)
    std::swap(candidates[k],
              candidates[static_cast<std::size_t>(random.uniformInt(
                  static_cast<std::int64_t>(k), static_cast<std::int64_t>(candidates.size() - 1)))]);
  candidates.resize(count);
  return candidates;
}

}  // namespace swarmsim::simulation
