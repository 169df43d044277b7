#pragma once
// FNV-1a 64: the hash behind scenario hashes, recording checksums and sweep
// run seeds. Incremental: feed it piece by piece from kFnvOffsetBasis.
#include <cstdint>
#include <span>
#include <string_view>

namespace swarmsim {

inline constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;

constexpr std::uint64_t fnv1a(std::uint64_t state, std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t b : bytes) state = (state ^ b) * 1099511628211ull;
  return state;
}

constexpr std::uint64_t fnv1a(std::string_view text, std::uint64_t state = kFnvOffsetBasis) {
  for (const unsigned char c : text) state = (state ^ c) * 1099511628211ull;
  return state;
}

}  // namespace swarmsim
