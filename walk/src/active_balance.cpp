#include "rc3d/walk/active_balance.hpp"

#include <algorithm>
#include <cmath>

namespace rc3d::walk {

ParamErrors ActiveBalanceParams::validate(std::string_view section) const {
  ParamErrors errors;
  check_ranges(*this, section, errors);
  return errors;
}

void ActiveBalance::reset() {
  roll_ = Axis{};
  pitch_ = Axis{};
  out_ = Output{};
}

double ActiveBalance::step(Axis& a, double error, double kp, double ki, double kd, double limit_i,
                           double limit_out, double dt) {
  a.integral = std::clamp(a.integral + error * dt, -limit_i, limit_i);
  const double derivative = a.has_last ? (error - a.last_error) / dt : 0.0;
  a.last_error = error;
  a.has_last = true;
  return std::clamp(kp * error + ki * a.integral + kd * derivative, -limit_out, limit_out);
}

ActiveBalance::Output ActiveBalance::update(const Input& in, double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    Output o = out_;
    o.ok = false;
    return o;
  }
  const bool usable = params_.enabled && in.valid && std::isfinite(in.roll_rad) &&
                      std::isfinite(in.pitch_rad) && std::isfinite(in.target_roll_rad) &&
                      std::isfinite(in.target_pitch_rad);
  if (!usable) {
    // No trustworthy tilt: let the correction fade out rather than jump.
    const double fade = std::exp(-dt_s / 0.1);
    out_.roll_correction_rad *= fade;
    out_.pitch_correction_rad *= fade;
    roll_.has_last = pitch_.has_last = false;
    out_.ok = in.valid || !params_.enabled;
    return out_;
  }
  const ActiveBalanceParams& p = params_;
  out_.roll_correction_rad = step(roll_, in.roll_rad - in.target_roll_rad, p.kp_roll, p.ki_roll,
                                  p.kd_roll, p.integral_limit_rad_s, p.output_limit_rad, dt_s);
  out_.pitch_correction_rad =
      step(pitch_, in.pitch_rad - in.target_pitch_rad, p.kp_pitch, p.ki_pitch, p.kd_pitch,
           p.integral_limit_rad_s, p.output_limit_rad, dt_s);
  out_.ok = true;
  return out_;
}

}  // namespace rc3d::walk
