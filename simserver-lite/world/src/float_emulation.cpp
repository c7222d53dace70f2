#include "float_emulation.hpp"

#include <cmath>
#include <cstddef>
#include <utility>

namespace rc3d::sim::detail {
namespace {

using M3 = SinglePrecisionMove::M3;

/// A body's ODE rotation as salt's float Matrix.
M3 float_rotation(dBodyID b) {
  const dReal* r = dBodyGetRotation(b);
  M3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = static_cast<float>(r[i * 4 + j]);
  return m;
}

/// salt::Matrix::operator*: r(i,j) = Σ_k a(i,k)·b(k,j), k = 0..3 (the 4th term is
/// +0 for rotations and changes nothing).
M3 multiply(const M3& a, const M3& b) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}

}  // namespace

double as_float(double x) {
  const volatile float f = static_cast<float>(x);
  return f;
}

double deg_to_rad_float(double deg) {
  return static_cast<float>(static_cast<float>(deg) * (M_PI / 180.0));
}

Eigen::Vector3d float_anchor(const Eigen::Vector3d& body_world_m, const Eigen::Vector3d& local_m) {
  Eigen::Vector3d a;
  for (int k = 0; k < 3; ++k) {
    const volatile float sum = static_cast<float>(body_world_m[k]) + static_cast<float>(local_m[k]);
    a[k] = sum;
  }
  return a;
}

Eigen::Vector3d rsg_axis(const Eigen::Vector3d& unit) {
  Eigen::Vector3d a;
  for (int k = 0; k < 3; ++k) a[k] = as_float(std::round(unit[k] * 1e4) / 1e4);
  return a;
}

void add_drag(dBodyID b, double k_lin, double k_ang) {
  auto drag = [](const dReal* v, double k, int i) {
    return -1.0f * (static_cast<float>(v[i]) * static_cast<float>(k));
  };
  const dReal* v = dBodyGetLinearVel(b);
  const dReal* w = dBodyGetAngularVel(b);
  dBodyAddForce(b, drag(v, k_lin, 0), drag(v, k_lin, 1), drag(v, k_lin, 2));
  dBodyAddTorque(b, drag(w, k_ang, 0), drag(w, k_ang, 1), drag(w, k_ang, 2));
}

// ---- SinglePrecisionMove ------------------------------------------------------------

SinglePrecisionMove::SinglePrecisionMove(dBodyID torso, const Eigen::Vector3d& p_new_m,
                                         double angle_deg) {
  agent_pos_ = float_vector(dBodyGetPosition(torso));
  pos_ = {static_cast<float>(p_new_m.x()), static_cast<float>(p_new_m.y()),
          static_cast<float>(p_new_m.z())};
  M3 body_r = float_rotation(torso);  // InvertRotationMatrix: the transpose
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) std::swap(body_r[i][j], body_r[j][i]);
  // Matrix::RotationZ(gDegToRad(angle)): a float angle, float(cos), float(sin).
  const float a = static_cast<float>(static_cast<float>(angle_deg) * (M_PI / 180.0));
  const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
  const M3 rz{{{c, -s, 0.0f}, {s, c, 0.0f}, {0.0f, 0.0f, 1.0f}}};
  mat_ = multiply(rz, body_r);
}

void SinglePrecisionMove::apply(dBodyID b) const {
  const V3 p = float_vector(dBodyGetPosition(b));
  const V3 d{p[0] - agent_pos_[0], p[1] - agent_pos_[1], p[2] - agent_pos_[2]};
  V3 turned{};
  for (int i = 0; i < 3; ++i)
    turned[i] = d[0] * mat_[i][0] + d[1] * mat_[i][1] + d[2] * mat_[i][2];
  dBodySetPosition(b, pos_[0] + turned[0], pos_[1] + turned[1], pos_[2] + turned[2]);
  const M3 R = multiply(mat_, float_rotation(b));
  dMatrix3 ode;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) ode[i * 4 + j] = R[i][j];
    ode[i * 4 + 3] = 0;
  }
  dBodySetRotation(b, ode);
}

// ---- SaltInverse --------------------------------------------------------------------

SaltInverse::SaltInverse(dBodyID body, const std::array<float, 3>& pos) {
  const dReal* R = dBodyGetRotation(body);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) inv_[i][j] = static_cast<float>(R[j * 4 + i]);
  const std::array<float, 3> p = rotate(pos);
  for (std::size_t i = 0; i < 3; ++i) t_[i] = -p[i];
}

SaltInverse SaltInverse::of_rotation(dBodyID body) {
  const dReal* R = dBodyGetRotation(body);
  return SaltInverse(body, {static_cast<float>(R[3]), static_cast<float>(R[7]),
                            static_cast<float>(R[11])});
}

std::array<float, 3> SaltInverse::rotate(const std::array<float, 3>& v) const {
  std::array<float, 3> out{};
  for (std::size_t i = 0; i < 3; ++i)
    out[i] = v[0] * inv_[i][0] + v[1] * inv_[i][1] + v[2] * inv_[i][2];
  return out;
}

std::array<float, 3> SaltInverse::transform(const std::array<float, 3>& v) const {
  std::array<float, 3> out = rotate(v);
  for (std::size_t i = 0; i < 3; ++i) out[i] += t_[i];
  return out;
}

}  // namespace rc3d::sim::detail
