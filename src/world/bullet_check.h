#pragma once

namespace swarmsim::world {

// True when the Bullet headers we compile against and the Bullet libraries
// we link agree on precision (double): a mismatch links silently and then
// corrupts memory. Casts one ray at a unit sphere through library code.
bool bulletPrecisionMatches();

}  // namespace swarmsim::world
