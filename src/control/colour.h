#pragma once
#include <cstdint>
#include <tuple>

#include "fields.h"

namespace swarmsim {

// An LED or blob colour. Off (all zero) is what an unlit LED shows.
struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
  constexpr bool isOff() const { return r == 0 && g == 0 && b == 0; }
  friend constexpr bool operator==(Colour, Colour) = default;
  static constexpr auto fields() {
    return std::tuple{field("r", &Colour::r), field("g", &Colour::g), field("b", &Colour::b)};
  }
};

static_assert(describesEveryMember<Colour>());

namespace colours {
inline constexpr Colour off{0, 0, 0};
inline constexpr Colour red{255, 0, 0};
inline constexpr Colour green{0, 255, 0};
inline constexpr Colour blue{0, 0, 255};
inline constexpr Colour yellow{255, 255, 0};
inline constexpr Colour white{255, 255, 255};
inline constexpr Colour magenta{255, 0, 255};
inline constexpr Colour cyan{0, 255, 255};
inline constexpr Colour orange{255, 128, 0};
}  // namespace colours

}  // namespace swarmsim
