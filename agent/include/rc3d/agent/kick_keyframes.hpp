#pragma once
// The kick motions: keyframes whose leg targets come from the leg IK (nao/'s
// leg_ik) of sole poses written in the walk's body axes (x forward, y left, z up,
// origin at the torso centre; rc3d/nao/frames.hpp). A kick stands from the walk's
// stand, moves the torso over the support foot, lifts the kicking foot back,
// swings it forward through the ball, brings it back and stands again.
//
// The swing is a sole path sampled once a cycle (one keyframe each), not one
// keyframe: a keyframe's ramp stops at its end, the path must not. Along it the
// sole runs from the lift pose to the follow-through with the half-cosine speed
// profile, fastest half way, where it is lowest (contact_up_m: the ball's height)
// and where the ball lies.
//
// A pass of up to kPassMax_m asks for a distance: the swing's duration sets the
// foot's speed, and pass_swing_s() inverts the measured distance-against-swing
// table of the IK kick (docs/results/kick.md).
//
// The long kick (a longer distance, or none) is the lifted kick (LiftKickParams):
// a pitched wind-up, the torso's lean and the support leg's extension growing
// along the swing, and a sole pitch at the swing's lowest point, so that the
// foot can meet the ball below its centre and lift it (a rolling ball slows three
// times faster than one in the air). The optimised shape does not lift it yet: it
// is longer than the IK kick by a faster foot (docs/results/kick.md).

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <variant>

#include "rc3d/agent/keyframe_motion.hpp"
#include "rc3d/agent/kick_request.hpp"
#include "rc3d/nao/joints.hpp"

