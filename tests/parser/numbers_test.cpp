// Number conversions of the wire: strict finite decimals and atof semantics.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "rc3d/parser/sexp.hpp"

namespace rc3d::parser {
namespace {

TEST(ParseFiniteNumber, ServerForms) {
  EXPECT_EQ(parse_finite_number("12.34"), 12.34);
  EXPECT_EQ(parse_finite_number("12.345"), 12.345);
  EXPECT_EQ(parse_finite_number("-0.063"), -0.063);
  EXPECT_EQ(parse_finite_number("0"), 0.0);
  EXPECT_EQ(parse_finite_number("300"), 300.0);
  EXPECT_EQ(parse_finite_number("+2.5"), 2.5);
  EXPECT_EQ(parse_finite_number(".5"), 0.5);
  EXPECT_EQ(parse_finite_number("5."), 5.0);
  EXPECT_EQ(parse_finite_number("-8.74228e-08"), -8.74228e-08);
  EXPECT_EQ(parse_finite_number("4.37114E+3"), 4371.14);
  EXPECT_EQ(parse_finite_number("1e-400"), 0.0);  // underflow is zero
}

TEST(ParseFiniteNumber, NegativeZeroKeepsItsSign) {
  const auto v = parse_finite_number("-0.000");
  ASSERT_TRUE(v);
  EXPECT_EQ(*v, 0.0);
  EXPECT_TRUE(std::signbit(*v));
  EXPECT_FALSE(std::signbit(*parse_finite_number("0.00")));
}

TEST(ParseFiniteNumber, Rejects) {
  for (const char* bad : {"",       "-",    "+",   ".",    "e5",  "1e",    "1e+",          "1.2.3",
                          "1,5",    "0x10", "nan", "-nan", "inf", "-inf",  "infinity",     "1e400",
                          "-1e400", "12a",  "a12", "1 2",  "--1", "1e5e5", "1e99999999999"}) {
    EXPECT_FALSE(parse_finite_number(bad).has_value()) << '"' << bad << '"';
  }
}

TEST(ParseFiniteNumber, AgreesWithStrtodOnRandomDecimals) {
  // Fast path and fallback must both be correctly rounded, i.e. equal to strtod.
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<int> digits(1, 20);
  std::uniform_int_distribution<int> digit(0, 9);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int n = 0; n < 20000; ++n) {
    std::string s = (n % 2) ? "-" : "";
    const int int_digits = digits(rng);
    for (int i = 0; i < int_digits; ++i) s.push_back(static_cast<char>('0' + digit(rng)));
    s.push_back('.');
    const int frac_digits = digits(rng) % 6;
    for (int i = 0; i < frac_digits; ++i) s.push_back(static_cast<char>('0' + digit(rng)));
    if (n % 3 == 0) s += "e" + std::to_string(exponent(rng));
    const auto v = parse_finite_number(s);
    ASSERT_TRUE(v) << s;
    EXPECT_EQ(*v, std::strtod(s.c_str(), nullptr)) << s;
  }
}

TEST(NonFiniteLiteral, PrintfSpellings) {
  for (const char* s : {"nan", "-nan", "NaN", "+nan", "nan(0x1)", "inf", "-inf", "INF", "infinity"})
    EXPECT_TRUE(is_non_finite_literal(s)) << s;
  for (const char* s : {"", "na", "nanx", "1", "infinit", "-", "i"})
    EXPECT_FALSE(is_non_finite_literal(s)) << s;
}

TEST(ParseInteger, RangeAndForm) {
  EXPECT_EQ(parse_integer("0"), 0);
  EXPECT_EQ(parse_integer("-7"), -7);
  EXPECT_EQ(parse_integer("+11"), 11);
  EXPECT_EQ(parse_integer("9223372036854775807"), INT64_MAX);
  EXPECT_EQ(parse_integer("-9223372036854775808"), INT64_MIN);
  for (const char* bad : {"", "-", "1.0", "1e3", "9223372036854775808", "abc", "1 ", "0x1"})
    EXPECT_FALSE(parse_integer(bad).has_value()) << bad;
}

TEST(AtofPrefix, MatchesCAtof) {
  // The server converts effector values with atof (protocol.md §6).
  for (const char* s : {"1.5",    "-0.798", "0",  "abc",    "",     "1.5abc",    "+2",
                        "  3.25", ".5",     "5.", "1e3",    "1e",   "-",         "e5",
                        "12,5",   "0x1A",   "0x", "1e-400", "-0.0", "4.5e+2xyz", "--1"}) {
    EXPECT_EQ(atof_prefix(s), std::atof(s)) << '"' << s << '"';
  }
  EXPECT_TRUE(std::isnan(atof_prefix("nan")));
  EXPECT_TRUE(std::isinf(atof_prefix("-inf")));
  EXPECT_TRUE(std::isinf(atof_prefix("1e400")));
  EXPECT_LT(atof_prefix("-1e400"), 0.0);
}

}  // namespace
}  // namespace rc3d::parser
