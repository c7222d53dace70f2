#pragma once
// The keyframes of the fall motions for the NAO of nao-model.md (joint signs of
// §3.1; angles in radians): tipping over on purpose, the lying pose, getting up
// from the front and from the back, rolling off a side. Tuned in simserver-lite
// for robot type 0 (optimised by ./run optimize get-up; type 2 and type 4's
// front get-up run it too); type 4's back get-up has its own rise, the
// longer-limbed types 1 and 3 their own front fold and rise
// (docs/results/get-up.md gives what was measured for each type). The get-ups'
// durations and key angles are a GetUpParams, which a text file can replace
// (rc3d-agent --get-up-params, ./run optimize get-up).

#include <string>
#include <string_view>
#include <variant>

#include "rc3d/agent/keyframe_motion.hpp"

namespace rc3d::agent {

/// The shape of both get-ups: durations in s, joint angles in degrees (both
/// sides, the left side's sign convention; shoulder pitch 0 = arms forward, -90 =
/// along the body), hold maxima in s (hold the pose until the gyro is quiet, at
/// most this long; 0 = no hold). The defaults are the hand-set get-up that the
/// other types' built-in shapes start from; type 0's built-in shape is the one
/// ./run optimize get-up found (get_up_params).
struct GetUpParams {
  /// After a fall, lie at least this long (and until the gyro is quiet) before
  /// choosing the get-up (MotionSelector).
  double settle_min_s = 0.4;
  // From the front: fold the legs under the hips with the hands under the
  // shoulders, open the thighs with the hip yaw-pitch joints, sit into the V.
  double front_fold_s = 0.42;
  double front_fold_arms_deg = 0;
  double front_fold_hip_deg = 100, front_fold_knee_deg = -130, front_fold_ankle_deg = 75;
  double front_open_s = 0.28;
  double front_open_arms_deg = -20;
  double front_open_hip_yaw_pitch_deg = -90;
  double front_shoulder_roll_deg = 10;  ///< outward, while opening and sitting
  double front_sit_s = 0.42;
  double front_sit_arms_deg = -35;
  double front_sit_hip_deg = 100, front_sit_knee_deg = -130, front_sit_ankle_deg = 0;
  double front_sit_hold_s = 1.0;
  // From the back: arms above the head and legs up, tuck and fold forward (hip
  // yaw-pitch -90 deg), the arms push the torso over the folded legs, sit into the V.
  double back_lift_s = 0.28;
  double back_tuck_s = 0.28;
  double back_push_s = 0.35;
  double back_push_arms_deg = 40;
  double back_sit_s = 0.42;
  double back_sit_arms_deg = -35;
  double back_sit_hold_s = 1.0;
  // The rise from the V, shared: a still deep squat, a half squat, the walk's stand.
  double squat_s = 0.85;
  double squat_arms_deg = 0;
  double squat_hip_deg = 95, squat_knee_deg = -130, squat_ankle_deg = 75;
  double squat_hold_s = 1.0;
  double half_s = 0.56;
  double half_hip_deg = 60, half_knee_deg = -100, half_ankle_deg = 55;
  double stand_s = 0.3;
  double stand_hold_s = 1.0;
};

/// The built-in get-up shape of `type` (its back get-up and its wait lying down) ...
GetUpParams get_up_params(nao::RobotType type);
/// ... and of its front get-up: the same but for type 4, whose front get-up runs
/// type 0's shape (it rises from the back with its own).
GetUpParams get_up_front_params(nao::RobotType type);

/// A malformed get-up parameter text: which line, why.
struct GetUpParamsError {
  int line = 0;
  std::string reason;
};

/// `key: value` lines (a YAML subset; `#` comments) over `base`; every key is a
/// GetUpParams field name, durations within [0.02, 2] s, holds within [0, 3] s,
/// angles within [-180, 180] deg.
std::variant<GetUpParams, GetUpParamsError> parse_get_up_params(std::string_view text,
                                                                const GetUpParams& base);
/// The same text for `p` (every key), as parse_get_up_params reads it.
std::string to_text(const GetUpParams& p);

/// Tip over forward / backward from standing or walking.
KeyframeSequence fall_front_keyframes(nao::RobotType type);
KeyframeSequence fall_back_keyframes(nao::RobotType type);
/// Straight body, arms along it: a pose that lies still on the front or the back.
KeyframeSequence lying_keyframes(nao::RobotType type);
/// From lying face down (face up) to standing in the walk's start posture, with
/// `type`'s built-in shape ...
KeyframeSequence get_up_front_keyframes(nao::RobotType type);
KeyframeSequence get_up_back_keyframes(nao::RobotType type);
/// ... or with `shape` (types 1 and 3 roll from the front onto the back and go on
/// with the back get-up, whatever the shape).
KeyframeSequence shaped_get_up_front(nao::RobotType type, const GetUpParams& shape);
KeyframeSequence shaped_get_up_back(nao::RobotType type, const GetUpParams& shape);
/// From lying on a side onto the front or back.
KeyframeSequence roll_over_keyframes(nao::RobotType type);

}  // namespace rc3d::agent
