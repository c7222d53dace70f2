// Keyframes of the fall motions (get_up_keyframes.hpp). Each pose lists the left
// joints in the left side's own sign convention; both() adds the right joint
// with the mirror sign of nao-model.md §3.1 (roll and yaw joints flip).
#include "rc3d/agent/get_up_keyframes.hpp"

#include <cstdlib>
#include <numbers>
#include <string>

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
  const bool arm = i >= nao::index(JointId::kLShoulderPitch) && i <= nao::index(JointId::kLElbowRoll);
  const JointId right = nao::joint_at(arm ? i + 4 : i + 6);
  const bool flips = left == JointId::kLShoulderRoll || left == JointId::kLElbowYaw ||
                     left == JointId::kLElbowRoll || left == JointId::kLHipRoll ||
                     left == JointId::kLAnkleRoll;
  return {right, flips ? -1.0 : 1.0};
}

/// One keyframe being written: both(left joint, degrees) sets both sides.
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
  Pose& balanced() {
    frame.balance = true;
    return *this;
  }
  Pose& head(double pitch_deg) { return one(JointId::kHeadYaw, 0).one(JointId::kHeadPitch, pitch_deg); }
};

/// The stand the get-ups end in: near the walk's start posture (it blends from here).
Pose stand(double duration_s) {
  return std::move(Pose(duration_s).legs(25, -50, 25).arms(-90, 8).head(0).balanced());
}

KeyframeSequence sequence(std::initializer_list<Pose> poses) {
  KeyframeSequence s;
  for (const auto& p : poses) s.push_back(p.frame);
  return s;
}

double P(const char* key, double fallback) {
  const char* env = std::getenv("RC3D_GU");
  if (!env) return fallback;
  std::string text = std::string(",") + env;
  const std::string k = std::string(",") + key + "=";
  const auto at = text.find(k);
  return at == std::string::npos ? fallback : std::atof(text.c_str() + at + k.size());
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

KeyframeSequence get_up_front_keyframes(nao::RobotType /*type*/) {
  using J = JointId;
  return sequence({
      // Knees and ankles folded under the hips, hands under the shoulders.
      Pose(P("f1d", 0.6)).arms(0, 10).legs(100, -130, 75).head(0),
      // Hip yaw-pitch opens the thighs into a V: the torso rises between them.
      Pose(P("f2d", 0.4)).arms(P("f2a", -20), 10).both(J::kLHipYawPitch, -90).hold(P("f2h", 0)),
      Pose(P("f3d", 0.6)).arms(P("f3a", -35), 10).both(J::kLHipYawPitch, -90).both(J::kLAnklePitch, P("f3k", 0)).hold(P("f3h", 0)),
      Pose(P("f4d", 0.8)).arms(P("f4a", 0), 10).legs(P("f4h", 40), P("f4n", -60), P("f4k", 35)).hold(P("f4w", 0)),
      stand(P("f5d", 0.6)),
  });
}

KeyframeSequence get_up_back_keyframes(nao::RobotType /*type*/) {
  using J = JointId;
  return sequence({
      Pose(0.4).arms(90).legs(90, 0, 0).head(0),     // arms above the head, legs up
      Pose(0.4).arms(0).legs(100, -130, 75).both(J::kLHipYawPitch, -90),  // tuck, fold forward
      Pose(0.5).arms(40),
      Pose(0.6).arms(-35, 10).both(J::kLHipYawPitch, -90).both(J::kLAnklePitch, 0),
      Pose(0.8).arms(0, 10).legs(40, -60, 35),
      stand(0.6),
  });
}

KeyframeSequence roll_over_keyframes(nao::RobotType /*type*/) {
  // From either side: arms and legs forward put the mass in front, it tips face down.
  return sequence({Pose(0.5).arms(0).legs(70, 0, 0).head(0), Pose(0.4),
                   Pose(0.4).arms(-90).legs(0, 0, 0)});
}

}  // namespace rc3d::agent
