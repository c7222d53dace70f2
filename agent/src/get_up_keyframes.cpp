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
  return std::move(Pose(duration_s).legs(40, -80, 40).arms(-90, 8).head(0).hold(1.0));
}

/// From the V-shaped squat both get-ups reach (hip yaw-pitch -90 deg, knees
/// folded, hands on the ground) to the stand. Each step keeps the hips above the
/// ankles with flat feet: shank forward by the ankle angle, thigh back by
/// -(knee + ankle), so 0.10 sin(ankle) ~ 0.12 sin(-(knee + ankle)); the trunk leans
/// forward by hip + knee + ankle and keeps the centre of mass over the feet. Rising
/// in one move from the V tipped the robot over its heels or toes in about one
/// get-up in three (simserver-lite, seeds 1-6). Durations: the shortest that got
/// up at the first attempt in 48 of 48 falls each way (seeds 1-8); the squat and
/// the half-way pose 20-30 % faster fell in one get-up in three.
void rise(KeyframeSequence& s, nao::RobotType type) {
  // Deep squat on flat feet, legs closed, trunk 40 deg forward; still before rising.
  // Type 4 (toes) tipped forward here onto its hands with the arms forward (got
  // up from 0 of 60 falls, seeds 1-5); arms 30 deg down: 110 of 120 (seeds 1-10).
  const double arms_deg = type == nao::RobotType::kType4 ? -30 : 0;
  s.push_back(Pose(0.85).arms(arms_deg, 10).legs(95, -130, 75).hold(1.0).frame);
  s.push_back(Pose(0.56).legs(60, -100, 55).frame);  // half way up, trunk 15 deg forward
  s.push_back(stand(0.3).frame);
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
  KeyframeSequence s = sequence({
      // Knees and ankles folded under the hips, hands under the shoulders.
      Pose(0.42).arms(0, 10).legs(100, -130, 75).head(0),
      // Hip yaw-pitch opens the thighs into a V: the torso rises between them.
      Pose(0.28).arms(-20, 10).both(J::kLHipYawPitch, -90),
      Pose(0.42).arms(-35, 10).both(J::kLHipYawPitch, -90).both(J::kLAnklePitch, 0).hold(1.0),
  });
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
