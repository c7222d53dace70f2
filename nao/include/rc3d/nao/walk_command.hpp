#pragma once
// The walk vector (the paper's (vx, vy, omega)): what the scenario files ask
// for, what the agent's behaviour produces and what the walk engine takes.
// Standard library only, so the scenario library (no Eigen) and the walk share
// one type.

#include <cmath>

namespace rc3d::nao {

/// A walk request in the body frame B of rc3d/nao/frames.hpp (x forward, y to
/// the robot's left), turning counter-clockwise.
struct WalkCommand {
  double vx_mps = 0.0;       ///< forward speed, m/s
  double vy_mps = 0.0;       ///< leftward speed, m/s
  double omega_radps = 0.0;  ///< yaw rate, rad/s, counter-clockwise

  bool is_zero() const { return vx_mps == 0.0 && vy_mps == 0.0 && omega_radps == 0.0; }
  bool is_finite() const {
    return std::isfinite(vx_mps) && std::isfinite(vy_mps) && std::isfinite(omega_radps);
  }
  bool operator==(const WalkCommand&) const = default;
};

}  // namespace rc3d::nao
