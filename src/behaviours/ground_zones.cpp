#include "behaviours/ground_zones.h"

#include <array>
#include <cmath>

namespace swarmsim::behaviours {

namespace {
constexpr std::array kZones = {Zone::floor, Zone::exchange, Zone::nest, Zone::source};
}  // namespace

double ZoneLevels::of(Zone zone) const {
  switch (zone) {
    case Zone::floor: return floor;
    case Zone::exchange: return exchange;
    case Zone::nest: return nest;
    case Zone::source: return source;
  }
  return floor;
}

Zone ZoneLevels::nearest(double grey) const {
  Zone best = Zone::floor;
  for (Zone zone : kZones)
    if (std::abs(grey - of(zone)) < std::abs(grey - of(best))) best = zone;
  return best;
}

Zone ZoneRecogniser::update(std::span<const GroundReading> ground) {
  std::array<std::size_t, kZones.size()> votes{};
  for (const GroundReading& reading : ground)
    ++votes[static_cast<std::size_t>(levels_.nearest(reading.value))];
  for (Zone zone : kZones)
    if (2 * votes[static_cast<std::size_t>(zone)] > ground.size()) current_ = zone;
  return current_;
}

}  // namespace swarmsim::behaviours
