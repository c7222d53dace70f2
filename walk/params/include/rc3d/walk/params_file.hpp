#pragma once
// Walk parameter files (YAML), target rc3d_walk_params (links yaml-cpp; the
// engine rc3d_walk does not). Format: one mapping per section of WalkParams
// with the same keys, every key optional (missing keys keep the base value):
//
//   engine:
//     robot_type: 0
//   planner:
//     step_period_s: 0.2
//   preview:
//     com_height_m: 0.21
//
// Unknown sections or keys, values of the wrong type and values outside their
// bounds are errors that name the file, the line, the key and the allowed range.

#include "rc3d/walk/walk_params.hpp"

#include <string>
#include <string_view>

namespace rc3d::walk {

struct LoadedParams {
  WalkParams params;   ///< base values overridden by the file (meaningful when ok())
  ParamErrors errors;  ///< every problem found, each with file and key
  bool ok() const { return errors.empty(); }
};

/// Reads `path` over `base` and validates the result (validate(WalkParams)).
LoadedParams load_walk_params(const std::string& path, const WalkParams& base = {});

/// Same, from text; `file_name` is used in the error messages.
LoadedParams parse_walk_params(std::string_view yaml, std::string_view file_name,
                               const WalkParams& base = {});

/// A complete parameter file for `params`: every key, with unit, bounds and
/// meaning as a comment. parse_walk_params(to_yaml(p)) gives back p.
std::string to_yaml(const WalkParams& params);

}  // namespace rc3d::walk
