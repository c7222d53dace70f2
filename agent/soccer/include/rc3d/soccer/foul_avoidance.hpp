#pragma once
// Not charging (docs/referee.md §4.3): the referee calls a robot that walks at
// 0.4 m/s or more into an opponent, unless it is near the ball (within 1 m) and
// going more toward the ball than toward the opponent, or it touched the ball in
// the last second. So a player whose walk heads for an opponent close by slows
// below that speed, and steers a little to pass it by the side it is on.

#include <span>

#include "rc3d/nao/walk_command.hpp"
#include "rc3d/soccer/geometry.hpp"

namespace rc3d::soccer {

struct ChargingParams {
  double radius_m = 0.9;       ///< opponent torso this close: it may be run into
  double cone_rad = 1.1;       ///< ... and within this of the direction of travel
  double max_speed_mps = 0.28; ///< the translation's cap then (the rule: 0.4 m/s, torso speed)
  double side_speed_mps = 0.12;  ///< sideways, away from the opponent, while passing it
  double ball_exempt_m = 1.0;  ///< the rule's near-ball distance
};

struct ChargingCheck {
  nao::WalkCommand walk;  ///< the command to send
  bool slowed = false;    ///< an opponent was in the way
};

/// `walk` (robot frame) made safe for a robot at `pose` among `opponents_m`
/// (field frame), with the ball at `ball_m` (field frame).
ChargingCheck avoid_charging(const nao::WalkCommand& walk, const Pose2& pose,
                             std::span<const Vec2> opponents_m, const Vec2& ball_m,
                             const ChargingParams& params);

}  // namespace rc3d::soccer
