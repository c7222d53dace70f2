// Keyframes of the fall motions (get_up_keyframes.hpp). Each pose lists the left
// joints in the left side's own sign convention; both() adds the right joint
// with the mirror sign of nao-model.md §3.1 (roll and yaw joints flip).
#include "rc3d/agent/get_up_keyframes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "param_text.hpp"

namespace rc3d::agent {
namespace {

using nao::JointId;
constexpr double kDeg = std::numbers::pi / 180.0;

/// The right-side twin of a left joint, and whether its sign flips.
struct Twin {
  JointId right;
  double sign;
};
Twin twin(JointId left) {
  const int i = nao::index(left);
  const bool arm =
      i >= nao::index(JointId::kLShoulderPitch) && i <= nao::index(JointId::kLElbowRoll);
  const JointId right = nao::joint_at(arm ? i + 4 : i + 6);
  const bool flips = left == JointId::kLShoulderRoll || left == JointId::kLElbowYaw ||
                     left == JointId::kLElbowRoll || left == JointId::kLHipRoll ||
                     left == JointId::kLAnkleRoll;
  return {right, flips ? -1.0 : 1.0};
}

/// One keyframe being written: its duration in s, joint angles in degrees (this
/// file only; the Keyframe holds radians); both(left joint, deg) sets both sides.
struct Pose {
  Keyframe frame;
  explicit Pose(double duration_s) { frame.duration_s = duration_s; }
  Pose& both(JointId left, double deg) {
    const Twin t = twin(left);
    frame.targets.push_back({left, deg * kDeg});
    frame.targets.push_back({t.right, t.sign * deg * kDeg});
    return *this;
  }
  Pose& one(JointId joint, double deg) {
    frame.targets.push_back({joint, deg * kDeg});
    return *this;
  }
  /// Hip pitch, knee, ankle pitch of both legs; hip yaw-pitch, hip and ankle roll zero.
  Pose& legs(double hip_deg, double knee_deg, double ankle_deg) {
    return both(JointId::kLHipYawPitch, 0)
        .both(JointId::kLHipRoll, 0)
        .both(JointId::kLHipPitch, hip_deg)
        .both(JointId::kLKneePitch, knee_deg)
        .both(JointId::kLAnklePitch, ankle_deg)
        .both(JointId::kLAnkleRoll, 0);
  }
  /// Shoulder pitch and roll of both arms (roll: outward positive), elbows straight.
  Pose& arms(double pitch_deg, double roll_out_deg = 0, double elbow_flex_deg = 0) {
    return both(JointId::kLShoulderPitch, pitch_deg)
        .both(JointId::kLShoulderRoll, roll_out_deg)
        .both(JointId::kLElbowYaw, 0)
        .both(JointId::kLElbowRoll, -elbow_flex_deg);
  }
  Pose& hold(double max_s) {
    frame.hold_until_still_max_s = max_s;
    return *this;
  }
  Pose& head(double pitch_deg) {
    return one(JointId::kHeadYaw, 0).one(JointId::kHeadPitch, pitch_deg);
  }
};

/// The walk's stand, crouched (torso about 0.33 m up, feet flat, trunk upright:
/// hip + knee + ankle = 0): the walk engine blends from here without a jump.
Pose stand(double duration_s) {
  return std::move(Pose(duration_s).legs(40, -80, 40).arms(-90, 8).head(0));
}

/// Types 1 and 3 (nao-model.md §4): thighs 18-28 mm, shanks 18-28 mm and upper
/// arms 37-56 mm longer than type 0's, the same boxes and masses.
bool long_limbs(nao::RobotType type) {
  return type == nao::RobotType::kType1 || type == nao::RobotType::kType3;
}

/// The hand-set rise (GetUpParams' defaults, type 4's durations): the shortest
/// that got up at the first attempt in 48 of 48 falls each way (type 0, seeds 1-8);
/// the squat and the half-way pose 20-30 % faster fell in one get-up in three (the
/// optimiser's faster rise of optimised_type0 moves the angles too). Type 4 (toes) tipped
/// forward onto its hands in the squat with the arms forward (got up from 0 of 60
/// falls, seeds 1-5); arms 30 deg down: 110 of 120 (seeds 1-10, an older tree).
/// Types 1 and 3: a shallower squat ankle (trunk 25 deg forward instead of 40),
/// found by a (1+1) search over these numbers together with the front fold (type 1
/// and 3, seed 1) and rounded; with type 0's rise neither got up from any fall
/// (0/30 each way, seeds 1-5). Type 4 with type 0's squat and half squat (arms 30
/// deg down) got up from 49 and 46 of 60 falls (seeds 1-10); the same search from
/// there (scored on first attempts, type 4, seed 1, front and back) found a hip 5
/// deg more bent in the squat, a half squat with the trunk nearly upright (5 deg
/// forward) and slightly shorter durations.
void set_rise(GetUpParams& p, double squat_arms_deg, double squat_s, double squat_hip_deg,
              double squat_ankle_deg, double half_s, double half_hip_deg, double half_knee_deg,
              double half_ankle_deg, double stand_s) {
  p.squat_arms_deg = squat_arms_deg;
  p.squat_s = squat_s;
  p.squat_hip_deg = squat_hip_deg;
  p.squat_ankle_deg = squat_ankle_deg;
  p.half_s = half_s;
  p.half_hip_deg = half_hip_deg;
  p.half_knee_deg = half_knee_deg;
  p.half_ankle_deg = half_ankle_deg;
  p.stand_s = stand_s;
}

/// Type 0's fold brought the longer-legged types 1 and 3 onto head and feet,
/// upside down (torso tilt 110-150 deg, 0 of 30 falls got up). Theirs folds more
/// slowly with the arms 30 deg further down (below the shoulders), opens the V to
/// -80 deg first and sits with the hips half open (47 deg) and the ankles
/// plantar-flexed (-20 deg): that tips them over the head onto the back, from
/// where shaped_get_up_front goes on with the back get-up (found by the search
/// of set_rise, which scored getting up at all; 60 of 60 falls each, seeds 1-10).
void set_long_limbed_front_fold(GetUpParams& p) {
  p.front_fold_s = 0.68;
  p.front_fold_arms_deg = 30;
  p.front_fold_hip_deg = 93;
  p.front_fold_knee_deg = -117;
  p.front_open_s = 0.21;
  p.front_open_arms_deg = -30;
  p.front_open_hip_yaw_pitch_deg = -80;
  p.front_shoulder_roll_deg = 15;
  p.front_sit_s = 0.3;
  p.front_sit_arms_deg = -5;
  p.front_sit_hip_deg = 47;
  p.front_sit_ankle_deg = -20;
}

/// Type 0's get-up as ./run optimize get-up found it (22 generations x 10
/// candidates, seeds 11-12, three falls each way; docs/results/get-up.md), rounded
/// to 0.01 s and whole degrees, with two of the hand-set numbers kept: the front
/// fold in 0.42 s (the optimiser's 0.25 s tipped the robot over its head in 25 of
/// 60 falls on seeds 101-110) and the 0.4 s lying (0.27 s started the get-up while
/// the body still rebounded from the fall, 5 of 60).
GetUpParams optimised_type0() {
  return GetUpParams{.settle_min_s = 0.4,
                     .front_fold_s = 0.42,
                     .front_fold_arms_deg = 0,
                     .front_fold_hip_deg = 100,
                     .front_fold_knee_deg = -130,
                     .front_fold_ankle_deg = 75,
                     .front_open_s = 0.32,
                     .front_open_arms_deg = -20,
                     .front_open_hip_yaw_pitch_deg = -90,
                     .front_shoulder_roll_deg = 10,
                     .front_sit_s = 0.43,
                     .front_sit_arms_deg = -34,
                     .front_sit_hip_deg = 100,
                     .front_sit_knee_deg = -130,
                     .front_sit_ankle_deg = 0,
                     .front_sit_hold_s = 0.36,
                     .back_lift_s = 0.18,
                     .back_tuck_s = 0.24,
                     .back_push_s = 0.22,
                     .back_push_arms_deg = 18,
                     .back_sit_s = 0.42,
                     .back_sit_arms_deg = -24,
                     .back_sit_hold_s = 0.81,
                     .squat_s = 0.67,
                     .squat_arms_deg = -3,
                     .squat_hip_deg = 83,
                     .squat_knee_deg = -130,
                     .squat_ankle_deg = 55,
                     .squat_hold_s = 0.63,
                     .half_s = 0.37,
                     .half_hip_deg = 51,
                     .half_knee_deg = -99,
                     .half_ankle_deg = 46,
                     .stand_s = 0.18,
                     .stand_hold_s = 0.76};
}

/// The get-up parameters' ranges: durations s, holds (and the lying wait) s, angles deg.
struct Unit {
  static constexpr param_text::Range kDuration{0.02, 2.0};
  static constexpr param_text::Range kHold{0.0, 3.0};
  static constexpr param_text::Range kAngle{-180.0, 180.0};
};
using Field = param_text::Field<GetUpParams>;
constexpr std::array kFields{
    Field{"settle_min_s", &GetUpParams::settle_min_s, Unit::kHold},
    Field{"front_fold_s", &GetUpParams::front_fold_s, Unit::kDuration},
    Field{"front_fold_arms_deg", &GetUpParams::front_fold_arms_deg, Unit::kAngle},
    Field{"front_fold_hip_deg", &GetUpParams::front_fold_hip_deg, Unit::kAngle},
    Field{"front_fold_knee_deg", &GetUpParams::front_fold_knee_deg, Unit::kAngle},
    Field{"front_fold_ankle_deg", &GetUpParams::front_fold_ankle_deg, Unit::kAngle},
    Field{"front_open_s", &GetUpParams::front_open_s, Unit::kDuration},
    Field{"front_open_arms_deg", &GetUpParams::front_open_arms_deg, Unit::kAngle},
    Field{"front_open_hip_yaw_pitch_deg", &GetUpParams::front_open_hip_yaw_pitch_deg, Unit::kAngle},
    Field{"front_shoulder_roll_deg", &GetUpParams::front_shoulder_roll_deg, Unit::kAngle},
    Field{"front_sit_s", &GetUpParams::front_sit_s, Unit::kDuration},
    Field{"front_sit_arms_deg", &GetUpParams::front_sit_arms_deg, Unit::kAngle},
    Field{"front_sit_hip_deg", &GetUpParams::front_sit_hip_deg, Unit::kAngle},
    Field{"front_sit_knee_deg", &GetUpParams::front_sit_knee_deg, Unit::kAngle},
    Field{"front_sit_ankle_deg", &GetUpParams::front_sit_ankle_deg, Unit::kAngle},
    Field{"front_sit_hold_s", &GetUpParams::front_sit_hold_s, Unit::kHold},
    Field{"back_lift_s", &GetUpParams::back_lift_s, Unit::kDuration},
    Field{"back_tuck_s", &GetUpParams::back_tuck_s, Unit::kDuration},
    Field{"back_push_s", &GetUpParams::back_push_s, Unit::kDuration},
    Field{"back_push_arms_deg", &GetUpParams::back_push_arms_deg, Unit::kAngle},
    Field{"back_sit_s", &GetUpParams::back_sit_s, Unit::kDuration},
    Field{"back_sit_arms_deg", &GetUpParams::back_sit_arms_deg, Unit::kAngle},
    Field{"back_sit_hold_s", &GetUpParams::back_sit_hold_s, Unit::kHold},
    Field{"squat_s", &GetUpParams::squat_s, Unit::kDuration},
    Field{"squat_arms_deg", &GetUpParams::squat_arms_deg, Unit::kAngle},
    Field{"squat_hip_deg", &GetUpParams::squat_hip_deg, Unit::kAngle},
    Field{"squat_knee_deg", &GetUpParams::squat_knee_deg, Unit::kAngle},
    Field{"squat_ankle_deg", &GetUpParams::squat_ankle_deg, Unit::kAngle},
    Field{"squat_hold_s", &GetUpParams::squat_hold_s, Unit::kHold},
    Field{"half_s", &GetUpParams::half_s, Unit::kDuration},
    Field{"half_hip_deg", &GetUpParams::half_hip_deg, Unit::kAngle},
    Field{"half_knee_deg", &GetUpParams::half_knee_deg, Unit::kAngle},
    Field{"half_ankle_deg", &GetUpParams::half_ankle_deg, Unit::kAngle},
    Field{"stand_s", &GetUpParams::stand_s, Unit::kDuration},
    Field{"stand_hold_s", &GetUpParams::stand_hold_s, Unit::kHold},
};

/// From the V-shaped squat both get-ups reach (hip yaw-pitch -90 deg, knees
/// folded, hands on the ground) to the stand: a still deep squat, a half squat,
/// the stand. Each step keeps the hips above the ankles with flat feet: shank
/// forward by the ankle angle, thigh back by -(knee + ankle), so 0.10 sin(ankle) ~
/// 0.12 sin(-(knee + ankle)); the trunk leans forward by hip + knee + ankle and
/// keeps the centre of mass over the feet. Rising in one move from the V tipped
/// the robot over its heels or toes in about one get-up in three (simserver-lite,
/// seeds 1-6).
void rise(KeyframeSequence& s, const GetUpParams& p) {
  s.push_back(Pose(p.squat_s)
                  .arms(p.squat_arms_deg, 10)
                  .legs(p.squat_hip_deg, p.squat_knee_deg, p.squat_ankle_deg)
                  .hold(p.squat_hold_s)
                  .frame);
  s.push_back(Pose(p.half_s).legs(p.half_hip_deg, p.half_knee_deg, p.half_ankle_deg).frame);
  s.push_back(stand(p.stand_s).hold(p.stand_hold_s).frame);
}

KeyframeSequence sequence(std::initializer_list<Pose> poses) {
  KeyframeSequence s;
  for (const auto& p : poses) s.push_back(p.frame);
  return s;
}

}  // namespace

GetUpParams get_up_params(nao::RobotType type) {
  // Type 2 (type 0's geometry) with the optimised shape: 60 of 60 first attempts
  // each way on seeds 101-110 (docs/results/get-up.md).
  if (type == nao::RobotType::kType0 || type == nao::RobotType::kType2) return optimised_type0();
  GetUpParams p;
  if (long_limbs(type)) {
    set_long_limbed_front_fold(p);
    set_rise(p, -10, 0.75, 95, 60, 0.6, 58, -105, 50, 0.37);
  } else if (type == nao::RobotType::kType4) {
    set_rise(p, -30, 0.73, 100, 75, 0.5, 46, -100, 59, 0.36);
  }
  return p;
}

/// Type 4 from the front with type 0's optimised shape: 60 of 60 first attempts
/// (52 of 60 with its own), from the back 22 of 60 (53 of 60 with its own; seeds
/// 101-110, docs/results/get-up.md).
GetUpParams get_up_front_params(nao::RobotType type) {
  return type == nao::RobotType::kType4 ? optimised_type0() : get_up_params(type);
}

std::variant<GetUpParams, GetUpParamsError> parse_get_up_params(std::string_view text,
                                                                const GetUpParams& base) {
  return param_text::parse_fields<GetUpParamsError>(text, base, kFields);
}

std::string to_text(const GetUpParams& p) { return param_text::fields_text(p, kFields, ""); }

KeyframeSequence fall_front_keyframes(nao::RobotType /*type*/) {
  // Ankles dorsiflexed tip the legs forward over the toes, the hips bend the torso after them.
  return sequence({Pose(0.25).legs(40, 0, 25).arms(-90).head(0), Pose(2.0).legs(40, 0, 25)});
}

KeyframeSequence fall_back_keyframes(nao::RobotType /*type*/) {
  return sequence({Pose(0.25).legs(-20, 0, -30).arms(-90).head(0), Pose(2.0).legs(-20, 0, -30)});
}

KeyframeSequence lying_keyframes(nao::RobotType /*type*/) {
  return sequence({Pose(0.4).legs(0, 0, 0).arms(-90).head(0)});
}

KeyframeSequence shaped_get_up_front(nao::RobotType type, const GetUpParams& p) {
  using J = JointId;
  const double roll = p.front_shoulder_roll_deg;
  KeyframeSequence s = sequence({
      Pose(p.front_fold_s)
          .arms(p.front_fold_arms_deg, 10)
          .legs(p.front_fold_hip_deg, p.front_fold_knee_deg, p.front_fold_ankle_deg)
          .head(0),
      Pose(p.front_open_s)
          .arms(p.front_open_arms_deg, roll)
          .both(J::kLHipYawPitch, p.front_open_hip_yaw_pitch_deg),
      Pose(p.front_sit_s)
          .arms(p.front_sit_arms_deg, roll)
          .both(J::kLHipYawPitch, -90)
          .both(J::kLHipPitch, p.front_sit_hip_deg)
          .both(J::kLKneePitch, p.front_sit_knee_deg)
          .both(J::kLAnklePitch, p.front_sit_ankle_deg)
          .hold(p.front_sit_hold_s),
  });
  if (long_limbs(type)) {
    // The fold tips types 1 and 3 over the head onto the back: lie straight there
    // until still, then get up from the back.
    s.push_back(Pose(0.4).legs(0, 0, 0).arms(-90).head(0).hold(1.0).frame);
    for (const auto& k : shaped_get_up_back(type, p)) s.push_back(k);
    return s;
  }
  rise(s, p);
  return s;
}

KeyframeSequence shaped_get_up_back(nao::RobotType /*type*/, const GetUpParams& p) {
  using J = JointId;
  KeyframeSequence s = sequence({
      Pose(p.back_lift_s).arms(90).legs(90, 0, 0).head(0),  // arms above the head, legs up
      Pose(p.back_tuck_s).arms(0).legs(100, -130, 75).both(J::kLHipYawPitch, -90),  // tuck, fold
                                                                                    // forward
      Pose(p.back_push_s)
          .arms(p.back_push_arms_deg),  // the arms push the torso up over the folded legs
      Pose(p.back_sit_s)
          .arms(p.back_sit_arms_deg, 10)
          .both(J::kLHipYawPitch, -90)
          .both(J::kLAnklePitch, 0)
          .hold(p.back_sit_hold_s),
  });
  rise(s, p);
  return s;
}

KeyframeSequence get_up_front_keyframes(nao::RobotType type) {
  return shaped_get_up_front(type, get_up_front_params(type));
}

KeyframeSequence get_up_back_keyframes(nao::RobotType type) {
  return shaped_get_up_back(type, get_up_params(type));
}

KeyframeSequence roll_over_keyframes(nao::RobotType /*type*/) {
  // From either side: arms and legs forward put the mass in front, it tips face down.
  return sequence(
      {Pose(0.5).arms(0).legs(70, 0, 0).head(0), Pose(0.4), Pose(0.4).arms(-90).legs(0, 0, 0)});
}

}  // namespace rc3d::agent
