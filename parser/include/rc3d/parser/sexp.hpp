#pragma once
// S-expression tokenizer over std::string_view, as SimSpark writes them
// (protocol.md §4, §6, §10): '(' ')' and atoms separated by optional whitespace.
//
// Byte classes: space, \t, \n, \r, \v, \f are whitespace; '(' and ')' delimit
// lists; every other byte from 0x21 upwards (0x80-0xFF included, the wire is 8-bit)
// is an atom byte; NUL, the other control bytes and 0x7F are an error
// ("invalid byte"). There are no quoted strings and no comments.
//
// No heap allocation: tokens are views into the input. Nesting depth is counted,
// not recursed, and bounded (exceeding it is an error), so 100 000 '(' cost
// nothing but a clean error.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "rc3d/parser/detail/char_class.hpp"
#include "rc3d/parser/result.hpp"

namespace rc3d::parser {

/// Default bound on list nesting. Percepts nest 4 deep, monitor scene graphs a
/// few dozen.
inline constexpr std::size_t kDefaultMaxDepth = 256;

enum class TokenKind : std::uint8_t {
  kOpen,   ///< '('
  kClose,  ///< ')'
  kAtom,   ///< a maximal run of atom bytes
  kEnd,    ///< end of input with every list closed
  kError,  ///< malformed input; see Tokenizer::error_reason() (sticky)
};

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string_view text;   ///< the bytes of the token (empty for kEnd/kError)
  std::size_t offset = 0;  ///< byte offset of the token in the input
};

/// Pull tokenizer. Errors (sticky, reported as kError): a ')' without '(',
/// end of input inside a list, nesting deeper than max_depth, an invalid byte.
class Tokenizer {
 public:
  explicit Tokenizer(std::string_view input, std::size_t max_depth = kDefaultMaxDepth) noexcept
      : input_(input), max_depth_(max_depth) {}

  /// The next token.
  Token next() noexcept {
    using detail::CharClass;
    if (error_reason_ != nullptr) return Token{TokenKind::kError, {}, error_offset_};
    const char* data = input_.data();
    const std::size_t size = input_.size();
    while (pos_ < size && detail::char_class(data[pos_]) == CharClass::kSpace) ++pos_;
    if (pos_ == size) {
      if (depth_ != 0) return fail(pos_, "unexpected end of input inside a list");
      return Token{TokenKind::kEnd, {}, pos_};
    }
    const std::size_t start = pos_;
    switch (detail::char_class(data[pos_])) {
      case CharClass::kOpen:
        if (depth_ >= max_depth_) return fail(pos_, "lists nested too deeply");
        ++depth_;
        ++pos_;
        return Token{TokenKind::kOpen, std::string_view(data + start, 1), start};
      case CharClass::kClose:
        if (depth_ == 0) return fail(pos_, "')' without a matching '('");
        --depth_;
        ++pos_;
        return Token{TokenKind::kClose, std::string_view(data + start, 1), start};
      case CharClass::kInvalid:
        return fail(pos_, "invalid byte (control character)");
      case CharClass::kAtom:
      case CharClass::kSpace:
        break;
    }
    while (pos_ < size && detail::char_class(data[pos_]) == CharClass::kAtom) ++pos_;
    return Token{TokenKind::kAtom, std::string_view(data + start, pos_ - start), start};
  }

  /// The next token without consuming it.
  Token peek() noexcept {
    const Tokenizer saved = *this;
    const Token token = next();
    *this = saved;
    return token;
  }

  /// If the unread input starts with exactly `literal`, consumes it and returns
  /// true; otherwise changes nothing and returns false. Parentheses in `literal`
  /// count towards depth(). A literal that would end inside an atom does not
  /// match. Lets a parser take the server's exact layout in one step and fall
  /// back to tokens when the input is spaced differently.
  bool consume_literal(std::string_view literal) noexcept {
    if (error_reason_ != nullptr || input_.size() - pos_ < literal.size() ||
        input_.compare(pos_, literal.size(), literal) != 0)
      return false;
    const std::size_t end = pos_ + literal.size();
    if (!literal.empty() && end < input_.size() &&
        detail::char_class(literal.back()) == detail::CharClass::kAtom &&
        detail::char_class(input_[end]) == detail::CharClass::kAtom)
      return false;
    std::size_t depth = depth_;
    for (const char c : literal) {
      if (c == '(') {
        if (depth >= max_depth_) return false;
        ++depth;
      } else if (c == ')') {
        if (depth == 0) return false;
        --depth;
      } else if (detail::char_class(c) == detail::CharClass::kInvalid) {
        return false;
      }
    }
    depth_ = depth;
    pos_ = end;
    return true;
  }

