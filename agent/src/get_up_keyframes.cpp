// Keyframes of the fall motions (get_up_keyframes.hpp). Each pose lists the left
// joints in the left side's own sign convention; both() adds the right joint
// with the mirror sign of nao-model.md §3.1 (roll and yaw joints flip).
#include "rc3d/agent/get_up_keyframes.hpp"

#include <numbers>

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

/// Hip pitch, knee and ankle pitch of both legs, degrees.
struct Legs {
  double hip_deg, knee_deg, ankle_deg;
};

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
  Pose& legs(const Legs& l) { return legs(l.hip_deg, l.knee_deg, l.ankle_deg); }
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
  return std::move(Pose(duration_s).legs(40, -80, 40).arms(-90, 8).head(0).hold(1.0));
}

/// Types 1 and 3 (nao-model.md §4): thighs 18-28 mm, shanks 18-28 mm and upper
/// arms 37-56 mm longer than type 0's, the same boxes and masses.
bool long_limbs(nao::RobotType type) {
  return type == nao::RobotType::kType1 || type == nao::RobotType::kType3;
}

/// From the V-shaped squat both get-ups reach (hip yaw-pitch -90 deg, knees
/// folded, hands on the ground) to the stand: a still deep squat, a half squat,
/// the stand. Each step keeps the hips above the ankles with flat feet: shank
/// forward by the ankle angle, thigh back by -(knee + ankle), so 0.10 sin(ankle) ~
/// 0.12 sin(-(knee + ankle)); the trunk leans forward by hip + knee + ankle and
/// keeps the centre of mass over the feet. Rising in one move from the V tipped
/// the robot over its heels or toes in about one get-up in three (simserver-lite,
/// seeds 1-6).
struct RiseShape {
  double squat_arms_deg;  ///< shoulder pitch in the squat (0: arms forward)
  double squat_s;
  Legs squat;
  double half_s;
  Legs half;
  double stand_s;
};

/// Durations for types 0, 2 and 4: the shortest that got up at the first attempt
/// in 48 of 48 falls each way (type 0, seeds 1-8); the squat and the half-way pose
/// 20-30 % faster fell in one get-up in three. Type 4 (toes) tipped forward onto
/// its hands in the squat with the arms forward (got up from 0 of 60 falls, seeds
/// 1-5); arms 30 deg down: 110 of 120 (seeds 1-10, an older tree). Types 1 and 3: a shallower
/// squat ankle (trunk 25 deg forward instead of 40), found by a (1+1) search over
/// these numbers together with the front fold (type 1 and 3, seed 1) and rounded;
/// with type 0's rise neither got up from any fall (0/30 each way, seeds 1-5).
/// Type 4 with type 0's squat and half squat (arms 30 deg down) got up from 49 and
/// 46 of 60 falls (seeds 1-10); the same search from there (scored on first
/// attempts, type 4, seed 1, front and back) found a hip 5 deg more bent in the
/// squat, a half squat with the trunk nearly upright (5 deg forward) and slightly
/// shorter durations.
RiseShape rise_shape(nao::RobotType type) {
  if (long_limbs(type)) return {-10, 0.75, {95, -130, 60}, 0.6, {58, -105, 50}, 0.37};
  if (type == nao::RobotType::kType4) return {-30, 0.73, {100, -130, 75}, 0.5, {46, -100, 59}, 0.36};
  return {0, 0.85, {95, -130, 75}, 0.56, {60, -100, 55}, 0.3};
}

void rise(KeyframeSequence& s, nao::RobotType type) {
  const RiseShape r = rise_shape(type);
  s.push_back(Pose(r.squat_s).arms(r.squat_arms_deg, 10).legs(r.squat).hold(1.0).frame);
  s.push_back(Pose(r.half_s).legs(r.half).frame);  // half way up
  s.push_back(stand(r.stand_s).frame);
}

