#pragma once
// The parser's one error type and a tiny result type (gcc 12 has no std::expected).

#include <cstddef>
#include <string>
#include <utility>
#include <variant>

namespace rc3d::parser {

/// Why some outside input was rejected.
struct ParseError {
  /// Byte offset into the input that was being read (message, frame stream or
  /// argument) where the problem was detected.
  std::size_t offset = 0;
  /// Human-readable reason, e.g. "expected ')'".
  std::string reason;

  friend bool operator==(const ParseError&, const ParseError&) = default;
};

/// Either a T or a ParseError — a minimal stand-in for std::expected<T, ParseError>.
///
/// Construct from a T (success) or from a ParseError (failure). `has_value()` /
/// `explicit operator bool` test it; `value()`, `*` and `->` access the value and
/// `error()` the error. Accessing the wrong alternative is a programmer error
/// (std::get throws std::bad_variant_access).
template <typename T>
class [[nodiscard]] Expected {
 public:
  Expected(T value)
      : storage_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit on purpose
  Expected(ParseError error) : storage_(std::in_place_index<1>, std::move(error)) {}  // NOLINT

  bool has_value() const noexcept { return storage_.index() == 0; }
  explicit operator bool() const noexcept { return has_value(); }

  T& value() & { return std::get<0>(storage_); }
  const T& value() const& { return std::get<0>(storage_); }
  T&& value() && { return std::get<0>(std::move(storage_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const ParseError& error() const { return std::get<1>(storage_); }

  /// The value, or `fallback` on error.
  T value_or(T fallback) const& { return has_value() ? value() : std::move(fallback); }

 private:
  std::variant<T, ParseError> storage_;
};

/// Success without a value, or a ParseError. Default-constructed = success.
template <>
class [[nodiscard]] Expected<void> {
 public:
  Expected() = default;
  Expected(ParseError error) : error_(std::move(error)), failed_(true) {}  // NOLINT

  bool has_value() const noexcept { return !failed_; }
  explicit operator bool() const noexcept { return !failed_; }
  /// Only meaningful when !has_value().
  const ParseError& error() const noexcept { return error_; }

 private:
  ParseError error_;
  bool failed_ = false;
};

/// Result of an operation that produces no value.
using Status = Expected<void>;

}  // namespace rc3d::parser
