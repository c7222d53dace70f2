#pragma once
// The kick motions: keyframes for the legs. The weight shift, the retract and
// the lowering are sole poses in the walk's body axes (x forward, y left, z up,
// origin at the torso centre; rc3d/nao/frames.hpp) through the leg IK (nao/'s
// leg_ik); the wind-up and the swing are joint targets of the kicking leg's
// pitch joints, over the support leg's shifted pose.
//
// The swing is a joint path sampled once a cycle (one keyframe each), not one
// keyframe: a keyframe's ramp stops at its end, the swing must not. Along it the
// kicking leg's pitch joints run linearly from the wind-up to the contact pose
// (IK of the sole where it meets the ball) and on to the follow-through, the hip
// at one speed, the knee straightening as the foot reaches the ball.
//
// A pass asks for a distance: the swing's duration sets the foot's speed, and
// pass_swing_s() inverts the measured distance-against-swing table of the long
// kick's shape (docs/results/kick.md).

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <variant>

#include "rc3d/agent/keyframe_motion.hpp"
#include "rc3d/agent/kick_request.hpp"
#include "rc3d/nao/joints.hpp"

namespace rc3d::agent {

/// The shape of a kick, for the right foot (the left one mirrors it). Sole
/// offsets are from the shifted pose's kicking sole, in the support sole's
/// axes (forward, toward the support side, up), m; joint angles deg (pitch:
/// thigh forward > 0, knee bent < 0, toes up > 0); durations s.
///
/// The kick swings the whole leg through a contact pose: the kicking sole at
/// contact_forward_m / contact_up_m, flat but for contact_toe_deg (leg IK).
/// The wind-up takes the hip back from it and folds the knee; the swing runs
/// linearly in joint space from the wind-up through the contact pose to the
/// follow-through (hip further forward, knee straighter), the hip at one speed
/// throughout. The support knee straightens and the torso leans back over the
/// support foot during wind-up and swing.
struct KickParams {
  double shift_s = 0.4;          ///< torso over the support foot
  double shift_m = 0.055;        ///< both soles move this far toward the kicking side
  double shift_down_m = -0.015;  ///< ... and this far up (the support knee bends)
  double support_knee_deg = 10.0;  ///< the support knee straightens by this, hip and ankle half each
  double lean_back_deg = 0.0;      ///< the torso leans back by this over the support foot
  double windup_s = 0.3;           ///< kicking leg back and folded
  double windup_hip_deg = 40.0;    ///< hip pitch behind the contact pose's
  double windup_knee_deg = 30.0;   ///< knee folded further than the contact pose's
  double windup_ankle_deg = 10.0;  ///< ankle pitch added to the contact pose's
  double swing_s = 0.25;           ///< wind-up to follow-through (the joints may lag)
  double follow_hip_deg = 30.0;    ///< hip pitch past the contact pose's
  double follow_knee_deg = 20.0;   ///< knee straighter than the contact pose's
  double follow_ankle_deg = -10.0; ///< ankle pitch added to the contact pose's
  double contact_forward_m = 0.03;  ///< the kicking sole at contact: forward, ...
  double contact_up_m = 0.03;       ///< ... up (the foot box is 0.02 m high), ...
  double contact_in_m = 0.0;        ///< ... toward the support foot
  double contact_toe_deg = 0.0;     ///< its pitch at contact (toes up > 0)
  double retract_s = 0.3;           ///< kicking foot back under the hip, retract_up_m up (IK)
  double retract_up_m = 0.04;
  double lower_s = 0.3;    ///< kicking foot down
  double unshift_s = 0.4;  ///< back into the stand
  /// Where the ball must lie for this kick: its centre relative to the kicking
  /// sole's centre at the stand, body axes (forward, toward the support side), m.
  double ball_forward_m = 0.15;
  double ball_in_m = 0.0;
};

/// A malformed kick parameter text: which line, which key, why.
struct KickParamsError {
  int line = 0;
  std::string reason;
};

/// `key: value` lines (a YAML subset; `#` comments) over `base`; every key is
/// a KickParams field name, durations within [0.02, 2] s, lengths within
/// [-0.2, 0.2] m, angles within
/// [-45, 45] deg, joint angle offsets within [-90, 90] deg.
std::variant<KickParams, KickParamsError> parse_kick_params(std::string_view text,
                                                            const KickParams& base);
/// The same text for `p` (every key), as parse_kick_params reads it.
std::string to_text(const KickParams& p);

/// The long kick of `type` (the optimised shape; docs/results/kick.md).
KickParams long_kick_params(nao::RobotType type);

/// The swing duration that sends the ball `distance_m` with the long kick's
/// shape (linear between the measured points, clamped to the table's ends), s.
double pass_swing_s(nao::RobotType type, double distance_m);

/// The swing's joint path is sampled this often (the agent's cycle), s.
inline constexpr double kSwingSample_s = 0.02;
/// The swing's keyframes: swing_s / kSwingSample_s, at least 2.
int swing_samples(const KickParams& params);

/// The keyframes of one kick with `foot`, for `type`'s legs: shift, wind-up,
/// the swing's swing_samples(), retract, lower, stand.
KeyframeSequence kick_keyframes(nao::RobotType type, KickFoot foot, const KickParams& params);

/// The shape a request asks for: the long kick, or its pass of the wanted distance.
KickParams kick_params_for(nao::RobotType type, const KickRequest& request);

/// The ball's centre where `params` wants it, robot frame (x forward, y left,
/// origin under the torso centre at the stand), m.
Eigen::Vector2d kick_ball_position_m(nao::RobotType type, KickFoot foot, const KickParams& params);

}  // namespace rc3d::agent
