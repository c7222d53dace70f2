#pragma once
// What a behaviour asks of a kick: which foot, how far and where to. The
// MotionSelector plays it from a stop and goes back to the walk when it ends
// (motion.hpp, MotionInput::kick). The ball must lie where the kick wants it:
// kick_ball_position_m() of kick_keyframes.hpp, for kick_params_for(request).

#include <optional>

namespace rc3d::agent {

enum class KickFoot { kLeft, kRight };

struct KickRequest {
  KickFoot foot = KickFoot::kRight;
  /// Wanted ball travel, m; nullopt asks for the longest kick. Up to kPassMax_m a
  /// distance is an IK kick pass whose swing's duration comes from the pass table
  /// (pass_swing_s, kick_keyframes.hpp); a longer one gets the lifted long kick.
  std::optional<double> distance_m;
  /// Wanted ball direction in the robot frame (0 = straight ahead, left positive),
  /// rad. The kicks kick straight ahead: the behaviour turns the robot to aim.
  double direction_rad = 0.0;
};

}  // namespace rc3d::agent
