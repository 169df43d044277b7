#pragma once
#include <cstdint>

namespace swarmsim {

// splitmix64: derives independent seeds (run seed -> robot stream seeds).
constexpr std::uint64_t mixSeed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The seed of stream `index` (a robot's id) of `purpose` in a run seeded
// with `run_seed`.
constexpr std::uint64_t runStreamSeed(std::uint64_t run_seed, std::uint64_t purpose,
                                      std::uint64_t index) {
  return mixSeed(mixSeed(run_seed ^ mixSeed(purpose)) + index);
}

// The seed of the random stream a robot's controller gets
// (ControllerContext::random) in a run seeded with `run_seed`: a controller
// run off the simulator (swarmsim host) draws the same numbers.
inline constexpr std::uint64_t kControllerStreams = 3;
constexpr std::uint64_t controllerStreamSeed(std::uint64_t run_seed, std::uint64_t robot_id) {
  return runStreamSeed(run_seed, kControllerStreams, robot_id);
}

// A per-robot random stream (xoshiro256**). Identical sequences on every
// platform, unlike std:: distributions, which is what bit-for-bit
// reproducibility needs.
class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) {
    for (auto& s : state_) s = seed = mixSeed(seed);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi], both included.
  std::int64_t uniformInt(std::int64_t lo, std::int64_t hi) {
    const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<std::int64_t>(next() % span);
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

}  // namespace swarmsim
