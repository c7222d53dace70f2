#include "rc3d/soccer/foul_avoidance.hpp"

#include <algorithm>
#include <cmath>

namespace rc3d::soccer {

ChargingCheck avoid_charging(const nao::WalkCommand& walk, const Pose2& pose,
                             std::span<const Vec2> opponents_m, const Vec2& ball_m,
                             const ChargingParams& p) {
  ChargingCheck out{walk, false};
  const Vec2 v(walk.vx_mps, walk.vy_mps);  // robot frame
  const double speed = v.norm();
  if (speed <= p.max_speed_mps) return out;
  const double travel = std::atan2(v.y(), v.x());
  const Vec2 ball = to_robot(pose, ball_m);
  const double to_ball = std::abs(wrap_angle(std::atan2(ball.y(), ball.x()) - travel));
  const Vec2* nearest = nullptr;
  double nearest_m = p.radius_m;
  Vec2 nearest_robot = Vec2::Zero();
  for (const Vec2& o : opponents_m) {
    const Vec2 r = to_robot(pose, o);
    const double d = r.norm();
    if (d >= nearest_m) continue;
    const double to_opponent = std::abs(wrap_angle(std::atan2(r.y(), r.x()) - travel));
    if (to_opponent > p.cone_rad) continue;
    // The rule's exemption: near the ball and going more toward it than the opponent.
    if (ball.norm() < p.ball_exempt_m && to_ball < to_opponent) continue;
    nearest = &o;
    nearest_m = d;
    nearest_robot = r;
  }
  if (!nearest) return out;
  out.slowed = true;
  const Vec2 slow = v * (p.max_speed_mps / speed);
  // Pass the opponent on the side it leaves: away from it, across the travel.
  const Vec2 across(-std::sin(travel), std::cos(travel));
  const double away = nearest_robot.dot(across) >= 0.0 ? -1.0 : 1.0;
  const Vec2 side = across * (away * p.side_speed_mps);
  Vec2 w = slow + side;
  if (w.norm() > p.max_speed_mps) w *= p.max_speed_mps / w.norm();
  out.walk.vx_mps = w.x();
  out.walk.vy_mps = w.y();
  return out;
}

}  // namespace rc3d::soccer
