#include <algorithm>

#include "rc3d/agent/motion.hpp"

namespace rc3d::agent {

using nao::JointId;

StandMotion::StandMotion(const Params& p) : params_(p) {
  const auto set = [this](JointId id, double v) {
    target_rad_[static_cast<std::size_t>(nao::index(id))] = v;
  };
  for (const JointId hip : {JointId::kLHipPitch, JointId::kRHipPitch}) set(hip, p.hip_pitch_rad);
  for (const JointId knee : {JointId::kLKneePitch, JointId::kRKneePitch})
    set(knee, p.knee_pitch_rad);
  for (const JointId ankle : {JointId::kLAnklePitch, JointId::kRAnklePitch})
    set(ankle, p.ankle_pitch_rad);
  for (const JointId sh : {JointId::kLShoulderPitch, JointId::kRShoulderPitch})
    set(sh, p.shoulder_pitch_rad);
}

MotionOutput StandMotion::update(const MotionInput& in, double /*dt_s*/) {
  MotionOutput out;
  if (in.world == nullptr) return out;
  for (std::size_t i = 0; i < target_rad_.size(); ++i) {
    if (!in.world->joint_seen[i]) continue;
    const double v = params_.gain_per_s * (target_rad_[i] - in.world->joint_angle_rad[i]);
    out.velocity_radps[i] = std::clamp(v, -params_.max_speed_radps, params_.max_speed_radps);
  }
  out.odometry = Pose2{};
  return out;
}

}  // namespace rc3d::agent
