#pragma once
// Byte classes of the tokenizer (see sexp.hpp). Internal; in the public tree only
// so that Tokenizer::next can be inlined.

#include <array>
#include <cstdint>

namespace rc3d::parser::detail {

enum class CharClass : std::uint8_t { kAtom, kSpace, kOpen, kClose, kInvalid };

constexpr std::array<CharClass, 256> make_char_classes() {
  std::array<CharClass, 256> table{};
  for (int c = 0; c < 256; ++c) {
    CharClass k = CharClass::kAtom;
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
      k = CharClass::kSpace;
    } else if (c == '(') {
      k = CharClass::kOpen;
    } else if (c == ')') {
      k = CharClass::kClose;
    } else if (c < 0x20 || c == 0x7F) {
      k = CharClass::kInvalid;
    }
    table[static_cast<std::size_t>(c)] = k;
  }
  return table;
}

inline constexpr std::array<CharClass, 256> kCharClasses = make_char_classes();

constexpr CharClass char_class(char c) {
  return kCharClasses[static_cast<unsigned char>(c)];
}

}  // namespace rc3d::parser::detail