namespace rc3d::agent {

/// The shape of a kick, for the right foot (the left one mirrors it). Sole
/// offsets are from the stand's soles, body axes, m; durations s.
struct KickParams {
  double shift_s = 0.45;        ///< torso over the support foot
  double shift_m = 0.055;       ///< both soles move this far toward the kicking side
  double shift_down_m = -0.01;  ///< ... and this far up (the support knee bends)
  double lift_s = 0.3;          ///< kicking foot up and back
  double lift_up_m = 0.05;
  double lift_back_m = 0.08;
  double swing_s = 0.16;          ///< through the ball, lift pose to follow-through
  double swing_forward_m = 0.15;  ///< follow-through: forward, ...
  double swing_up_m = 0.06;       ///< ... up
  double contact_up_m = 0.02;     ///< the sole half way along the swing (lowest)
  double swing_in_m = 0.0;        ///< toward the support foot at the swing's end
  double swing_toe_deg = 0.0;     ///< kicking foot pitch at the end of the swing (toes up > 0)
  double lean_deg = 0.0;          ///< both soles pitched so the torso leans forward
  double retract_s = 0.3;         ///< kicking foot back under the hip, still up
  double lower_s = 0.3;           ///< kicking foot down
  double unshift_s = 0.4;         ///< back into the stand
  /// Where the ball must lie for this kick: its centre relative to the kicking
  /// sole's centre at the stand, body axes (forward, toward the support side), m.
  double ball_forward_m = 0.17;
  double ball_in_m = 0.0;
};

/// The lifted long kick, for the right foot (the left one mirrors it). Sole
/// offsets are from the shifted stand's soles, in the support sole's axes (the
/// lean and the support leg's extension move both soles together), m; durations s.
struct LiftKickParams {
  double shift_s = 0.4;          ///< torso over the support foot
  double shift_m = 0.055;        ///< both soles move this far toward the kicking side
  double shift_down_m = -0.015;  ///< ... and this far up (the support knee bends)
  double windup_s = 0.3;         ///< kicking foot back and up
  double windup_back_m = 0.1;
  double windup_up_m = 0.06;
  double windup_toe_deg = -10.0;  ///< its pitch at the wind-up (toes up > 0)
  double swing_s = 0.2;           ///< wind-up to follow-through
  double contact_up_m = 0.005;    ///< the sole half way along the swing (lowest)
  double contact_toe_deg = 0.0;   ///< its pitch there
  double follow_forward_m = 0.18;  ///< the follow-through: forward, ...
  double follow_up_m = 0.1;        ///< ... up, ...
  double follow_toe_deg = 10.0;    ///< ... pitched
  double swing_in_m = 0.0;         ///< toward the support foot at the follow-through
  double lean_deg = 5.0;           ///< the torso leans forward this much over the swing
  double extend_m = 0.01;          ///< the support leg extends this much over the swing
  double retract_s = 0.3;          ///< kicking foot back under the hip, still up
  double lower_s = 0.3;            ///< kicking foot down
  double unshift_s = 0.4;          ///< back into the stand
  /// Where the ball must lie (as KickParams::ball_forward_m, ball_in_m).
  double ball_forward_m = 0.15;
  double ball_in_m = 0.0;
};

/// A kick's shape: the IK kick (the passes) or the lifted long kick.
using KickShape = std::variant<KickParams, LiftKickParams>;

/// Requests for at most this distance get an IK kick pass, longer ones the lifted kick, m.
inline constexpr double kPassMax_m = 3.0;

/// A malformed kick parameter text: which line, which key, why.
struct KickParamsError {
  int line = 0;
  std::string reason;
};

/// `key: value` lines (a YAML subset; `#` comments) over `base`; every key is
/// a KickParams field name, durations within [0.02, 2] s, lengths within
/// [-0.2, 0.2] m, angles within [-45, 45] deg.
std::variant<KickParams, KickParamsError> parse_kick_params(std::string_view text,
                                                            const KickParams& base);
/// The same text for `p` (every key), as parse_kick_params reads it.
std::string to_text(const KickParams& p);
/// As parse_kick_params, for the lifted kick (its keys are LiftKickParams's).
std::variant<LiftKickParams, KickParamsError> parse_lift_kick_params(std::string_view text,
                                                                     const LiftKickParams& base);
/// Every key of `p`, after a `shape: lift` line.
std::string to_text(const LiftKickParams& p);
/// A kick parameter file: `shape: lift` makes it a LiftKickParams text over the
/// defaults, `shape: ik` or no shape key a KickParams text.
std::variant<KickShape, KickParamsError> parse_kick_shape(std::string_view text);

/// The IK kick of `type` at its fastest swing (the optimised shape; docs/results/kick.md).
KickParams long_kick_params(nao::RobotType type);
/// The lifted long kick of `type` (the optimised shape; docs/results/kick.md).
LiftKickParams lift_kick_params(nao::RobotType type);

/// The swing duration that sends the ball `distance_m` with the long kick's
/// shape (linear between the measured points, clamped to the table's ends), s.
double pass_swing_s(nao::RobotType type, double distance_m);

/// The swing's path is sampled this often (the agent's cycle), s.
inline constexpr double kSwingSample_s = 0.02;
/// The swing's keyframes: swing_s / kSwingSample_s, at least 2.
int swing_samples(const KickParams& params);

/// The keyframes of one kick with `foot`, for `type`'s legs: shift, lift, the
/// swing's swing_samples(), retract, lower, stand.
KeyframeSequence kick_keyframes(nao::RobotType type, KickFoot foot, const KickParams& params);

/// The lifted kick's swing keyframes: swing_s / kSwingSample_s, at least 2.
int swing_samples(const LiftKickParams& params);
/// The keyframes of one lifted kick: shift, wind-up, the swing's swing_samples(),
/// retract, lower, stand.
KeyframeSequence kick_keyframes(nao::RobotType type, KickFoot foot, const LiftKickParams& params);
KeyframeSequence kick_keyframes(nao::RobotType type, KickFoot foot, const KickShape& shape);

/// The shape a request asks for: an IK kick pass of the wanted distance up to
/// kPassMax_m, else (or with no distance) the lifted long kick.
KickShape kick_params_for(nao::RobotType type, const KickRequest& request);

/// The ball's centre where `params` wants it, robot frame (x forward, y left,
/// origin under the torso centre at the stand), m.
Eigen::Vector2d kick_ball_position_m(nao::RobotType type, KickFoot foot, const KickParams& params);
Eigen::Vector2d kick_ball_position_m(nao::RobotType type, KickFoot foot,
                                     const LiftKickParams& params);
Eigen::Vector2d kick_ball_position_m(nao::RobotType type, KickFoot foot, const KickShape& shape);

}  // namespace rc3d::agent
