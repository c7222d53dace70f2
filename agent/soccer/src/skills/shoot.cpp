#include "rc3d/soccer/skills/shoot.hpp"

#include <cmath>

namespace rc3d::soccer::skills {

Vec2 kick_spot_robot_m(agent::KickFoot foot, const ShootParams& p) {
  const Vec2 r = p.right_spot_robot_m;
  return foot == agent::KickFoot::kRight ? r : Vec2(r.x(), -r.y());
}

agent::KickFoot foot_for(const Vec2& ball_robot_m) {
  return ball_robot_m.y() < 0.0 ? agent::KickFoot::kRight : agent::KickFoot::kLeft;
}

bool on_kick_spot(const Vec2& ball_robot_m, agent::KickFoot foot, const ShootParams& p) {
  return (ball_robot_m - kick_spot_robot_m(foot, p)).norm() <= p.spot_tolerance_m;
}

ShotCheck check_shot(const Pose2& pose, const Vec2& ball_m, const Vec2& goal_m,
                     std::span<const Vec2> opponents_m, const ShootParams& p) {
  ShotCheck s;
  s.in_range = (ball_m - goal_m).norm() <= p.max_range_m && ball_m.x() < goal_m.x();
  s.clear = true;
  for (const Vec2& o : opponents_m)
    if ((o - ball_m).norm() < p.clear_of_opponents_m) s.clear = false;
  const Vec2 b = to_robot(pose, ball_m);
  s.foot = foot_for(b);
  s.on_spot = on_kick_spot(b, s.foot, p);
  // The kick's line: from the ball along the heading, to the goal line.
  const double c = std::cos(pose.yaw_rad), sn = std::sin(pose.yaw_rad);
  if (c > 1e-3 && ball_m.x() < goal_m.x()) {
    const double y_at_line = ball_m.y() + (goal_m.x() - ball_m.x()) * sn / c;
    s.aimed = std::abs(y_at_line - goal_m.y()) <= Field::kGoalHalfWidth_m - p.post_margin_m;
  }
  return s;
}

Pose2 shot_pose(const Vec2& ball_m, const Vec2& goal_m, agent::KickFoot foot,
                const ShootParams& p) {
  const double yaw = bearing(ball_m, goal_m);
  const Vec2 spot = kick_spot_robot_m(foot, p);
  // The torso where the ball, seen from it at `yaw`, lies on the spot.
  const Vec2 torso = ball_m - to_field(Pose2{0.0, 0.0, yaw}, spot);
  return {torso.x(), torso.y(), yaw};
}

}  // namespace rc3d::soccer::skills
