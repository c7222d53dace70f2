#include "rc3d/walk/preview_controller.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cassert>
#include <cmath>

namespace rc3d::walk {
namespace {

using Eigen::Matrix4d;
using Eigen::Vector4d;

/// Right-hand side of eq. (9) at P.
Matrix4d riccati_rhs(const Matrix4d& A, const Vector4d& B, const Matrix4d& Q, double R,
                     const Matrix4d& P) {
  const double s = R + B.dot(P * B);
  const Eigen::RowVector4d BtPA = B.transpose() * P * A;
  return A.transpose() * P * A - BtPA.transpose() * BtPA / s + Q;
}

}  // namespace

ParamErrors PreviewParams::validate(std::string_view section) const {
  ParamErrors errors;
  check_ranges(*this, section, errors);
  if (errors.empty()) {
    const double n = horizon_s / dt_s;
    if (n < 10) add_error(errors, section, "horizon_s", "fewer than 10 preview samples");
  }
  return errors;
}

PreviewGains compute_preview_gains(const PreviewParams& p) {
  assert(p.validate().empty());
  PreviewGains g;
  const double dt = p.dt_s;
  // eq. (5)
  g.A << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  g.B << dt * dt * dt / 6, dt * dt / 2, dt;
  g.C << 1, 0, -p.com_height_m / p.gravity_mps2;
  // eq. (6): X̃ = [P(k); ΔX(k)], input Δu.
  g.A_aug.setZero();
  g.A_aug(0, 0) = 1;
  g.A_aug.block<1, 3>(0, 1) = g.C * g.A;
  g.A_aug.block<3, 3>(1, 1) = g.A;
  g.B_aug(0) = g.C * g.B;
  g.B_aug.tail<3>() = g.B;
  g.Q_aug = Eigen::Vector4d(p.q_e, p.q_x, p.q_x, p.q_x).asDiagonal();

  // eq. (9) by structure-preserving doubling (Chu, Fan, Lin 2005): for
  // X = AᵀX(I + G X)⁻¹A + H with G = B R⁻¹ Bᵀ, H = Q, iterate
  //   A ← A (I + G H)⁻¹ A,  G ← G + A (I + G H)⁻¹ G Aᵀ,  H ← H + Aᵀ H (I + G H)⁻¹ A;
  // H converges quadratically to the stabilising solution.
  Matrix4d Ak = g.A_aug;
  Matrix4d Gk = g.B_aug * g.B_aug.transpose() / p.r;
  Matrix4d Hk = g.Q_aug;
  const Matrix4d I = Matrix4d::Identity();
  int it = 0;
  for (; it < 200; ++it) {
    const Eigen::PartialPivLU<Matrix4d> lu(I + Gk * Hk);
    const Matrix4d W_A = lu.solve(Ak);
    const Matrix4d W_G = lu.solve(Gk);
    const Matrix4d H_next = Hk + Ak.transpose() * Hk * W_A;
    Gk = Gk + Ak * W_G * Ak.transpose();
    Ak = Ak * W_A;
    Gk = 0.5 * (Gk + Gk.transpose());
    const Matrix4d H_sym = 0.5 * (H_next + H_next.transpose());
    const double change = (H_sym - Hk).norm();
    Hk = H_sym;
    if (change <= 1e-15 * Hk.norm()) break;
  }
  // A few Riccati fixed-point sweeps remove the round-off doubling leaves behind.
  for (int k = 0; k < 3; ++k) {
    const Matrix4d next = riccati_rhs(g.A_aug, g.B_aug, g.Q_aug, p.r, Hk);
    Hk = 0.5 * (next + next.transpose());
  }
  g.P = Hk;
  g.riccati_iterations = it + 1;
  g.riccati_residual = (riccati_rhs(g.A_aug, g.B_aug, g.Q_aug, p.r, g.P) - g.P).norm() /
                       std::max(1e-300, g.P.norm());

  // eq. (10)
  const double s = p.r + g.B_aug.dot(g.P * g.B_aug);
  const Eigen::RowVector4d G_tilde = g.B_aug.transpose() * g.P * g.A_aug / s;
  g.G_i = G_tilde(0);
  g.G_x = G_tilde.tail<3>();
  const Matrix4d A_c = g.A_aug - g.B_aug * G_tilde;
  g.closed_loop_spectral_radius =
      Eigen::EigenSolver<Matrix4d>(A_c, false).eigenvalues().cwiseAbs().maxCoeff();

  // eq. (11): G_p(1) = -G_i, X̃(1) = -A_cᵀ P [1 0 0 0]ᵀ,
  // G_p(j) = (R + B̃ᵀPB̃)⁻¹ B̃ᵀ X̃(j-1), X̃(j) = A_cᵀ X̃(j-1).
  const int n = p.horizon_samples();
  g.G_p.resize(static_cast<std::size_t>(n));
  Vector4d X = -A_c.transpose() * g.P * Vector4d::UnitX();
  g.G_p[0] = -g.G_i;
  for (int j = 1; j < n; ++j) {
    g.G_p[static_cast<std::size_t>(j)] = g.B_aug.dot(X) / s;
    X = A_c.transpose() * X;
  }
  double sum = 0.0;
  for (double v : g.G_p) sum += v;
  g.tail_gain = g.G_x(0) + sum;
  return g;
}

PreviewController::PreviewController(const PreviewParams& params)
    : PreviewController(params, compute_preview_gains(params)) {}

PreviewController::PreviewController(const PreviewParams& params, PreviewGains gains)
    : params_(params), gains_(std::move(gains)) {
  reset();
}

void PreviewController::retune(const PreviewParams& params, PreviewGains gains) {
  params_ = params;
  gains_ = std::move(gains);
}

void PreviewController::reset(const Eigen::Vector2d& com_m) {
  x_ = CartState{};
  y_ = CartState{};
  x_.x(0) = com_m.x();
  y_.x(0) = com_m.y();
  out_ = Output{};
  refresh_output(nullptr);
}

double PreviewController::step_axis(CartState& s, std::span<const double> ref) const {
  const PreviewGains& g = gains_;
  const std::size_t n = g.G_p.size();
  // eq. (8): u(k) = -G_i Σe(i) - G_x X(k) - Σ_j G_p(j) P^d(k+j).
  s.error_sum_m += g.C.dot(s.x) - ref[0];
  const double preview =
      Eigen::Map<const Eigen::VectorXd>(g.G_p.data(), static_cast<Eigen::Index>(n))
          .dot(Eigen::Map<const Eigen::VectorXd>(ref.data() + 1, static_cast<Eigen::Index>(n)));
  // Beyond the horizon the reference is taken to stay at its last previewed
  // value: this adds tail_gain·P^d(k+N_L), which vanishes for an infinite horizon
  // and makes the law exactly invariant to a shift of the whole walk on the ground.
  const double u = -g.G_i * s.error_sum_m - g.G_x.dot(s.x) - preview + g.tail_gain * ref[n];
  s.x = g.A * s.x + g.B * u;
  return g.C.dot(s.x);
}

PreviewController::Output PreviewController::update(const Input& in, double dt_s) {
  const std::size_t need = gains_.G_p.size() + 1;
  const bool dt_ok = std::isfinite(dt_s) && std::abs(dt_s - params_.dt_s) <= 1e-9;
  if (!dt_ok || in.zmp_ref_x_m.size() < need || in.zmp_ref_y_m.size() < need) {
    out_.ok = false;
    return out_;
  }
  if (!std::isfinite(in.zmp_ref_x_m[0]) || !std::isfinite(in.zmp_ref_y_m[0]) ||
      !std::isfinite(in.zmp_ref_x_m[need - 1]) || !std::isfinite(in.zmp_ref_y_m[need - 1])) {
    out_.ok = false;
    return out_;
  }
  step_axis(x_, in.zmp_ref_x_m);
  step_axis(y_, in.zmp_ref_y_m);
  refresh_output(&in);
  out_.ok = true;
  return out_;
}

void PreviewController::refresh_output(const Input* in) {
  out_.x = x_;
  out_.y = y_;
  out_.com_m = {x_.x(0), y_.x(0)};
  out_.com_vel_mps = {x_.x(1), y_.x(1)};
  out_.zmp_model_m = {gains_.C.dot(x_.x), gains_.C.dot(y_.x)};
  if (in != nullptr) {
    out_.zmp_ref_m = {in->zmp_ref_x_m[1], in->zmp_ref_y_m[1]};
  } else {
    out_.zmp_ref_m = out_.zmp_model_m;
  }
}

}  // namespace rc3d::walk
