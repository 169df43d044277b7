#pragma once
// UTF-8 as the model loader checks it and the overlay's text draws it.
#include <cstddef>
#include <string_view>

namespace swarmsim {

// The code point at text[i], moving i past it. A malformed byte (a stray
// continuation, a bad lead, a sequence cut short) reads as U+FFFD on its own.
char32_t nextCodePoint(std::string_view text, std::size_t& i);

// The offset of the first malformed byte, or npos when text is all UTF-8.
std::size_t firstMalformedUtf8(std::string_view text);

}  // namespace swarmsim
