#include "rc3d/walk/foot_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace rc3d::walk {
namespace {

using nao::Side;

constexpr double kTick = 0.002;
constexpr int kHorizon = 500;
constexpr double kHalf = 0.055;  // type 0 hip offset

struct PlannerRun {
  FootPlannerParams params;
  FootPlanner planner{params, kHalf, kTick, kHorizon};
  std::int64_t tick = 0;

  PlannerRun() = default;
  explicit PlannerRun(const FootPlannerParams& p) : params(p), planner(p, kHalf, kTick, kHorizon) {}

  const FootstepPlan& step(const WalkCommand& c, int cycles = 1) {
    for (int i = 0; i < cycles; ++i) {
      planner.update({c, tick}, 0.02);
      tick += 10;
    }
    return planner.plan();
  }
};

/// Consecutive steps chain: each starts where the last ended, on the foot it landed.
void expect_chained(const FootstepPlan& plan) {
  for (int i = 0; i + 1 < plan.count; ++i) {
    const Footstep& a = plan.steps[i];
    const Footstep& b = plan.steps[i + 1];
    ASSERT_EQ(a.end_tick, b.start_tick);
    ASSERT_EQ(a.kind, StepKind::kWalk);
    ASSERT_EQ(b.support, a.swing());
    ASSERT_NEAR(b.support_sole.x_m, a.swing_to.x_m, 1e-12);
    ASSERT_NEAR(b.swing_from.x_m, a.support_sole.x_m, 1e-12);
    ASSERT_NEAR(b.swing_from.yaw_rad, a.support_sole.yaw_rad, 1e-12);
    ASSERT_LE(a.start_tick, a.lift_tick);
    ASSERT_LT(a.lift_tick, a.end_tick);
  }
}

TEST(FootPlanner, StandsUntilAWalkVectorArrivesThenStartsWithTheLeadingFootAfterTheDelay) {
  PlannerRun r;
  EXPECT_EQ(r.step({}, 10).count, 0);
  EXPECT_TRUE(r.planner.plan().ends_standing);
  const std::int64_t t0 = r.tick;
  const FootstepPlan& plan = r.step({0.0, 0.2, 0.0});
  ASSERT_GT(plan.count, 3);
  EXPECT_EQ(plan.steps[0].support, Side::kRight);  // moving left: the left foot leads
  EXPECT_TRUE(plan.steps[0].from_standing);
  const std::int64_t delay = std::llround(r.params.start_delay_s / kTick);
  EXPECT_EQ(plan.steps[0].start_tick, t0 + delay);
  // Re-planning while accelerating keeps that start.
  r.step({0.0, 0.2, 0.0}, 3);
  EXPECT_EQ(r.planner.plan().steps[0].start_tick, t0 + delay);
  expect_chained(r.planner.plan());

  PlannerRun right;
  right.step({0.0, 0.0, -0.5});
  EXPECT_EQ(right.planner.plan().steps[0].support, Side::kLeft);  // turning right
}

TEST(FootPlanner, PlanCoversThePreviewHorizon) {
  PlannerRun r;
  for (int c = 0; c < 200; ++c) {
    const FootstepPlan& plan = r.step({0.4, 0.1, 0.3});
    ASSERT_FALSE(plan.ends_standing);
    ASSERT_GE(plan.steps[plan.count - 1].end_tick, r.tick + kHorizon + 10);
    expect_chained(plan);
  }
}

TEST(FootPlanner, LeadingLegTakesTheSideStepAndTheOtherCloses) {
  PlannerRun r;
  r.step({0.0, 0.3, 0.0}, 100);
  const FootstepPlan& plan = r.planner.plan();
  const double T = r.params.step_period_s;
  for (int i = 1; i < plan.count; ++i) {
    const Footstep& s = plan.steps[i];
    const Pose2 d = s.support_sole.relative(s.swing_to);
    if (s.swing() == Side::kLeft)
      EXPECT_NEAR(d.y_m, 2 * kHalf + 2 * 0.3 * T, 1e-9);
    else
      EXPECT_NEAR(d.y_m, -2 * kHalf, 1e-9);
    EXPECT_NEAR(d.x_m, 0.0, 1e-9);
  }
}

TEST(FootPlanner, TurningTurnsTheLeadingFootOutAndClosesTheOther) {
  PlannerRun r;
  const double omega = 0.5;
  r.step({0.0, 0.0, omega}, 100);
  const FootstepPlan& plan = r.planner.plan();
  for (int i = 1; i < plan.count; ++i) {
    const Footstep& s = plan.steps[i];
    const Pose2 d = s.support_sole.relative(s.swing_to);
    if (s.swing() == Side::kLeft)
      EXPECT_NEAR(d.yaw_rad, 2 * omega * r.params.step_period_s, 1e-9);
    else
      EXPECT_NEAR(d.yaw_rad, 0.0, 1e-9);
  }
  // The feet turn about the body: after two steps the heading changed by 2ωT.
  const Footstep& a = plan.steps[2];
  const Footstep& b = plan.steps[4];
  EXPECT_NEAR(wrap_angle(b.support_sole.yaw_rad - a.support_sole.yaw_rad),
              2 * omega * r.params.step_period_s, 1e-9);
}

TEST(FootPlanner, ForwardStepsAdvanceTheBodyByVelocityTimesPeriod) {
  PlannerRun r;
  r.step({0.5, 0.0, 0.0}, 100);
  const FootstepPlan& plan = r.planner.plan();
  for (int i = 1; i + 1 < plan.count; ++i) {
    const double advance = plan.steps[i + 1].support_sole.x_m - plan.steps[i].support_sole.x_m;
    EXPECT_NEAR(advance, 0.5 * r.params.step_period_s, 1e-9);
  }
}

TEST(FootPlanner, CommandsBeyondTheLimitsGiveStepsWithinThem) {
  PlannerRun r;
  const FootstepPlan& plan = r.step({5.0, -5.0, 40.0}, 200);
  EXPECT_DOUBLE_EQ(plan.velocity.vx_mps, r.params.max_vx_mps);
  EXPECT_DOUBLE_EQ(plan.velocity.vy_mps, -r.params.max_vy_mps);
  EXPECT_DOUBLE_EQ(plan.velocity.omega_radps, r.params.max_omega_radps);
  bool some_clamped = false;
  for (int i = 0; i < plan.count; ++i) {
    const Footstep& s = plan.steps[i];
    EXPECT_TRUE(r.planner.within_limits(s.support, s.support_sole, s.swing_to));
    const Pose2 d = s.support_sole.relative(s.swing_to);
    if (std::abs(std::abs(d.yaw_rad) - r.params.max_step_turn_rad) < 1e-9) some_clamped = true;
  }
  EXPECT_TRUE(some_clamped);
}

TEST(FootPlanner, WalkVectorChangesNoFasterThanTheAccelerationLimits) {
  PlannerRun r;
  WalkCommand last;
  for (int c = 0; c < 100; ++c) {
    const WalkCommand v =
        r.step({c < 50 ? 0.6 : -0.6, c < 50 ? -0.4 : 0.4, c < 50 ? 2.0 : -2.0}).velocity;
    EXPECT_LE(std::abs(v.vx_mps - last.vx_mps), r.params.max_accel_x_mps2 * 0.02 + 1e-12);
    EXPECT_LE(std::abs(v.vy_mps - last.vy_mps), r.params.max_accel_y_mps2 * 0.02 + 1e-12);
    EXPECT_LE(std::abs(v.omega_radps - last.omega_radps),
              r.params.max_accel_omega_radps2 * 0.02 + 1e-12);
    last = v;
  }
}

TEST(FootPlanner, ZeroCommandBringsTheFeetTogetherAndStops) {
  PlannerRun r;
  r.step({0.4, 0.2, 0.5}, 100);
  r.step({}, 30);  // decelerate
  const FootstepPlan& plan = r.planner.plan();
  ASSERT_TRUE(plan.ends_standing);
  const Footstep& stop = plan.steps[plan.count - 1];
  ASSERT_EQ(stop.kind, StepKind::kStop);
  const Pose2 d = stop.support_sole.relative(stop.swing_from);
  EXPECT_NEAR(d.x_m, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(d.y_m), 2 * kHalf, 1e-9);
  EXPECT_NEAR(d.yaw_rad, 0.0, 1e-9);
  r.step({}, 100);
  EXPECT_EQ(r.planner.plan().count, 0);
  const Pose2 feet = r.planner.plan().left_sole.relative(r.planner.plan().right_sole);
  EXPECT_NEAR(feet.y_m, -2 * kHalf, 1e-9);
  EXPECT_NEAR(feet.x_m, 0.0, 1e-9);
}

TEST(FootPlanner, AStartedStepKeepsItsTarget) {
  PlannerRun r;
  r.step({0.5, 0.0, 0.0}, 60);
  const Footstep current = r.planner.plan().steps[0];
  ASSERT_LE(current.start_tick, r.tick);
  const FootstepPlan& plan = r.step({-0.5, 0.3, -1.0});
  ASSERT_EQ(plan.steps[0].start_tick, current.start_tick);
  EXPECT_EQ(plan.steps[0].swing_to.x_m, current.swing_to.x_m);
  EXPECT_EQ(plan.steps[0].swing_to.y_m, current.swing_to.y_m);
  EXPECT_EQ(plan.steps[0].swing_to.yaw_rad, current.swing_to.yaw_rad);
  EXPECT_GT(plan.revision, 0u);
}

TEST(FootPlanner, NonFiniteCommandsAndBadDtAreRejected) {
  PlannerRun r;
  r.step({0.3, 0, 0}, 20);
  FootPlanner::Output o = r.planner.update({{std::nan(""), 0, 0}, r.tick}, 0.02);
  EXPECT_TRUE(o.command_rejected);
  EXPECT_LT(o.velocity.vx_mps, 0.3);  // decelerating towards zero
  for (double dt : {0.0, -0.02, std::nan(""), 1e6}) {
    const WalkCommand before = r.planner.plan().velocity;
    o = r.planner.update({{0.5, 0, 0}, r.tick}, dt);
    EXPECT_TRUE(o.dt_rejected) << dt;
    EXPECT_EQ(r.planner.plan().velocity, before);
  }
}

TEST(FootPlanner, ThousandsOfRandomWalkVectorsKeepEveryStepWithinLimits) {
  PlannerRun r;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int change = 0; change < 10000; ++change) {
    const WalkCommand c{0.9 * u(rng), 0.6 * u(rng), 3.0 * u(rng)};
    const FootstepPlan& plan = r.step(rng() % 5 == 0 ? WalkCommand{} : c, 1 + rng() % 3);
    for (int i = 0; i < plan.count; ++i) {
      const Footstep& s = plan.steps[i];
      if (s.kind != StepKind::kWalk) continue;
      ASSERT_TRUE(s.swing_to.is_finite());
      ASSERT_TRUE(r.planner.within_limits(s.support, s.support_sole, s.swing_to))
          << "change " << change << " step " << i;
      ++checked;
    }
    expect_chained(plan);
  }
  EXPECT_GT(checked, 10000);
}

TEST(FootPlannerParams, ValidationNamesTheKeyAndTheRange) {
  FootPlannerParams p;
  EXPECT_TRUE(p.validate("planner", kHalf).empty());
  p.step_period_s = 3.0;
  ParamErrors e = p.validate("planner", kHalf);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "planner.step_period_s");
  EXPECT_NE(e[0].message.find("[0.05, 1]"), std::string::npos) << e[0].message;
  p = FootPlannerParams{};
  p.min_step_y_m = 0.12;  // above the neutral spacing 0.11 m of type 0
  e = p.validate("planner", kHalf);
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(e[0].key, "planner.stance_width_extra_m");
  EXPECT_NE(e[0].message.find("0.11"), std::string::npos) << e[0].message;
  p = FootPlannerParams{};
  p.min_step_x_m = -0.0;
  p.max_step_x_m = 0.0;
  EXPECT_FALSE(p.validate("planner", kHalf).empty());
}

}  // namespace
}  // namespace rc3d::walk
