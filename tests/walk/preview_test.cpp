#include "rc3d/walk/foot_planner.hpp"
#include "rc3d/walk/preview_controller.hpp"
#include "rc3d/walk/zmp_reference.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <vector>

namespace rc3d::walk {
namespace {

TEST(PreviewGains, DiscreteSystemIsTheCartTableOfEquation5) {
  PreviewParams p;
  const PreviewGains g = compute_preview_gains(p);
  const double dt = p.dt_s;
  // A X advances a constant-jerk trajectory exactly: check against x(t) = j t³/6.
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  const double jerk = 2.0;
  for (int k = 0; k < 100; ++k) x = g.A * x + g.B * jerk;
  const double t = 100 * dt;
  EXPECT_NEAR(x(0), jerk * t * t * t / 6, 1e-12);
  EXPECT_NEAR(x(1), jerk * t * t / 2, 1e-12);
  EXPECT_NEAR(x(2), jerk * t, 1e-12);
  EXPECT_DOUBLE_EQ(g.C(2), -p.com_height_m / p.gravity_mps2);  // eq. (4)
  EXPECT_EQ(g.G_p.size(), 500u);
}

TEST(PreviewGains, RiccatiSolutionIsStabilisingAndAccurate) {
  for (double zh : {0.21, 0.26, 0.5}) {
    PreviewParams p;
    p.com_height_m = zh;
    const PreviewGains g = compute_preview_gains(p);
    EXPECT_LT(g.riccati_residual, 1e-10) << zh;
    EXPECT_LT(g.closed_loop_spectral_radius, 1.0) << zh;
    // P symmetric positive semi-definite.
    EXPECT_LT((g.P - g.P.transpose()).norm(), 1e-9 * g.P.norm());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(g.P);
    EXPECT_GE(es.eigenvalues().minCoeff(), -1e-9 * g.P.norm());
    // The reported spectral radius is the closed loop's (recomputed here).
    const Eigen::RowVector4d G(g.G_i, g.G_x(0), g.G_x(1), g.G_x(2));
    const Eigen::Matrix4d Ac = g.A_aug - g.B_aug * G;
    const double rho = Eigen::EigenSolver<Eigen::Matrix4d>(Ac).eigenvalues().cwiseAbs().maxCoeff();
    EXPECT_NEAR(rho, g.closed_loop_spectral_radius, 1e-12);
  }
}

TEST(PreviewGains, PreviewGainsDecayAtThePendulumRate) {
  // The slowest closed-loop pole is the stable pole of the linear pendulum,
  // exp(-Δt/√(z_h/g)), so G_p decays by that factor per sample (Fig. 5).
  PreviewParams p;
  const PreviewGains g = compute_preview_gains(p);
  const double pole = std::exp(-p.dt_s / std::sqrt(p.com_height_m / p.gravity_mps2));
  EXPECT_NEAR(g.closed_loop_spectral_radius, pole, 1e-6);
  for (int j = 300; j < 499; ++j) EXPECT_NEAR(g.G_p[j + 1] / g.G_p[j], pole, 1e-4) << j;
  EXPECT_NEAR(g.G_p[0], -g.G_i, 1e-12);  // eq. (11): G_p(1) = -G_i
  // With the paper's z_h = 0.21 m and 1 s horizon the last gain is 0.24 % of the
  // first: exp(-1 s / 0.146 s) = 0.11 % of the peak, and G_p(1) is below the peak.
  EXPECT_LT(std::abs(g.G_p.back()), 3e-3 * std::abs(g.G_p.front()));
  // A 1.2 s horizon brings it under 0.1 %, as read off the paper's Fig. 5.
  PreviewParams longer = p;
  longer.horizon_s = 1.2;
  const PreviewGains gl = compute_preview_gains(longer);
  EXPECT_LT(std::abs(gl.G_p.back()), 1e-3 * std::abs(gl.G_p.front()));
  // The truncated horizon misses little of a constant reference.
  EXPECT_LT(std::abs(g.tail_gain), 2e-3 * std::abs(g.G_x(0)));
}

TEST(PreviewGains, ArePureFunctionsOfTheirParameters) {
  PreviewParams p;
  const PreviewGains a = compute_preview_gains(p);
  const PreviewGains b = compute_preview_gains(p);
  EXPECT_EQ(a.G_p, b.G_p);
  EXPECT_EQ(a.G_i, b.G_i);
  PreviewParams q = p;
  q.r = 1e-7;
  EXPECT_NE(compute_preview_gains(q).G_i, a.G_i);
}

/// Runs planner -> ZMP reference -> preview alone for a straight walk.
struct OpenLoop {
  double rms_x = 0, rms_y = 0, max_err = 0;
};

OpenLoop straight_walk(double vx, double offset_x_m, double seconds) {
  const FootPlannerParams fp;
  const PreviewParams pp;
  const int n = pp.horizon_samples();
  FootPlanner planner(fp, 0.055, pp.dt_s, n);
  ZmpReference zmp(ZmpParams{}, n);
  PreviewController preview(pp);
  // Shift the whole walk on the ground: the result must not depend on it.
  preview.reset(zmp.sample(planner.plan(), 0) + Eigen::Vector2d(offset_x_m, 0));
  std::vector<double> shifted_x(static_cast<std::size_t>(n + 1));
  OpenLoop r;
  double sx = 0, sy = 0;
  int count = 0;
  std::int64_t tick = 0;
  const std::int64_t first_step_end = std::llround(
      (fp.start_delay_s + fp.start_shift_s + fp.step_period_s * (1 - fp.double_support_ratio)) /
      pp.dt_s);
  for (int cycle = 0; cycle < static_cast<int>(seconds / 0.02); ++cycle) {
    const FootPlanner::Output plan = planner.update({{vx, 0, 0}, tick}, 0.02);
    for (int i = 0; i < 10; ++i) {
      const ZmpReference::Output w = zmp.update({plan.plan, tick}, pp.dt_s);
      for (int k = 0; k <= n; ++k)
        shifted_x[static_cast<std::size_t>(k)] = w.x_m[static_cast<std::size_t>(k)] + offset_x_m;
      const PreviewController::Output out = preview.update({shifted_x, w.y_m}, pp.dt_s);
      EXPECT_TRUE(out.ok);
      ++tick;
      if (tick <= first_step_end) continue;
      const double ex = out.zmp_model_m.x() - out.zmp_ref_m.x();
      const double ey = out.zmp_model_m.y() - out.zmp_ref_m.y();
      sx += ex * ex;
      sy += ey * ey;
      r.max_err = std::max(r.max_err, std::hypot(ex, ey));
      ++count;
    }
  }
  r.rms_x = std::sqrt(sx / count);
  r.rms_y = std::sqrt(sy / count);
  return r;
}

TEST(PreviewController, CartTableFollowsTheZmpOfAStraightWalk) {
  const OpenLoop r = straight_walk(0.5, 0.0, 10.0);
  EXPECT_LT(r.rms_x, 0.005);
  EXPECT_LT(r.rms_y, 0.005);
  EXPECT_LT(std::hypot(r.rms_x, r.rms_y), 0.006);
  EXPECT_LT(r.max_err, 0.025);
  // And is not trivially zero (the ZMP jumps 0.11 m in 30 ms of double support).
  EXPECT_GT(r.rms_y, 1e-4);
}

TEST(PreviewController, IsInvariantToWhereTheWalkIsOnTheGround) {
  const OpenLoop a = straight_walk(0.5, 0.0, 3.0);
  const OpenLoop b = straight_walk(0.5, 25.0, 3.0);
  EXPECT_NEAR(a.rms_x, b.rms_x, 1e-7);
  EXPECT_NEAR(a.rms_y, b.rms_y, 1e-7);
}

TEST(PreviewController, ConstantReferenceIsAnEquilibrium) {
  PreviewParams p;
  PreviewController c(p);
  c.reset({3.0, -1.0});
  const int n = p.horizon_samples();
  std::vector<double> x(static_cast<std::size_t>(n + 1), 3.0),
      y(static_cast<std::size_t>(n + 1), -1.0);
  for (int k = 0; k < 1000; ++k) c.update({x, y}, p.dt_s);
  EXPECT_NEAR(c.output().com_m.x(), 3.0, 1e-12);
  EXPECT_NEAR(c.output().com_m.y(), -1.0, 1e-12);
}

TEST(PreviewController, RejectsWrongDtAndShortWindows) {
  PreviewParams p;
  PreviewController c(p);
  const int n = p.horizon_samples();
  std::vector<double> ok(static_cast<std::size_t>(n + 1), 0.0),
      shorter(static_cast<std::size_t>(n), 0.0);
  for (double dt : {0.0, -0.002, 0.02, std::nan(""), 1e9})
    EXPECT_FALSE(c.update({ok, ok}, dt).ok) << dt;
  EXPECT_FALSE(c.update({shorter, ok}, p.dt_s).ok);
  std::vector<double> bad = ok;
  bad[0] = std::nan("");
  EXPECT_FALSE(c.update({bad, ok}, p.dt_s).ok);
  EXPECT_TRUE(c.update({ok, ok}, p.dt_s).ok);
  EXPECT_TRUE(c.output().com_m.isZero());
}

}  // namespace
}  // namespace rc3d::walk
