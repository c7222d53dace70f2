#include "rc3d/agent/fall_detector.hpp"

#include <algorithm>

#include "rc3d/agent/orientation_filter.hpp"

namespace rc3d::agent {

void FallDetector::reset() {
  out_ = Output{};
  acc_lp_ = Eigen::Vector3d(0, 0, 9.81);
  over_s_ = under_s_ = 0.0;
}

const FallDetector::Output& FallDetector::update(const Input& in, double dt_s) {
  out_.fell_now = false;
  if (!(dt_s > 0.0 && dt_s <= 1.0)) return out_;
  if (in.acc_mps2.allFinite()) {
    const double alpha = std::clamp(dt_s / (params_.acc_lowpass_tau_s + dt_s), 0.0, 1.0);
    acc_lp_ += alpha * (in.acc_mps2 - acc_lp_);
  }
  out_.acc_tilt_rad = tilt_from_accelerometer(acc_lp_).tilt_rad;
  const double tilt = in.filter_tilt_rad;

  const bool both_over =
      tilt > params_.fallen_tilt_rad && out_.acc_tilt_rad > params_.fallen_tilt_rad;
  over_s_ = both_over ? over_s_ + dt_s : 0.0;
  under_s_ = tilt < params_.recovered_tilt_rad ? under_s_ + dt_s : 0.0;

  if (out_.state != State::kFallen) {
    if (over_s_ >= params_.confirm_s || tilt > params_.certain_tilt_rad) {
      out_.state = State::kFallen;
      out_.fell_now = true;
      ++out_.falls;
    } else {
      out_.state = tilt > params_.falling_tilt_rad ? State::kFalling : State::kUpright;
    }
  } else if (under_s_ >= params_.recover_s) {
    out_.state = State::kUpright;
  }
  return out_;
}

}  // namespace rc3d::agent