/// The front get-up to the V: fold the legs under the hips with the hands under
/// the shoulders, open the thighs with the hip yaw-pitch joints (the torso rises
/// between them), sit into the V on the feet (hip yaw-pitch -90 deg).
struct FrontFold {
  double fold_s, fold_arms_deg;
  Legs fold;
  double open_s, open_arms_deg, open_hip_yaw_pitch_deg;
  double shoulder_roll_deg;  ///< outward, while opening and sitting
  double sit_s, sit_arms_deg;
  Legs sit;
};

/// Type 0's fold brought the longer-legged types 1 and 3 onto head and feet,
/// upside down (torso tilt 110-150 deg, 0 of 30 falls got up). Theirs folds more
/// slowly with the arms 30 deg further down (below the shoulders), opens the V to
/// -80 deg first and sits with the hips half open (47 deg) and the ankles
/// plantar-flexed (-20 deg): that tips them over the head onto the back, from
/// where get_up_front_keyframes goes on with the back get-up (found by the search
/// of rise_shape, which scored getting up at all; 60 of 60 falls each, seeds 1-10).
FrontFold front_fold(nao::RobotType type) {
  if (long_limbs(type))
    return {0.68, 30, {93, -117, 75}, 0.21, -30, -80, 15, 0.3, -5, {47, -130, -20}};
  return {0.42, 0, {100, -130, 75}, 0.28, -20, -90, 10, 0.42, -35, {100, -130, 0}};
}

KeyframeSequence sequence(std::initializer_list<Pose> poses) {
  KeyframeSequence s;
  for (const auto& p : poses) s.push_back(p.frame);
  return s;
}

}  // namespace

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

KeyframeSequence get_up_front_keyframes(nao::RobotType type) {
  using J = JointId;
  const FrontFold f = front_fold(type);
  const double roll = f.shoulder_roll_deg;
  KeyframeSequence s = sequence({
      Pose(f.fold_s).arms(f.fold_arms_deg, 10).legs(f.fold).head(0),
      Pose(f.open_s).arms(f.open_arms_deg, roll).both(J::kLHipYawPitch, f.open_hip_yaw_pitch_deg),
      Pose(f.sit_s).arms(f.sit_arms_deg, roll).both(J::kLHipYawPitch, -90)
          .both(J::kLHipPitch, f.sit.hip_deg).both(J::kLKneePitch, f.sit.knee_deg)
          .both(J::kLAnklePitch, f.sit.ankle_deg).hold(1.0),
  });
  if (long_limbs(type)) {
    // The fold tips types 1 and 3 over the head onto the back: lie straight there
    // until still, then get up from the back.
    s.push_back(Pose(0.4).legs(0, 0, 0).arms(-90).head(0).hold(1.0).frame);
    for (const auto& k : get_up_back_keyframes(type)) s.push_back(k);
    return s;
  }
  rise(s, type);
  return s;
}

KeyframeSequence get_up_back_keyframes(nao::RobotType type) {
  using J = JointId;
  KeyframeSequence s = sequence({
      Pose(0.28).arms(90).legs(90, 0, 0).head(0),  // arms above the head, legs up
      Pose(0.28).arms(0).legs(100, -130, 75).both(J::kLHipYawPitch, -90),  // tuck, fold forward
      Pose(0.35).arms(40),  // the arms push the torso up over the folded legs
      Pose(0.42).arms(-35, 10).both(J::kLHipYawPitch, -90).both(J::kLAnklePitch, 0).hold(1.0),
  });
  rise(s, type);
  return s;
}

KeyframeSequence roll_over_keyframes(nao::RobotType /*type*/) {
  // From either side: arms and legs forward put the mass in front, it tips face down.
  return sequence({Pose(0.5).arms(0).legs(70, 0, 0).head(0), Pose(0.4),
                   Pose(0.4).arms(-90).legs(0, 0, 0)});
}

}  // namespace rc3d::agent
