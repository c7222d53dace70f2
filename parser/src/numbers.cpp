// Number conversions: strict finite decimals for percepts, atof semantics for
// effectors (protocol.md §4, §6).

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <system_error>

#include "rc3d/parser/sexp.hpp"

namespace rc3d::parser {
namespace {

constexpr std::array<double, 23> kPow10{1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

constexpr bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
constexpr char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c + 32) : c;
}

bool starts_with_ci(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (lower(s[i]) != prefix[i]) return false;
  return true;
}

/// Shape of a decimal number found at the start of a string.
struct DecimalScan {
  std::size_t length = 0;  ///< bytes of the number (0 = no number)
  bool negative = false;
  std::uint64_t mantissa = 0;  ///< first up to 19 significant digits
  int digits = 0;              ///< significant digits (leading zeros excluded)
  int exponent10 = 0;          ///< value = mantissa * 10^exponent10 when digits <= 19
  bool exponent_overflow = false;
};

/// Longest prefix of `s` of the form [+-]? (d+ (. d*)? | . d+) ([eE] [+-]? d+)?
DecimalScan scan_decimal(std::string_view s) {
  DecimalScan scan;
  std::size_t i = 0;
  const std::size_t n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) {
    scan.negative = s[i] == '-';
    ++i;
  }
  int mantissa_digits = 0;  // every digit of the mantissa, leading zeros included
  int dropped = 0;          // significant digits not kept in `mantissa`
  int fraction_digits = 0;  // kept digits after the point
  auto take_digit = [&](char c, bool fraction) {
    ++mantissa_digits;
    if (scan.digits == 0 && c == '0') {
      if (fraction) ++fraction_digits;  // leading zero after the point shifts the scale
      return;
    }
    if (scan.digits < 19) {
      scan.mantissa = scan.mantissa * 10 + static_cast<std::uint64_t>(c - '0');
      if (fraction) ++fraction_digits;
    } else if (!fraction) {
      ++dropped;
    }
    ++scan.digits;
  };
  while (i < n && is_digit(s[i])) take_digit(s[i++], false);
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && is_digit(s[i])) take_digit(s[i++], true);
  }
  if (mantissa_digits == 0) return DecimalScan{};
  scan.length = i;
  long long exponent = 0;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t j = i + 1;
    bool exp_negative = false;
    if (j < n && (s[j] == '+' || s[j] == '-')) {
      exp_negative = s[j] == '-';
      ++j;
    }
    if (j < n && is_digit(s[j])) {
      while (j < n && is_digit(s[j])) {
        if (exponent < 100000) exponent = exponent * 10 + (s[j] - '0');
        ++j;
      }
      if (exponent >= 100000) scan.exponent_overflow = true;
      if (exp_negative) exponent = -exponent;
      scan.length = j;
    }
  }
  scan.exponent10 = static_cast<int>(exponent) + dropped - fraction_digits;
  return scan;
}

/// Value of a scanned decimal; `text` is exactly the scanned bytes.
double decimal_value(const DecimalScan& scan, std::string_view text) {
  if (scan.digits == 0) return scan.negative ? -0.0 : 0.0;
  // Clinger's fast path: both operands exact, one correctly rounded operation.
  if (scan.digits <= 15 && scan.exponent10 >= -22 && scan.exponent10 <= 22 &&
      !scan.exponent_overflow) {
    double value = static_cast<double>(scan.mantissa);
    if (scan.exponent10 < 0) {
      value /= kPow10[static_cast<std::size_t>(-scan.exponent10)];
    } else {
      value *= kPow10[static_cast<std::size_t>(scan.exponent10)];
    }
    return scan.negative ? -value : value;
  }
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+' || *first == '-') ++first;
  double value = 0.0;
  const auto result = std::from_chars(first, last, value, std::chars_format::general);
  if (result.ec == std::errc::result_out_of_range) {
    // Decide overflow vs underflow from the decimal exponent of the leading digit.
    const long long magnitude = static_cast<long long>(scan.exponent10) + scan.digits;
    value = magnitude > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  }
  return scan.negative ? -value : value;
}

}  // namespace

