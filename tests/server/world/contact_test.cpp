// The contact mixing rule against nao-model.md §6.3's table of derived pairs.

#include "rc3d/sim/contact.hpp"
#include "rc3d/nao/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace rc3d::sim {
namespace {

using nao::SurfaceSpec;

struct Expected {
  double soft_erp;
  std::optional<double> soft_cfm;  ///< nullopt = off
  std::optional<double> bounce;    ///< value; nullopt = off
  double bounce_min_vel;
  double slip;
};

/// The pair value as SimSpark's ContactJointHandlerImp::MixValues computes it: each
/// side's float, the mean in float. Exact equality: a double mean (0.02505 for the
/// NAO-ball soft CFM) misses the stock server's 0.025050001f by 1.9e-9, which the ODE
/// trace of beam_half showed.
double float_mean(float a, float b) {
  return (a + b) / 2.0f;
}

void expect_pair(const SurfaceSpec& a, const SurfaceSpec& b, const Expected& e) {
  auto f = [](double x) { return static_cast<double>(static_cast<float>(x)); };
  for (const SurfaceSpec& m : {mix_surfaces(a, b), mix_surfaces(b, a)}) {
    EXPECT_TRUE(m.soft_erp);
    EXPECT_EQ(m.soft_erp_value, f(e.soft_erp));
    EXPECT_EQ(m.soft_cfm, e.soft_cfm.has_value());
    if (e.soft_cfm) {
      EXPECT_EQ(m.soft_cfm_value, f(*e.soft_cfm));
    }
    EXPECT_EQ(m.bounce, e.bounce.has_value());
    if (e.bounce) {
      EXPECT_EQ(m.bounce_value, f(*e.bounce));
      EXPECT_EQ(m.bounce_min_vel_mps, f(e.bounce_min_vel));
    }
    EXPECT_TRUE(m.slip);
    EXPECT_EQ(m.slip_value, f(e.slip));
    EXPECT_TRUE(std::isinf(m.mu));
  }
}

TEST(ContactMixing, ReproducesTheDerivedPairTable) {
  // nao-model.md §6.3.
  expect_pair(nao::kNaoSurface, nao::kGroundSurface, {0.4, 1e-4, std::nullopt, 0, 5e-3});
  expect_pair(nao::kNaoSurface, nao::kNaoSurface, {0.6, 1e-4, std::nullopt, 0, 5e-3});
  expect_pair(nao::kNaoSurface, nao::kBallSurface,
              {0.55, float_mean(1e-4f, 0.05f), 0.8, 0.8, float_mean(5e-3f, 0.6f)});
  EXPECT_NE(float_mean(1e-4f, 0.05f), static_cast<double>(static_cast<float>(0.02505)));
  expect_pair(nao::kBallSurface, nao::kGroundSurface, {0.35, 0.05, 0.8, 0.8, 0.3025});
  expect_pair(nao::kBallSurface, nao::kDefaultSurface, {0.5, 0.05, 0.8, 1.4, 0.6});
  expect_pair(nao::kNaoSurface, nao::kDefaultSurface, {0.6, 1e-4, 0.8, 2.0, 5e-3});
}

TEST(ContactMixing, ParameterOffInBothStaysOff) {
  const SurfaceSpec m = mix_surfaces(nao::kDefaultSurface, nao::kDefaultSurface);
  EXPECT_FALSE(m.soft_erp);
  EXPECT_FALSE(m.soft_cfm);
  EXPECT_FALSE(m.slip);  // the default's slip value 5e-3 is set but its mode is off
  EXPECT_TRUE(m.bounce);
  SurfaceSpec finite = nao::kNaoSurface;
  finite.mu = 1.0;
  SurfaceSpec other = nao::kNaoSurface;
  other.mu = 3.0;
  EXPECT_DOUBLE_EQ(mix_surfaces(finite, other).mu, 2.0);
}

}  // namespace
}  // namespace rc3d::sim