  /// Consumes tokens up to and including the ')' that brings the depth back to
  /// `depth` (call it with the depth outside the list to skip). False on error.
  bool skip_to_depth(std::size_t depth) noexcept;

  /// Number of lists currently open.
  std::size_t depth() const noexcept { return depth_; }
  /// Offset of the next unread byte.
  std::size_t offset() const noexcept { return pos_; }
  std::string_view input() const noexcept { return input_; }

  bool failed() const noexcept { return error_reason_ != nullptr; }
  /// Static string describing the error, nullptr if none.
  const char* error_reason() const noexcept { return error_reason_; }
  /// Byte offset of the error.
  std::size_t error_offset() const noexcept { return error_offset_; }
  /// The error as a ParseError (allocates the reason string).
  ParseError error() const { return ParseError{error_offset_, error_reason_ ? error_reason_ : ""}; }

 private:
  Token fail(std::size_t offset, const char* reason) noexcept;

  std::string_view input_;
  std::size_t pos_ = 0;
  std::size_t depth_ = 0;
  std::size_t max_depth_;
  const char* error_reason_ = nullptr;
  std::size_t error_offset_ = 0;
};

/// Tokenizes all of `input`: balanced lists, valid bytes, depth <= max_depth.
Status check_sexp(std::string_view input, std::size_t max_depth = kDefaultMaxDepth);

// ---- numbers --------------------------------------------------------------

/// A finite decimal number in the forms the server prints: optional sign, digits
/// with an optional fraction ("1", "-0.000", "12.34", ".5", "5."), optional
/// exponent ("8.74228e-08", "1E+3"). The whole atom must match. Rejects nan, inf,
/// hex, empty, and values that overflow a double (1e400). Underflow gives 0.
std::optional<double> parse_finite_number(std::string_view atom) noexcept;

/// True for the non-finite spellings C printf produces or atof accepts:
/// nan, -nan, +nan, inf, -inf, infinity ... (case-insensitive, "nan(...)" too).
bool is_non_finite_literal(std::string_view atom) noexcept;

/// A decimal integer: optional sign, digits, whole atom, fits in int64.
std::optional<std::int64_t> parse_integer(std::string_view atom) noexcept;

/// C `atof` semantics, used where the real server uses atof (protocol.md §6):
/// the longest numeric prefix after leading whitespace ("1.5abc" -> 1.5,
/// "+2" -> 2), 0 when there is none ("abc" -> 0). Like atof it yields NaN or
/// +-inf for "nan"/"inf"/overflow; callers decide what to do with those.
double atof_prefix(std::string_view text) noexcept;

// ---- a flat tree, for generic consumers (monitor/trainer commands) ----------

/// One node of a SexpTree. Children and siblings are indices into
/// SexpTree::nodes(); kNoNode marks none.
struct SexpNode {
  static constexpr std::uint32_t kNoNode = 0xFFFFFFFFu;
  enum class Kind : std::uint8_t { kList, kAtom };
  Kind kind = Kind::kList;
  std::string_view text;   ///< the atom, or the whole list including its parentheses
  std::size_t offset = 0;  ///< byte offset in the input
  std::uint32_t first_child = kNoNode;
  std::uint32_t next_sibling = kNoNode;
};

/// Parses a whole input into a flat vector of nodes (views into the input; the
/// input must outlive the tree). Node 0 is a synthetic root list whose children
/// are the top-level expressions. Reusable: `parse` keeps vector capacity.
class SexpTree {
 public:
  Status parse(std::string_view input, std::size_t max_depth = kDefaultMaxDepth);

  const std::vector<SexpNode>& nodes() const noexcept { return nodes_; }
  const SexpNode& node(std::uint32_t index) const { return nodes_[index]; }
  const SexpNode& root() const { return nodes_[0]; }

  /// For a list whose first child is an atom: that atom ("" otherwise).
  std::string_view head(std::uint32_t list) const;
  /// Number of children of a node.
  std::size_t child_count(std::uint32_t index) const;

 private:
  std::vector<SexpNode> nodes_;
  std::vector<std::uint32_t> last_child_;  ///< per open list: its last child so far
  std::vector<std::uint32_t> open_;        ///< open list node indices
};

}  // namespace rc3d::parser
