#pragma once
// What the two kick shapes (kick_keyframes.cpp: the IK kick, lift_kick.cpp: the
// lifted long kick) share: the walk's stand, keyframes from sole poses through the
// leg IK, and the kick ranges of the `key: value` parameter text (param_text.hpp).

#include <Eigen/Geometry>
#include <array>
#include <numbers>
#include <string_view>
#include <variant>

#include "rc3d/agent/keyframe_motion.hpp"
#include "rc3d/agent/kick_keyframes.hpp"
#include "rc3d/nao/kinematics.hpp"
#include "param_text.hpp"

namespace rc3d::agent::kick_poses {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Sole poses of both legs in body axes, per nao::side_index.
using SolePair = std::array<Eigen::Isometry3d, 2>;

/// The stand's soles in body axes.
SolePair stand_soles(const nao::LegGeometry& g);
/// One keyframe from two sole poses (body axes) through the leg IK, arms hanging.
Keyframe ik_frame(const nao::LegGeometry& g, double duration_s, const SolePair& soles);
/// The walk's stand, held at its end until the body is still.
Keyframe stand_frame(double duration_s);
/// `T` moved by `d_m` (body axes) and pitched by `toe_up_rad` about the sole's origin.
Eigen::Isometry3d moved(const Eigen::Isometry3d& T, const Eigen::Vector3d& d_m,
                        double toe_up_rad = 0.0);
/// The soles of the stand, both moved `shift_m` toward the kicking side and `down_m` down.
SolePair shifted_soles(const nao::LegGeometry& g, nao::Side kick, double shift_m,
                       double down_m);
/// Where the ball must lie: `forward_m` ahead of the kicking sole's centre at the
/// stand and `in_m` toward the support side, robot frame, m.
Eigen::Vector2d ball_spot_m(nao::RobotType type, KickFoot foot, double forward_m, double in_m);

/// The kick parameters' ranges: durations s, sole offsets m, angles deg.
struct Unit {
  static constexpr param_text::Range kDuration{0.02, 2.0};
  static constexpr param_text::Range kLength{-0.2, 0.2};
  static constexpr param_text::Range kAngle{-45.0, 45.0};
};
using param_text::Field;

/// A kick's `key: value` text over `base` (param_text::parse_fields); the `shape`
/// key says which kick the text is for and is read by parse_kick_shape.
template <class P, std::size_t N>
std::variant<P, KickParamsError> parse_fields(std::string_view text, const P& base,
                                              const std::array<Field<P>, N>& fields) {
  return param_text::parse_fields<KickParamsError>(text, base, fields, "shape");
}
using param_text::fields_text;
using param_text::last_value;

}  // namespace rc3d::agent::kick_poses
