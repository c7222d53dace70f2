#pragma once
// The `key: value` parameter text of the keyframe motions (--kick-params,
// --get-up-params): a struct's double fields by name, each with its allowed
// range, `#` comments, errors with their line.

#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>

namespace rc3d::agent::param_text {

/// The values a field allows, both ends included.
struct Range {
  double lo, hi;
};

/// One `key: value` field of a parameter struct P.
template <class P>
struct Field {
  std::string_view key;
  double P::*member;
  Range range;
};

/// `s` without blanks (space, tab; a trailing carriage return) at either end.
std::string_view trim(std::string_view s);
/// The value of the last `key: value` line of `text` with this key, if any.
std::optional<std::string_view> last_value(std::string_view text, std::string_view key);

/// The `key: value` lines of `text` over `base`; `#` starts a comment. A line whose
/// key is `skipped_key` (when not empty) is left out; any other key not in `fields`,
/// a value that is not a finite number or one outside its field's range is an
/// Error{line, reason}.
template <class Error, class P, std::size_t N>
std::variant<P, Error> parse_fields(std::string_view text, const P& base,
                                    const std::array<Field<P>, N>& fields,
                                    std::string_view skipped_key = {}) {
  P p = base;
  int line_no = 0;
  while (!text.empty()) {
    ++line_no;
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view{} : text.substr(eol + 1);
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) return Error{line_no, "expected 'key: value'"};
    const std::string_view key = trim(line.substr(0, colon));
    const std::string_view value = trim(line.substr(colon + 1));
    if (!skipped_key.empty() && key == skipped_key) continue;
    const Field<P>* field = nullptr;
    for (const auto& f : fields)
      if (f.key == key) field = &f;
    if (field == nullptr) return Error{line_no, "unknown key '" + std::string(key) + "'"};
    double v = 0.0;
    const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
    if (r.ec != std::errc() || r.ptr != value.data() + value.size() || !std::isfinite(v))
      return Error{line_no, std::string(key) + ": '" + std::string(value) + "' is not a number"};
    if (v < field->range.lo || v > field->range.hi)
      return Error{line_no, std::string(key) + ": " + std::string(value) + " is out of range"};
    p.*(field->member) = v;
  }
  return p;
}

/// Every field of `p` as parse_fields reads it, after `head`.
template <class P, std::size_t N>
std::string fields_text(const P& p, const std::array<Field<P>, N>& fields, std::string_view head) {
  std::ostringstream os;
  os.precision(6);
  os << head;
  for (const auto& f : fields) os << f.key << ": " << p.*(f.member) << "\n";
  return os.str();
}

}  // namespace rc3d::agent::param_text
