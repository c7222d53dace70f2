#pragma once
// The robot's planar pose is the walk's Pose2 (rc3d/walk/geometry.hpp); in the
// agent it is a pose on the field F (the own team frame of rc3d/nao/frames.hpp)
// unless a name says otherwise. And the one way the agent carries the walk's
// odometry over to the field.

#include <cmath>
#include <numbers>

#include "rc3d/walk/geometry.hpp"

namespace rc3d::agent {

using walk::Pose2;

/// `odometry`, a pose in a frame that started at `base`, seen from the frame
/// `base` is given in (base ⊕ odometry). The heading is wrapped with the exact
/// std::remainder, not with Pose2::compose's wrap_angle (which rounds when it
/// shifts by pi), so the two can differ in the last bit.
inline Pose2 place_odometry(const Pose2& base, const Pose2& odometry) {
  const double c = std::cos(base.yaw_rad), s = std::sin(base.yaw_rad);
  return {base.x_m + c * odometry.x_m - s * odometry.y_m,
          base.y_m + s * odometry.x_m + c * odometry.y_m,
          std::remainder(base.yaw_rad + odometry.yaw_rad, 2.0 * std::numbers::pi)};
}

}  // namespace rc3d::agent
