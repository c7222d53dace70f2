#pragma once
// Walk to a pose, omnidirectionally: translate and turn at once (no stop-and-turn).
// Far from the target the robot faces where it walks (forward is its fastest
// gait); within Params::face_target_within_m it turns to the target heading while
// it closes in sideways or backwards as needed.

#include "rc3d/nao/walk_command.hpp"
#include "rc3d/soccer/geometry.hpp"

namespace rc3d::soccer::skills {

struct WalkLimits {
  /// The walk's sets are tuned for one direction at a time: at 0.8 m/s forward a
  /// turn of 5-17 deg/s on top fell within seconds (rc3d-episode, type 0), at
  /// 0.5-0.6 m/s with 10-20 deg/s it did not. So the top speed is 0.6 m/s and the
  /// turn rate shrinks with the forward speed (turn_at_speed_fraction at max_vx).
  double max_vx_mps = 0.6;
  double max_vx_back_mps = 0.4;
  double max_vy_mps = 0.35;
  double max_omega_radps = 0.8;
  double turn_at_speed_fraction = 0.4;
};

struct GoToParams {
  WalkLimits limits;
  double gain_per_s = 1.5;           ///< speed per metre of distance, 1/s
  double heading_gain_per_s = 1.0;   ///< yaw rate per rad of heading error, 1/s (the walk turns with a lag)
  double face_target_within_m = 0.8; ///< nearer: turn to the target heading
  /// Heading errors beyond this slow the translation (a sharp turn at speed falls).
  double turn_slowdown_rad = 1.2;
  double min_speed_fraction = 0.25;  ///< of the translation, however large the heading error
  /// Heading errors below this are left alone: the walk turns with a lag, and
  /// small corrections on a noisy heading estimate swing it.
  double heading_deadband_rad = 0.08;
  double arrive_m = 0.06;            ///< within this and arrive_yaw_rad: stand
  double arrive_yaw_rad = 0.12;
};

/// The walk command from `pose` towards `target` (both own team field frame).
nao::WalkCommand go_to_pose(const Pose2& pose, const Pose2& target, const GoToParams& params);

/// Scales a robot-frame velocity into the walk's limits, keeping its direction.
nao::WalkCommand clamp_to_limits(const Vec2& v_robot_mps, double omega_radps,
                                 const WalkLimits& limits);

}  // namespace rc3d::soccer::skills
