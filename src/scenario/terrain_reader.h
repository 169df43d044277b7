#pragma once
// The scenario's `terrain` list: steps, ramps, troughs and height fields
// (procedural bumps, greyscale PNG height maps), checked against the arena.
#include <cstdint>
#include <filesystem>

#include "scenario/yaml_reader.h"
#include "world/world_definition.h"

namespace swarmsim::scenario {

// The most samples one height field may have (16 MB of heights).
inline constexpr long kMaxHeightFieldSamples = 4'000'000;

// Procedural bumps: value noise on a square lattice `wavelength` apart from
// the area's low corner, each node an independent uniform value in [0, 1]
// (splitmix64 of seed and node, no std:: distribution), smoothstep-
// interpolated between nodes and scaled by `amplitude`; tapered to 0 by a
// smoothstep within wavelength / 2 of the field's edges.
struct Bumps {
  double amplitude = 0.02;  // m
  double wavelength = 0.1;  // m
  double spacing = 0.01;    // m between samples, as asked for
  std::uint64_t seed = 1;
};

// The bumps over `area`, samples on its edges included. The x extent is
// exact: columns = round(width / spacing) + 1 (at least 2), and the field's
// spacing is width / (columns - 1). The y extent starts at area.min.y and
// is rounded to whole samples at that spacing (rows = round(depth /
// spacing) + 1, at least 2), so it may end up to half a spacing off
// area.max.y. The caller keeps the grid within kMaxHeightFieldSamples.
world::HeightField sampleBumps(const world::Box2& area, const Bumps& bumps);

// Reads list f into `terrain`; height map images are found relative to
// `scenario_dir`.
void readTerrain(Reader& r, const Field& f, const world::Polygon& arena,
                 const std::filesystem::path& scenario_dir, world::TerrainDefinition& terrain);

}  // namespace swarmsim::scenario
