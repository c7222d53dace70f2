#include "rc3d/soccer/skills/dribble.hpp"

#include <algorithm>
#include <cmath>

namespace rc3d::soccer::skills {

Dribble::Output Dribble::update(const Pose2& pose, const Vec2& ball, const Vec2& target) {
  const Params& p = params_;
  const Vec2 me = position(pose);
  const double psi = bearing(ball, target);  // the ball-target line's direction
  const Pose2 line{ball.x(), ball.y(), psi};
  const Vec2 r = to_robot(line, me);  // the robot on the line's frame (x toward the target)
  const double dist = (ball - me).norm();
  // The line robot->ball against the ball-target line: behind the ball and within
  // the cone, the robot pushes; otherwise it lines up again.
  const double off_line = std::abs(wrap_angle(bearing(me, ball) - psi));
  const double cone = dribbling_ ? p.lost_angle_rad : p.push_angle_rad;
  const bool was = dribbling_;
  dribbling_ = r.x() < -p.behind_margin_m && off_line < cone && dist < p.lost_distance_m;
  if (!dribbling_) {
    // Lining up. A ball just lost is lined up for again; a robot that was lining up
    // pushes as soon as the approach says it is aligned.
    const ApproachOutput a = approach_ball(pose, ball, target, p.approach);
    if (was || !a.aligned) return {a.walk, false};
    dribbling_ = true;
  }
  // Walk at the point lead_m past the ball on its line to the target: the walk's
  // translation puts the robot on the line (the heading turns with a lag and would
  // push the ball wherever it points), the heading follows the line.
  const Vec2 aim = to_field(line, Vec2(p.lead_m, 0.0));
  const Vec2 d = to_robot(pose, aim);
  const double heading_error = wrap_angle(psi - pose.yaw_rad);
  const double slow = std::max(p.min_speed_fraction,
                               1.0 - std::abs(heading_error) / std::max(p.slow_heading_rad, 1e-3));
  const Vec2 v = d.norm() > 1e-6 ? Vec2(d / d.norm() * p.speed_mps * slow) : Vec2(p.speed_mps, 0.0);
  const double turn = std::abs(heading_error) < p.heading_deadband_rad ? 0.0 : heading_error;
  return {clamp_to_limits(v, p.heading_gain_per_s * turn, p.approach.go_to.limits), true};
}

}  // namespace rc3d::soccer::skills
