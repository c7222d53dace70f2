#include "rc3d/soccer/skills/dribble.hpp"

#include <algorithm>
#include <cmath>

namespace rc3d::soccer::skills {

Dribble::Output Dribble::update(const Pose2& pose, const Vec2& ball, const Vec2& target) {
  Output out;
  const Vec2 b = to_robot(pose, ball);  // the ball in the robot frame
  const double target_bearing = wrap_angle(bearing(position(pose), target) - pose.yaw_rad);
  if (dribbling_ && (b.x() > params_.lost_distance_m || b.x() < 0.0 ||
                     std::abs(b.y()) > params_.lost_lateral_m ||
                     std::abs(target_bearing) > params_.lost_yaw_rad))
    dribbling_ = false;
  if (!dribbling_) {
    const ApproachOutput a = approach_ball(pose, ball, target, params_.approach);
    if (a.aligned) {
      dribbling_ = true;
    } else {
      out.walk = a.walk;
      return out;
    }
  }
  out.dribbling = true;
  // Keep the ball in front of the torso centre while turning toward the target.
  const double wide = std::abs(b.y()) / params_.slow_lateral_m;
  const Vec2 v(params_.speed_mps / std::max(1.0, wide), params_.lateral_gain_per_s * b.y());
  out.walk = clamp_to_limits(v, params_.heading_gain_per_s * target_bearing,
                             params_.approach.go_to.limits);
  return out;
}

}  // namespace rc3d::soccer::skills
