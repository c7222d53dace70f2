#include "rc3d/soccer/skills/go_to_pose.hpp"

#include <algorithm>
#include <cmath>

namespace rc3d::soccer::skills {

nao::WalkCommand clamp_to_limits(const Vec2& v, double omega, const WalkLimits& l) {
  double scale = 1.0;
  const double max_vx = v.x() >= 0.0 ? l.max_vx_mps : l.max_vx_back_mps;
  if (std::abs(v.x()) > max_vx) scale = std::min(scale, max_vx / std::abs(v.x()));
  if (std::abs(v.y()) > l.max_vy_mps) scale = std::min(scale, l.max_vy_mps / std::abs(v.y()));
  nao::WalkCommand c;
  c.vx_mps = v.x() * scale;
  c.vy_mps = v.y() * scale;
  const double fast = std::min(1.0, std::abs(c.vx_mps) / std::max(l.max_vx_mps, 1e-6));
  const double w = l.max_omega_radps * (1.0 - (1.0 - l.turn_at_speed_fraction) * fast);
  c.omega_radps = std::clamp(omega, -w, w);
  return c;
}

nao::WalkCommand go_to_pose(const Pose2& pose, const Pose2& target, const GoToParams& p) {
  const Vec2 e_robot = to_robot(pose, position(target));
  const double dist = e_robot.norm();
  const double yaw_error = wrap_angle(target.yaw_rad - pose.yaw_rad);
  if (dist < p.arrive_m && std::abs(yaw_error) < p.arrive_yaw_rad) return {};
  // Heading: along the way when far, the target's when near, blended in between.
  double heading_error = yaw_error;
  if (dist > p.face_target_within_m) {
    const double travel_error = std::atan2(e_robot.y(), e_robot.x());
    const double w = std::clamp((dist - p.face_target_within_m) / p.face_target_within_m, 0.0, 1.0);
    heading_error = wrap_angle(yaw_error + w * wrap_angle(travel_error - yaw_error));
  }
  const double speed = std::min(p.gain_per_s * dist, p.limits.max_vx_mps);
  const double slow = std::max(p.min_speed_fraction,
                               1.0 - std::abs(heading_error) / std::max(p.turn_slowdown_rad, 1e-3));
  const Vec2 v = dist > 1e-9 ? Vec2(e_robot / dist * speed * slow) : Vec2::Zero();
  const double turn = std::abs(heading_error) < p.heading_deadband_rad ? 0.0 : heading_error;
  return clamp_to_limits(v, p.heading_gain_per_s * turn, p.limits);
}

}  // namespace rc3d::soccer::skills
