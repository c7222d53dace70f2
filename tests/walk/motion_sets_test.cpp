#include "rc3d/walk/motion_sets.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace rc3d::walk {
namespace {

std::array<WalkParams, kMotionCount> four_sets() {
  std::array<WalkParams, kMotionCount> s;  // forward, backward, side, turn, base
  s[0].planner.max_vx_mps = 0.8;
  s[0].planner.step_period_s = 0.15;
  s[1].planner.max_vx_back_mps = 0.6;
  s[1].planner.step_period_s = 0.2;
  s[2].planner.max_vy_mps = 0.5;
  s[2].planner.step_period_s = 0.25;
  s[3].planner.max_omega_radps = 2.0;
  s[3].planner.step_period_s = 0.3;
  s[3].engine.kinematic_odometry = true;
  s[3].pose.com_iterations = 4;
  s[4].planner.step_period_s = 0.17;  // the base set of the slow speeds
  return s;
}

TEST(BlendParams, InterpolatesRealFieldsAndTakesTheRestFromTheHeaviestSet) {
  const auto sets = four_sets();
  const std::array<double, 5> only_side{0, 0, 2.0, 0, 0};
  EXPECT_EQ(blend_params(sets, only_side), sets[2]);
  const std::array<double, 5> mix{0.25, 0, 0, 0.75, 0};
  const WalkParams m = blend_params(sets, mix);
  EXPECT_NEAR(m.planner.step_period_s, 0.25 * 0.15 + 0.75 * 0.3, 1e-12);
  EXPECT_NEAR(m.planner.max_vx_mps, 0.25 * 0.8 + 0.75 * WalkParams{}.planner.max_vx_mps, 1e-12);
  EXPECT_TRUE(m.engine.kinematic_odometry);  // from the turn set, the heaviest
  EXPECT_EQ(m.pose.com_iterations, 4);
  const std::array<double, 5> none{0, 0, 0, 0, 0};
  EXPECT_EQ(blend_params(sets, none), sets[0]);
  const std::array<double, 5> bad{NAN, -1, 1, 0, 0};
  EXPECT_EQ(blend_params(sets, bad), sets[2]);
}

TEST(MotionSets, WeightsFollowTheShareOfEachDirectionsTopSpeed) {
  const MotionSets ms(four_sets(), {2.0, 0.05, 0.35, 0.85});  // sprint from 35 % to 85 %
  const auto fwd = ms.target_weights({0.8, 0, 0});
  EXPECT_EQ(fwd, (std::array<double, 5>{1, 0, 0, 0, 0}));
  const auto slow = ms.target_weights({0.2, 0, 0});  // 25 % of 0.8: the base set only
  EXPECT_EQ(slow, (std::array<double, 5>{0, 0, 0, 0, 1}));
  const auto mid = ms.target_weights({-0.36, 0, 0});  // 60 % of 0.6: half way
  EXPECT_NEAR(mid[1], 0.5, 1e-12);
  EXPECT_NEAR(mid[4], 0.5, 1e-12);
  // 0.8 of 0.8 forward and 0.5 of 0.5 sideways: equal shares, all sprint.
  const auto diag = ms.target_weights({0.8, -0.5, 0});
  EXPECT_NEAR(diag[0], 0.5, 1e-12);
  EXPECT_NEAR(diag[2], 0.5, 1e-12);
  EXPECT_EQ(diag[4], 0.0);
  EXPECT_EQ(ms.target_weights({0, 0, 0}), (std::array<double, 5>{}));
  EXPECT_EQ(ms.target_weights({NAN, 0, 0}), (std::array<double, 5>{}));
}

TEST(MotionSets, BlendsAtItsRateWhileWalkingAndJumpsWhileStanding) {
  MotionSets ms(four_sets(), {2.0, 0.05, 0.35, 0.85});
  // Standing: the first walk vector picks its set at once.
  auto out = ms.update({{0, 0.5, 0}, true}, 0.02);
  EXPECT_TRUE(out.changed);
  EXPECT_EQ(out.weights[2], 1.0);
  EXPECT_EQ(out.params->planner.step_period_s, 0.25);
  // Walking: from side to forward in 1 / rate = 0.5 s; the weights move 0.04 a
  // cycle and the blend is redone every 2 cycles (retune_step 0.05), so the
  // period moves by 0.08 of the 0.1 s between the sets at most.
  int cycles = 0, changes = 0;
  double last_period = 0.25;
  while (ms.update({{0.8, 0, 0}, false}, 0.02).weights[0] < 1.0 && cycles < 100) {
    ++cycles;
  }
  EXPECT_GE(cycles, 24);
  EXPECT_LE(cycles, 26);
  ms.reset();
  ms.update({{0, 0.5, 0}, true}, 0.02);
  for (int c = 0; c < 40; ++c) {
    out = ms.update({{0.8, 0, 0}, false}, 0.02);
    if (!out.changed) continue;
    ++changes;
    EXPECT_LT(std::abs(out.params->planner.step_period_s - last_period), 0.1 * 0.08 + 1e-9);
    last_period = out.params->planner.step_period_s;
  }
  EXPECT_EQ(last_period, 0.15);
  EXPECT_GE(changes, 10);
  // A zero command keeps the blend.
  out = ms.update({{0, 0, 0}, false}, 0.02);
  EXPECT_FALSE(out.changed);
  EXPECT_EQ(out.weights[0], 1.0);
}

}  // namespace
}  // namespace rc3d::walk
