#pragma once
// The contact parameters of a colliding pair (nao-model.md §6.3), as a pure
// function so the mixing rule can be tested without ODE.

#include "rc3d/nao/world.hpp"

namespace rc3d::sim {

/// Surface of a colliding pair from the two objects' surfaces (SimSpark's
/// ContactJointHandler): for each parameter, the mean if both objects enable it,
/// the one value if one does, off if neither; mu = mu1/2 + mu2/2 (∞ stays ∞).
/// Symmetric in its arguments.
nao::SurfaceSpec mix_surfaces(const nao::SurfaceSpec& a, const nao::SurfaceSpec& b);

}  // namespace rc3d::sim
