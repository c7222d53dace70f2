#pragma once
// Private to rc3d_sim_world: the vector conversions between ODE's arrays, Eigen, the
// robot model's nao::Vec3 and the parser's parser::Vec3. Pure copies, no rounding
// (the float roundings SimSpark makes are in float_emulation.hpp).

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/perception.hpp"

#include <ode/ode.h>

#include <Eigen/Core>

#include <array>

namespace rc3d::sim::detail {

inline Eigen::Vector3d to_eigen(const dReal* v) {
  return {v[0], v[1], v[2]};
}
inline Eigen::Vector3d to_eigen(const nao::Vec3& v) {
  return {v.x, v.y, v.z};
}
inline parser::Vec3 to_parser(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
inline parser::Vec3 to_parser(const std::array<float, 3>& v) {
  return parser::Vec3{v[0], v[1], v[2]};
}

/// ODE rotation (3x4, row-major) to Eigen: R_world_body of the body.
inline Eigen::Matrix3d rotation_of(dBodyID body) {
  const dReal* r = dBodyGetRotation(body);
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i * 4 + j];
  return m;
}

}  // namespace rc3d::sim::detail
