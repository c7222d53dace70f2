#pragma once
// Private to parse_perception's files: the recursive-descent reader over the
// tokenizer and the reading of each perceptor (protocol.md §5). perception.cpp walks
// the predicates, perception_sensors.cpp reads the body's sensors and the game's
// state, perception_see.cpp reads See.

#include <array>
#include <cstddef>
#include <numbers>
#include <optional>
#include <string_view>

#include "rc3d/parser/perception.hpp"
#include "rc3d/parser/sexp.hpp"

namespace rc3d::parser::detail {

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// Equality with a string literal, compiled inline (these names are 1-10 bytes).
template <std::size_t N>
constexpr bool is(std::string_view s, const char (&literal)[N]) noexcept {
  if (s.size() != N - 1) return false;
  for (std::size_t i = 0; i + 1 < N; ++i)
    if (s[i] != literal[i]) return false;
  return true;
}

template <typename Enum, std::size_t N>
std::optional<Enum> lookup(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == name) return static_cast<Enum>(i);
  return std::nullopt;
}

/// Recursive-descent reader over the tokenizer with a fixed grammar depth (no
/// recursion on input). The first error wins; its reason is a static string.
class Reader {
 public:
  explicit Reader(std::string_view msg) : tokens_(msg, kDefaultMaxDepth) {}

  bool failed() const { return reason_ != nullptr; }
  ParseError error() const { return ParseError{offset_, reason_}; }

  bool fail(std::size_t offset, const char* reason) {
    if (reason_ == nullptr) {
      reason_ = reason;
      offset_ = offset;
    }
    return false;
  }
  bool fail_token(const Token& token, const char* reason) {
    if (token.kind == TokenKind::kError)
      return fail(tokens_.error_offset(), tokens_.error_reason());
    return fail(token.offset, reason);
  }

  Token next() { return tokens_.next(); }
  bool literal(std::string_view text) { return tokens_.consume_literal(text); }
  std::size_t position() const { return tokens_.offset(); }
  /// Saves / restores the reading position (for fast paths that may not match).
  Tokenizer save() const { return tokens_; }
  void restore(const Tokenizer& saved) { tokens_ = saved; }

  bool open(const char* reason = "expected '('") {
    const Token t = tokens_.next();
    return t.kind == TokenKind::kOpen || fail_token(t, reason);
  }
  bool close(const char* reason = "expected ')'") {
    const Token t = tokens_.next();
    return t.kind == TokenKind::kClose || fail_token(t, reason);
  }
  bool atom(std::string_view& text, std::size_t& offset, const char* reason = "expected a name") {
    const Token t = tokens_.next();
    if (t.kind != TokenKind::kAtom) return fail_token(t, reason);
    text = t.text;
    offset = t.offset;
    return true;
  }
  bool atom(std::string_view& text, const char* reason = "expected a name") {
    std::size_t offset = 0;
    return atom(text, offset, reason);
  }

  /// A finite number. With `nonfinite` given, nan/inf are accepted and flagged.
  bool number(double& value, bool* nonfinite = nullptr) {
    const Token t = tokens_.next();
    if (t.kind != TokenKind::kAtom) return fail_token(t, "expected a number");
    if (const auto v = parse_finite_number(t.text)) {
      value = *v;
      return true;
    }
    if (is_non_finite_literal(t.text)) {
      if (nonfinite != nullptr) {
        *nonfinite = true;
        value = 0.0;
        return true;
      }
      return fail(t.offset, "nan or inf where a finite number is required");
    }
    return fail(t.offset, "malformed or out-of-range number");
  }
  bool integer(int& value) {
    const Token t = tokens_.next();
    if (t.kind != TokenKind::kAtom) return fail_token(t, "expected an integer");
    const auto v = parse_integer(t.text);
    if (!v || *v < -2147483647 || *v > 2147483647)
      return fail(t.offset, "malformed or out-of-range integer");
    value = static_cast<int>(*v);
    return true;
  }
  bool vec3(Vec3& v) { return number(v.x) && number(v.y) && number(v.z); }

  enum class Item : std::uint8_t { kList, kEnd, kError };
  /// Inside a list: the next sub-list's head atom (kList; `offset` = its '('),
  /// or the list's ')' (kEnd).
  Item item(std::string_view& name, std::size_t& offset) {
    const Token t = tokens_.next();
    if (t.kind == TokenKind::kClose) return Item::kEnd;
    if (t.kind != TokenKind::kOpen) {
      fail_token(t, "expected '(' or ')'");
      return Item::kError;
    }
    offset = t.offset;
    return atom(name) ? Item::kList : Item::kError;
  }
  /// Reads the sub-lists of the current list up to its ')': `read_field(head, offset)`
  /// reads the rest of each (`offset` is its '('), and returns false on an error.
  /// False on the first error, true at the list's end.
  template <typename ReadField>
  bool fields(ReadField&& read_field) {
    std::string_view head;
    std::size_t offset = 0;
    for (;;) {
      switch (item(head, offset)) {
        case Item::kError:
          return false;
        case Item::kEnd:
          return true;
        case Item::kList:
          if (!read_field(head, offset)) return false;
      }
    }
  }
  /// Skips the rest of the list whose head was just read.
  bool skip_rest() {
    if (tokens_.skip_to_depth(tokens_.depth() - 1)) return true;
    return fail(tokens_.error_offset(), tokens_.error_reason());
  }
  std::size_t depth() const { return tokens_.depth(); }

 private:
  Tokenizer tokens_;
  const char* reason_ = nullptr;
  std::size_t offset_ = 0;
};

// The perceptors: each reads the rest of a predicate whose head was just read
// (`start` is the offset of its '(', for error messages) into `out`.
bool read_time(Reader& r, std::size_t start, Perception& out);
bool read_game_state(Reader& r, std::size_t start, Perception& out);
bool read_hear(Reader& r, std::size_t start, Perception& out);
bool read_vector_sensor(Reader& r, std::size_t start, std::string_view vector_field,
                        std::optional<Vec3>& out, bool to_radians);
bool read_hinge(Reader& r, std::size_t start, Perception& out);
bool read_frp(Reader& r, std::size_t start, Perception& out);
bool read_touch(Reader& r, std::size_t start, Perception& out);
bool read_agent_state(Reader& r, Perception& out);
bool read_see(Reader& r, Perception& out);

}  // namespace rc3d::parser::detail
