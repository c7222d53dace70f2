#pragma once
// Walk to the ball and line up behind it toward a target: the place Params::
// behind_m behind the ball on the target line, facing the target. A robot on the
// wrong side walks round the ball (a waypoint beside it) instead of through it.

#include "rc3d/nao/walk_command.hpp"
#include "rc3d/soccer/geometry.hpp"
#include "rc3d/soccer/skills/go_to_pose.hpp"

namespace rc3d::soccer::skills {

struct ApproachParams {
  GoToParams go_to;
  double behind_m = 0.17;       ///< torso centre to ball centre when lined up, m
  double round_side_m = 0.45;   ///< waypoint beside the ball when on the wrong side
  double round_back_m = 0.35;   ///< ... and this far behind it
  /// Lined up: within these of the lined-up place and heading.
  double aligned_lateral_m = 0.06;
  double aligned_min_behind_m = 0.08, aligned_max_behind_m = 0.32;
  double aligned_yaw_rad = 0.3;
};

struct ApproachOutput {
  nao::WalkCommand walk;
  bool aligned = false;
  /// The robot in the ball-target frame (x from the ball toward the target, y left), m.
  Vec2 robot_in_ball_frame_m = Vec2::Zero();
};

ApproachOutput approach_ball(const Pose2& pose, const Vec2& ball_m, const Vec2& target_m,
                             const ApproachParams& params);

}  // namespace rc3d::soccer::skills
