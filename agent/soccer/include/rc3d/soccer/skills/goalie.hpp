#pragma once
// The goalie's place: on the line from the own goal's centre to the ball,
// Params::line_distance_m out, facing the ball, the goal mouth's width covered.

#include "rc3d/soccer/geometry.hpp"

namespace rc3d::soccer::skills {

struct GoalieParams {
  double line_distance_m = 0.9;  ///< from the goal line's centre toward the ball
  double max_abs_y_m = 0.9;      ///< stay in front of the goal mouth
  double min_x_offset_m = 0.25;  ///< at least this far in front of the goal line
  /// Come out and clear the ball when it is this close to the goal and inside the area.
  double clear_within_m = 3.0;
};

/// Where the goalie stands for a ball at `ball_m`.
Pose2 goalie_pose(const Vec2& ball_m, const GoalieParams& params);
/// The ball is the goalie's to clear (near the goal, inside the penalty area).
bool goalie_clears(const Vec2& ball_m, const GoalieParams& params);

}  // namespace rc3d::soccer::skills
