#include "rc3d/soccer/skills/approach_ball.hpp"

#include <cmath>

namespace rc3d::soccer::skills {

ApproachOutput approach_ball(const Pose2& pose, const Vec2& ball, const Vec2& target,
                             const ApproachParams& p) {
  ApproachOutput out;
  const double dir = bearing(ball, target);
  const Pose2 ball_frame{ball.x(), ball.y(), dir};
  const Vec2 r = to_robot(ball_frame, position(pose));
  out.robot_in_ball_frame_m = r;
  const double yaw_error = wrap_angle(dir - pose.yaw_rad);
  out.aligned = std::abs(r.y()) < p.aligned_lateral_m && -r.x() > p.aligned_min_behind_m &&
                -r.x() < p.aligned_max_behind_m && std::abs(yaw_error) < p.aligned_yaw_rad;
  Vec2 goal_ball_frame(-p.behind_m, 0.0);
  // Ahead of the ball, or beside it and close: go round by the side the robot is on.
  if (r.x() > -p.behind_m * 0.5 && std::abs(r.y()) < p.round_side_m + 0.1)
    goal_ball_frame = Vec2(-p.round_back_m, r.y() >= 0.0 ? p.round_side_m : -p.round_side_m);
  const Vec2 g = to_field(ball_frame, goal_ball_frame);
  out.walk = go_to_pose(pose, {g.x(), g.y(), dir}, p.go_to);
  return out;
}

}  // namespace rc3d::soccer::skills
