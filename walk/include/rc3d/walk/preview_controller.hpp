#pragma once
// ZMP preview control on the cart-table model (paper §2.2.1, eqs. (4)-(11);
// Kajita et al. 2003, Katayama et al. 1985). One cart-table per horizontal axis
// of the ground frame G; both axes share the gains.

#include <Eigen/Core>

#include "rc3d/walk/param_spec.hpp"

#include <span>
#include <vector>

namespace rc3d::walk {

struct PreviewParams {
  double dt_s = 0.002;         ///< preview sample period Δt, s (Table 1)
  double com_height_m = 0.21;  ///< cart height z_h, m (Table 1; the table's "cm" is a typo)
  double gravity_mps2 = 9.81;  ///< g, m/s²
  double horizon_s = 1.0;      ///< preview horizon N_L·Δt, s (N_L = 500 at the defaults)
  double q_e = 1.0;            ///< weight of the ZMP tracking error, Q_e
  double q_x = 0.0;            ///< weight of the state increments, Q_x
  double r = 1e-6;             ///< weight of the input increment, R

  /// N_L: previewed samples.
  int horizon_samples() const { return static_cast<int>(std::lround(horizon_s / dt_s)); }

  static void fields(auto& p, auto&& visit) {
    visit(p.dt_s, ParamSpec{"dt_s", "s", 0.0005, 0.02, "preview sample period"});
    visit(p.com_height_m, ParamSpec{"com_height_m", "m", 0.05, 1.0, "cart-table height z_h"});
    visit(p.gravity_mps2, ParamSpec{"gravity_mps2", "m/s^2", 1.0, 20.0, "gravity"});
    visit(p.horizon_s, ParamSpec{"horizon_s", "s", 0.1, 4.0, "preview horizon"});
    visit(p.q_e, ParamSpec{"q_e", "1", 1e-9, 1e9, "ZMP error weight Q_e"});
    visit(p.q_x, ParamSpec{"q_x", "1", 0.0, 1e9, "state increment weight Q_x"});
    visit(p.r, ParamSpec{"r", "1", 1e-12, 1.0, "input weight R"});
  }
  ParamErrors validate(std::string_view section = "preview") const;
  bool operator==(const PreviewParams&) const = default;
};

/// Everything the preview law needs; a pure function of PreviewParams.
struct PreviewGains {
  // Discrete cart-table, eq. (5): X(k+1) = A X(k) + B u(k), P(k) = C X(k).
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d B = Eigen::Vector3d::Zero();
  Eigen::RowVector3d C = Eigen::RowVector3d::Zero();
  // Augmented (incremental) system, eq. (6).
  Eigen::Matrix4d A_aug = Eigen::Matrix4d::Zero();
  Eigen::Vector4d B_aug = Eigen::Vector4d::Zero();
  Eigen::Matrix4d Q_aug = Eigen::Matrix4d::Zero();
  /// Solution of the discrete algebraic Riccati equation (9).
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  /// ‖P − rhs(P)‖_F / ‖P‖_F of eq. (9) at the returned P.
  double riccati_residual = 0.0;
  int riccati_iterations = 0;
  /// Integral gain G_i and state gain G_x, eq. (10).
  double G_i = 0.0;
  Eigen::RowVector3d G_x = Eigen::RowVector3d::Zero();
  /// Preview gains G_p(1..N_L), eq. (11): G_p[j - 1] multiplies P^d(k + j).
  std::vector<double> G_p;
  /// Spectral radius of the closed loop Ã − B̃G̃ (< 1: stable).
  double closed_loop_spectral_radius = 0.0;
  /// G_x(0) + Σ G_p: what the truncated preview misses of a constant reference
  /// (0 for an infinite horizon). Used to hold the reference beyond the horizon.
  double tail_gain = 0.0;
};

/// Computes A, B, C, the augmented system, solves the DARE (9) by structure-
/// preserving doubling, and the gains (10), (11). Precondition: params valid.
PreviewGains compute_preview_gains(const PreviewParams& params);

/// State of one cart-table axis: position (m), velocity (m/s), acceleration (m/s²).
struct CartState {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double error_sum_m = 0.0;  ///< Σ e(i) of eq. (8), m
};

/// The preview controller for both axes, eq. (8).
class PreviewController {
 public:
  struct Input {
    /// Reference ZMP P^d(k), P^d(k+1) ... P^d(k+N_L) on each axis, G frame, m
    /// (N_L + 1 samples each).
    std::span<const double> zmp_ref_x_m;
    std::span<const double> zmp_ref_y_m;
  };
  struct Output {
    CartState x;                                      ///< axis x of G, after the step (time k+1)
    CartState y;                                      ///< axis y of G
    Eigen::Vector2d com_m = Eigen::Vector2d::Zero();  ///< cart position, G, m
    Eigen::Vector2d com_vel_mps = Eigen::Vector2d::Zero();  ///< G, m/s
    Eigen::Vector2d zmp_model_m = Eigen::Vector2d::Zero();  ///< C X(k+1), the cart-table ZMP, G, m
    Eigen::Vector2d zmp_ref_m = Eigen::Vector2d::Zero();    ///< P^d(k+1), G, m
    bool ok = true;  ///< false: dt or input rejected, state unchanged
  };

  explicit PreviewController(const PreviewParams& params);
  PreviewController(const PreviewParams& params, PreviewGains gains);

  /// One preview period. `dt_s` must equal params.dt_s (checked); the windows
  /// must hold N_L + 1 finite samples.
  Output update(const Input& input, double dt_s);
  /// Cart at rest at `com_m` (G), integrators cleared.
  void reset(const Eigen::Vector2d& com_m = Eigen::Vector2d::Zero());
  /// New cart height or weights while walking: the cart state (CoM position,
  /// velocity, acceleration, error sum) carries over. Precondition: the same
  /// dt_s and horizon (the window length), and `gains` computed from `params`.
  void retune(const PreviewParams& params, PreviewGains gains);

  const PreviewGains& gains() const { return gains_; }
  const PreviewParams& params() const { return params_; }
  const Output& output() const { return out_; }

 private:
  double step_axis(CartState& s, std::span<const double> ref) const;
  void refresh_output(const Input* input);

  PreviewParams params_;
  PreviewGains gains_;
  CartState x_;
  CartState y_;
  Output out_;
};

}  // namespace rc3d::walk
