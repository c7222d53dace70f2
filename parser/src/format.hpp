#pragma once
// Number printing shared by the writers: fixed notation, exactly as printf("%.Nf")
// (std::to_chars is exact and locale-independent).

#include <charconv>
#include <string>

namespace rc3d::parser::detail {

/// Appends `value` with `decimals` fraction digits ("-0.00" for small negatives,
/// as the server prints them; "nan"/"inf" for non-finite values).
inline void append_fixed(std::string& out, double value, int decimals) {
  char buffer[400];  // the longest finite double in fixed notation is ~330 bytes
  const auto result =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed, decimals);
  out.append(buffer, result.ptr);
}

inline void append_int(std::string& out, long long value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

}  // namespace rc3d::parser::detail
