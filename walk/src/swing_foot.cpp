#include "rc3d/walk/swing_foot.hpp"

#include <algorithm>
#include <cmath>

namespace rc3d::walk {

ParamErrors SwingParams::validate(std::string_view section) const {
  ParamErrors errors;
  check_ranges(*this, section, errors);
  return errors;
}

Eigen::Vector3d Bezier5::point(double t) const {
  std::array<Eigen::Vector3d, 6> p = control;
  for (int level = 5; level > 0; --level)
    for (int i = 0; i < level; ++i) p[i] = (1.0 - t) * p[i] + t * p[i + 1];
  return p[0];
}

Eigen::Vector3d Bezier5::derivative(double t) const {
  // Derivative of a degree-5 curve: degree-4 curve on 5 (P[i+1] - P[i]).
  std::array<Eigen::Vector3d, 5> d;
  for (int i = 0; i < 5; ++i) d[i] = 5.0 * (control[i + 1] - control[i]);
  for (int level = 4; level > 0; --level)
    for (int i = 0; i < level; ++i) d[i] = (1.0 - t) * d[i] + t * d[i + 1];
  return d[0];
}

double SwingFoot::progress(double s) const {
  // Bernstein form of the control values (0, 0, a, 1-a, 1, 1).
  const double a = params_.inner_control_ratio, t = 1.0 - s;
  return 10.0 * s * s * t * t * t * a + 10.0 * s * s * s * t * t * (1.0 - a) +
         5.0 * s * s * s * s * t + s * s * s * s * s;
}

double SwingFoot::progress_rate(double s) const {
  // Degree-4 Bernstein form of 5·(0, a, 1-2a, a, 0).
  const double a = params_.inner_control_ratio, t = 1.0 - s;
  return 5.0 * (4.0 * s * t * t * t * a + 6.0 * s * s * t * t * (1.0 - 2.0 * a) +
                4.0 * s * s * s * t * a);
}

Bezier5 SwingFoot::curve(const Pose2& from, const Pose2& to) const {
  const Eigen::Vector3d p0(from.x_m, from.y_m, 0.0);
  const Eigen::Vector3d p3(to.x_m, to.y_m, 0.0);
  // Bernstein weights 10 t²(1-t)³ + 10 t³(1-t)² = 10 t²(1-t)² peak at 0.625 c.
  const double c = params_.step_height_m / 0.625;
  Bezier5 b;
  const double a = params_.inner_control_ratio;
  const Eigen::Vector3d lift(0, 0, c);
  b.control = {p0, p0, p0 + a * (p3 - p0) + lift, p3 - a * (p3 - p0) + lift, p3, p3};
  return b;
}

SwingFoot::Output SwingFoot::update(const Input& in, double dt_s) const {
  Output out;
  if (!(std::isfinite(dt_s) && dt_s >= 0.0) || !std::isfinite(in.phase) || !in.from.is_finite() ||
      !in.to.is_finite()) {
    out.ok = false;
    out.p_ground_m = Eigen::Vector3d(in.from.x_m, in.from.y_m, 0.0);
    out.yaw_rad = in.from.yaw_rad;
    return out;
  }
  const double s = std::clamp(in.phase, 0.0, 1.0);
  const Bezier5 b = curve(in.from, in.to);
  out.p_ground_m = b.point(s);
  const double rate = in.duration_s > 0 ? 1.0 / in.duration_s : 0.0;
  out.v_ground_mps = b.derivative(s) * rate;
  const double dyaw = wrap_angle(in.to.yaw_rad - in.from.yaw_rad);
  out.yaw_rad = wrap_angle(in.from.yaw_rad + dyaw * progress(s));
  out.yaw_rate_radps = dyaw * progress_rate(s) * rate;
  return out;
}

}  // namespace rc3d::walk
