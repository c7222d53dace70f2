#include "rc3d/agent/keyframe_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rc3d::agent {

KeyframeMotion::KeyframeMotion(std::string name, KeyframeSequence keyframes, nao::RobotType type,
                               const Params& params)
    : name_(std::move(name)),
      keyframes_(std::move(keyframes)),
      params_(params),
      model_(nao::make_robot_model(type)),
      control_(params.joint_control, model_) {
  for (auto& k : keyframes_)
    if (!(k.duration_s >= params_.min_duration_s)) k.duration_s = params_.min_duration_s;
}

void KeyframeMotion::reset() {
  control_.reset();
  started_ = false;
  index_ = 0;
  elapsed_s_ = clock_s_ = held_s_ = 0.0;
}

double KeyframeMotion::duration_s() const {
  double sum = 0.0;
  for (const auto& k : keyframes_) sum += k.duration_s;
  return sum;
}

nao::JointAngles keyframe_targets(const KeyframeSequence& keyframes,
                                  const nao::JointAngles& start_rad, double t_s) {
  nao::JointAngles q = start_rad;
  double begin_s = 0.0;
  for (const auto& k : keyframes) {
    const double s = std::clamp((t_s - begin_s) / k.duration_s, 0.0, 1.0);
    const double ramp = 0.5 - 0.5 * std::cos(std::numbers::pi * s);
    for (const auto& jt : k.targets) {
      auto& angle = q[static_cast<std::size_t>(nao::index(jt.joint))];
      angle += ramp * (jt.angle_rad - angle);
    }
    if (s < 1.0) break;
    begin_s += k.duration_s;
  }
  return q;
}

void KeyframeMotion::advance_clock(const WorldState& w, double dt_s) {
  double end_s = 0.0;
  for (std::size_t i = 0; i <= index_ && i < keyframes_.size(); ++i)
    end_s += keyframes_[i].duration_s;
  const bool at_end = index_ < keyframes_.size() && clock_s_ + dt_s >= end_s - 1e-9;
  const double hold_max_s = at_end ? keyframes_[index_].hold_until_still_max_s : 0.0;
  if (held_s_ < hold_max_s && w.gyro_radps.norm() > params_.still_gyro_radps) {
    held_s_ += dt_s;  // keep the keyframe's end pose until the body is still
    clock_s_ = std::max(clock_s_, end_s - 1e-6);
    return;
  }
  clock_s_ += dt_s;
  if (at_end) {
    ++index_;
    held_s_ = 0.0;
  }
}

MotionOutput KeyframeMotion::update(const MotionInput& in, double dt_s) {
  MotionOutput out;
  if (in.world == nullptr || !(std::isfinite(dt_s) && dt_s > 0.0 && dt_s <= 1.0)) return out;
  const WorldState& w = *in.world;
  if (!started_) {
    start_rad_ = w.joint_angle_rad;
    started_ = true;
  } else {
    elapsed_s_ += dt_s;
    advance_clock(w, dt_s);
  }
  // The command acts (latency + 1) cycles after the measurement.
  const double ahead_s = (params_.joint_control.latency_cycles + 1) * dt_s;
  walk::JointController::Input ci;
  ci.target_rad = keyframe_targets(keyframes_, start_rad_, clock_s_ + ahead_s);
  ci.measured_rad = w.joint_angle_rad;
  ci.measured_valid = true;
  const auto co = control_.update(ci, dt_s);
  for (int j = 0; j < model_.joint_count; ++j) {
    const auto i = static_cast<std::size_t>(j);
    out.velocity_radps[i] = co.velocity_radps[i];
  }
  return out;
}

}  // namespace rc3d::agent
