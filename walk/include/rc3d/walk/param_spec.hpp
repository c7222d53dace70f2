#pragma once
// How every stage states its parameters once: each Params struct has a static
// `fields(params, visit)` that calls `visit(member, ParamSpec{...})` for every
// member, with the key, unit and inclusive bounds. Range validation and the
// parameter-file loader (rc3d_walk_params) both walk that list, so a bound is
// written in exactly one place.

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace rc3d::walk {

/// Key, unit, bounds and meaning of one parameter.
struct ParamSpec {
  std::string_view key;   ///< e.g. "step_period_s" (the section adds "planner.")
  std::string_view unit;  ///< "s", "m", "rad", "1" (dimensionless), "" for bool
  double min;             ///< inclusive lower bound (ignored for bool)
  double max;             ///< inclusive upper bound (ignored for bool)
  std::string_view doc;   ///< one line: what it does
};

/// One configuration problem: which key and why (the message states the allowed range).
struct ParamError {
  std::string key;      ///< "section.key"
  std::string message;  ///< e.g. "3 s is outside [0.05, 1] s"
  std::string file;     ///< parameter file, when loaded from one
  int line = 0;         ///< 1-based line in that file (0 = unknown)
};
using ParamErrors = std::vector<ParamError>;

/// "file:line: key: message" (file and line omitted when unknown).
inline std::string to_string(const ParamError& e) {
  std::string s;
  if (!e.file.empty()) s += e.file + (e.line > 0 ? ":" + std::to_string(e.line) : "") + ": ";
  return s + e.key + ": " + e.message;
}

/// Appends an error for every field of `params` outside its bounds or not finite.
template <class Params>
void check_ranges(const Params& params, std::string_view section, ParamErrors& errors) {
  Params::fields(params, [&](const auto& value, const ParamSpec& spec) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, bool>) {
      return;
    } else {
      const double v = static_cast<double>(value);
      if (std::isfinite(v) && v >= spec.min && v <= spec.max) return;
      std::ostringstream msg;
      msg << v << (spec.unit.empty() || spec.unit == "1" ? "" : " ") << spec.unit << " is outside ["
          << spec.min << ", " << spec.max << "]"
          << (spec.unit.empty() || spec.unit == "1" ? "" : " ") << spec.unit;
      errors.push_back({std::string(section) + "." + std::string(spec.key), msg.str(), {}, 0});
    }
  });
}

/// Appends a cross-field error.
inline void add_error(ParamErrors& errors, std::string_view section, std::string_view key,
                      std::string message) {
  errors.push_back({std::string(section) + "." + std::string(key), std::move(message), {}, 0});
}

}  // namespace rc3d::walk
