#include "rc3d/soccer/skills/goalie.hpp"

#include <algorithm>

namespace rc3d::soccer::skills {

Pose2 goalie_pose(const Vec2& ball, const GoalieParams& p) {
  const Vec2 d = ball - kOwnGoal_m;
  const double n = d.norm();
  const Vec2 u = n > 1e-6 ? Vec2(d / n) : Vec2(1.0, 0.0);
  Vec2 g = kOwnGoal_m + u * std::min(p.line_distance_m, n);
  g.x() = std::max(g.x(), kOwnGoal_m.x() + p.min_x_offset_m);
  g.y() = std::clamp(g.y(), -p.max_abs_y_m, p.max_abs_y_m);
  return {g.x(), g.y(), bearing(g, ball)};
}

bool goalie_clears(const Vec2& ball, const GoalieParams& p) {
  return (ball - kOwnGoal_m).norm() < p.clear_within_m && in_own_penalty_area(ball);
}

}  // namespace rc3d::soccer::skills