std::optional<double> parse_finite_number(std::string_view atom) noexcept {
  // Fast path for what the server prints: [sign] digits [. digits], at most 15
  // digits, so the mantissa and the power of ten are exact and one division
  // rounds correctly.
  {
    const char* p = atom.data();
    const char* const end = p + atom.size();
    bool negative = false;
    if (p != end && (*p == '-' || *p == '+')) {
      negative = *p == '-';
      ++p;
    }
    std::uint64_t mantissa = 0;
    int digits = 0;
    int fraction = 0;
    while (p != end && is_digit(*p)) {
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p - '0');
      ++digits;
      ++p;
    }
    if (p != end && *p == '.') {
      ++p;
      while (p != end && is_digit(*p)) {
        mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p - '0');
        ++digits;
        ++fraction;
        ++p;
      }
    }
    if (p == end && digits > 0 && digits <= 15) {
      const double value =
          static_cast<double>(mantissa) / kPow10[static_cast<std::size_t>(fraction)];
      return negative ? -value : value;
    }
  }
  const DecimalScan scan = scan_decimal(atom);
  if (scan.length == 0 || scan.length != atom.size()) return std::nullopt;
  const double value = decimal_value(scan, atom);
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

bool is_non_finite_literal(std::string_view atom) noexcept {
  if (!atom.empty() && (atom[0] == '+' || atom[0] == '-')) atom.remove_prefix(1);
  if (starts_with_ci(atom, "nan")) {
    atom.remove_prefix(3);
    return atom.empty() || (atom.front() == '(' && atom.back() == ')');
  }
  return (atom.size() == 3 && starts_with_ci(atom, "inf")) ||
         (atom.size() == 8 && starts_with_ci(atom, "infinity"));
}

std::optional<std::int64_t> parse_integer(std::string_view atom) noexcept {
  std::size_t i = 0;
  bool negative = false;
  if (i < atom.size() && (atom[i] == '+' || atom[i] == '-')) {
    negative = atom[i] == '-';
    ++i;
  }
  if (i == atom.size()) return std::nullopt;
  std::uint64_t magnitude = 0;
  constexpr std::uint64_t kLimit = std::uint64_t{1} << 63;  // |INT64_MIN|
  for (; i < atom.size(); ++i) {
    if (!is_digit(atom[i])) return std::nullopt;
    const auto d = static_cast<std::uint64_t>(atom[i] - '0');
    if (magnitude > (kLimit - d) / 10) return std::nullopt;
    magnitude = magnitude * 10 + d;
  }
  if (!negative && magnitude == kLimit) return std::nullopt;
  if (negative)
    return magnitude == kLimit ? std::numeric_limits<std::int64_t>::min()
                               : -static_cast<std::int64_t>(magnitude);
  return static_cast<std::int64_t>(magnitude);
}

double atof_prefix(std::string_view text) noexcept {
  std::size_t i = 0;
  while (i < text.size() && (text[i] == ' ' || (text[i] >= '\t' && text[i] <= '\r'))) ++i;
  text.remove_prefix(i);
  bool negative = false;
  std::string_view body = text;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) {
    negative = body[0] == '-';
    body.remove_prefix(1);
  }
  const double sign = negative ? -1.0 : 1.0;
  if (starts_with_ci(body, "nan"))
    return std::copysign(std::numeric_limits<double>::quiet_NaN(), sign);
  if (starts_with_ci(body, "inf")) return sign * std::numeric_limits<double>::infinity();
  if (body.size() > 2 && body[0] == '0' && (body[1] == 'x' || body[1] == 'X')) {
    double value = 0.0;
    const auto result =
        std::from_chars(body.data() + 2, body.data() + body.size(), value, std::chars_format::hex);
    if (result.ptr != body.data() + 2) {
      if (result.ec == std::errc::result_out_of_range)
        value = std::numeric_limits<double>::infinity();
      return sign * value;
    }
    return sign * 0.0;  // "0x" alone: atof reads the "0"
  }
  const DecimalScan scan = scan_decimal(text);
  if (scan.length == 0) return 0.0;
  return decimal_value(scan, text.substr(0, scan.length));
}

}  // namespace rc3d::parser
