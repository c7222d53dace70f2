#pragma once
// Walk to a pose, omnidirectionally: translate and turn at once (no stop-and-turn).
// Far from the target the robot faces where it walks (forward is its fastest
// gait); within Params::face_target_within_m it turns to the target heading while
// it closes in sideways or backwards as needed.

#include "rc3d/nao/walk_command.hpp"
#include "rc3d/soccer/geometry.hpp"

namespace rc3d::soccer::skills {

struct WalkLimits {
  double max_vx_mps = 0.7;       ///< forward (the walk clamps to its type's own top speed)
  double max_vx_back_mps = 0.6;
  double max_vy_mps = 0.5;
  double max_omega_radps = 1.0;
};

struct GoToParams {
  WalkLimits limits;
  double gain_per_s = 1.5;           ///< speed per metre of distance, 1/s
  double heading_gain_per_s = 1.0;   ///< yaw rate per rad of heading error, 1/s (the walk turns with a lag)
  double face_target_within_m = 0.8; ///< nearer: turn to the target heading
  /// Heading errors beyond this slow the translation (a sharp turn at speed falls).
  double turn_slowdown_rad = 1.2;
  double min_speed_fraction = 0.25;  ///< of the translation, however large the heading error
  double arrive_m = 0.06;            ///< within this and arrive_yaw_rad: stand
  double arrive_yaw_rad = 0.12;
};

/// The walk command from `pose` towards `target` (both own team field frame).
nao::WalkCommand go_to_pose(const Pose2& pose, const Pose2& target, const GoToParams& params);

/// Scales a robot-frame velocity into the walk's limits, keeping its direction.
nao::WalkCommand clamp_to_limits(const Vec2& v_robot_mps, double omega_radps,
                                 const WalkLimits& limits);

}  // namespace rc3d::soccer::skills
