#include "rc3d/agent/head_scan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rc3d::agent {

HeadScan::Output HeadScan::update(const Input& in) const {
  const Params& p = params_;
  const double w = 2.0 * std::numbers::pi / p.pan_period_s;
  Output out;
  out.yaw_target_rad = p.pan_amplitude_rad * std::sin(w * in.t_s);
  out.pitch_target_rad = p.tilt_rad;
  const double yaw_feed_forward = p.pan_amplitude_rad * w * std::cos(w * in.t_s);
  const double v = p.max_speed_radps;
  out.yaw_velocity_radps =
      std::clamp(yaw_feed_forward + p.gain_per_s * (out.yaw_target_rad - in.yaw_rad), -v, v);
  out.pitch_velocity_radps =
      std::clamp(p.gain_per_s * (out.pitch_target_rad - in.pitch_rad), -v, v);
  return out;
}

}  // namespace rc3d::agent
