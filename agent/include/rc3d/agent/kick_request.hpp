#pragma once
// What a behaviour asks of a kick: which foot, how far and where to. The
// MotionSelector plays it from a stop and goes back to the walk when it ends.

#include <optional>

namespace rc3d::agent {

enum class KickFoot { kLeft, kRight };

struct KickRequest {
  KickFoot foot = KickFoot::kRight;
  /// Wanted ball travel, m; nullopt asks for the longest kick.
  std::optional<double> distance_m;
  /// Wanted ball direction in the robot frame (0 = straight ahead, left positive), rad.
  double direction_rad = 0.0;
};

}  // namespace rc3d::agent
