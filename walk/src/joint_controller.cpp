#include "rc3d/walk/joint_controller.hpp"

#include <algorithm>
#include <cmath>

namespace rc3d::walk {

ParamErrors JointControlParams::validate(std::string_view section) const {
  ParamErrors errors;
  check_ranges(*this, section, errors);
  return errors;
}

JointController::JointController(const JointControlParams& params, const nao::RobotModel& model)
    : params_(params), joint_count_(model.joint_count) {
  set_limits(model);
  reset();
}

void JointController::retune(const JointControlParams& params, const nao::RobotModel& model) {
  params_ = params;
  set_limits(model);
}

void JointController::set_limits(const nao::RobotModel& model) {
  for (int j = 0; j < joint_count_; ++j) {
    const nao::JointSpec& s = model.joints[static_cast<std::size_t>(j)];
    const double margin = std::min(params_.limit_margin_rad, 0.25 * (s.max_rad - s.min_rad));
    min_rad_[static_cast<std::size_t>(j)] = s.min_rad + margin;
    max_rad_[static_cast<std::size_t>(j)] = s.max_rad - margin;
    max_speed_radps_[static_cast<std::size_t>(j)] = s.max_speed_radps * params_.speed_fraction;
  }
}

void JointController::reset() {
  for (auto& h : history_) h.fill(0.0);
  history_dt_.fill(0.0);
  last_target_.fill(0.0);
  has_last_target_ = false;
}

JointController::Output JointController::update(const Input& in, double dt_s) {
  Output out;
  out.joint_count = joint_count_;
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    out.ok = false;  // zero velocities: joints hold still
    return out;
  }
  const int latency = std::min(params_.latency_cycles, kMaxLatency);
  for (int j = 0; j < joint_count_; ++j) {
    const std::size_t i = static_cast<std::size_t>(j);
    double target = in.target_rad[i];
    if (!std::isfinite(target)) target = has_last_target_ ? last_target_[i] : 0.0;
    target = std::clamp(target, min_rad_[i], max_rad_[i]);
    const double measured = in.measured_rad[i];
    const bool have_measure = in.measured_valid && std::isfinite(measured);
    double predicted;
    if (have_measure) {
      predicted = measured;
      for (int k = 0; k < latency; ++k)
        predicted +=
            history_[static_cast<std::size_t>(k)][i] * history_dt_[static_cast<std::size_t>(k)];
    } else {
      predicted = has_last_target_ ? last_target_[i] : target;
    }
    const double previous = has_last_target_ ? last_target_[i] : predicted;
    const double v =
        (target - previous) / dt_s + params_.position_gain * (previous - predicted) / dt_s;
    out.velocity_radps[i] = std::clamp(v, -max_speed_radps_[i], max_speed_radps_[i]);
    out.target_rad[i] = target;
    out.predicted_rad[i] = predicted;
  }
  for (int k = kMaxLatency - 1; k > 0; --k) {
    history_[static_cast<std::size_t>(k)] = history_[static_cast<std::size_t>(k - 1)];
    history_dt_[static_cast<std::size_t>(k)] = history_dt_[static_cast<std::size_t>(k - 1)];
  }
  history_[0] = out.velocity_radps;
  history_dt_[0] = dt_s;
  last_target_ = out.target_rad;
  has_last_target_ = true;
  return out;
}

}  // namespace rc3d::walk
