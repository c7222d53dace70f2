#pragma once
// When to kick at the goal, and how to stand for it. The kicks go straight ahead
// from where the kick wants the ball (kick_ball_position_m of kick_keyframes.hpp,
// the robot frame), so a shot is lined up when the ball lies on that spot and the
// robot's heading, from the ball, crosses the goal line between the posts. It is
// taken only within the kick's sure range of the goal and with no opponent near
// enough to the ball to take it during the kick's second or so before contact.

#include <span>

#include "rc3d/agent/kick_keyframes.hpp"
#include "rc3d/agent/kick_request.hpp"
#include "rc3d/nao/walk_command.hpp"
#include "rc3d/soccer/geometry.hpp"
#include "rc3d/soccer/skills/go_to_pose.hpp"

namespace rc3d::soccer::skills {

struct ShootParams {
  /// The ball at most this far from the goal mouth's centre. 0: no shots. With the
  /// IK kick (2.7 +- 0.7 m) a range of 2 m lost the empty-goal dribble's goal (the
  /// line-ups near the goal took longer than walking the ball in); the lifted long
  /// kick (4.1 +- 0.2 m, docs/results/kick.md) has not been tried with a range yet,
  /// so shots stay off until a range is measured to beat the dribble.
  double max_range_m = 0.0;
  double post_margin_m = 0.25;      ///< aim this far inside the posts
  double spot_tolerance_m = 0.025;  ///< the ball this close to the kick's spot
  double clear_of_opponents_m = 1.0;  ///< no opponent this close to the ball
  /// The ball's spot of the right foot's long kick (robot frame, m; the left one
  /// mirrors it), for the player's robot type (for_type).
  Vec2 right_spot_robot_m = right_spot_of(nao::RobotType::kType0);
  /// Lining up for the shot: slow and precise (the walk's step is a few cm).
  GoToParams go_to = precise_go_to();
  /// Lining up takes at most this long in one go; then dribble on for a while.
  double line_up_max_s = 4.0;
  double retry_after_s = 3.0;

  static Vec2 right_spot_of(nao::RobotType type) {
    return agent::kick_ball_position_m(type, agent::KickFoot::kRight,
                                       agent::kick_params_for(type, agent::KickRequest{}));
  }
  static GoToParams precise_go_to() {
    GoToParams g;
    g.limits.max_vx_mps = 0.2;
    g.limits.max_vy_mps = 0.15;
    g.limits.max_omega_radps = 0.5;
    g.gain_per_s = 2.0;
    g.face_target_within_m = 0.5;
    g.heading_deadband_rad = 0.03;
    g.arrive_m = 0.008;
    g.arrive_yaw_rad = 0.05;
    return g;
  }
};

struct ShotCheck {
  bool in_range = false;  ///< near enough to the goal
  bool clear = false;     ///< no opponent near the ball
  bool aimed = false;     ///< the heading from the ball crosses between the posts
  bool on_spot = false;   ///< the ball within spot_tolerance_m of the kick's spot
  agent::KickFoot foot = agent::KickFoot::kRight;  ///< the foot nearer the ball
  /// Worth lining up for: near enough and no opponent about.
  bool worth_it() const { return in_range && clear; }
  bool kick_now() const { return in_range && clear && aimed && on_spot; }
};

/// The kick spot of `foot` from the right foot's (mirrored in y for the left).
Vec2 kick_spot_robot_m(agent::KickFoot foot, const ShootParams& params);

/// The foot on the ball's side, for the ball at `ball_robot_m` (robot frame).
agent::KickFoot foot_for(const Vec2& ball_robot_m);

/// The ball at `ball_robot_m` (robot frame) within spot_tolerance_m of `foot`'s spot.
bool on_kick_spot(const Vec2& ball_robot_m, agent::KickFoot foot, const ShootParams& params);

/// The shot for a robot at `pose` (field frame), the ball at `ball_m`, toward the
/// goal at `goal_m` (the centre of its line), among `opponents_m`.
ShotCheck check_shot(const Pose2& pose, const Vec2& ball_m, const Vec2& goal_m,
                     std::span<const Vec2> opponents_m, const ShootParams& params);

/// Where to stand for the shot with `foot`: the ball on the kick's spot, facing
/// from the ball to `goal_m`.
Pose2 shot_pose(const Vec2& ball_m, const Vec2& goal_m, agent::KickFoot foot,
                const ShootParams& params);

}  // namespace rc3d::soccer::skills
