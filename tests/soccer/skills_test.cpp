// The skills as pure functions of the pose and the ball: go to a pose while
// turning, line up behind the ball, walk round it from the wrong side, dribble.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rc3d/soccer/skills/approach_ball.hpp"
#include "rc3d/soccer/skills/dribble.hpp"
#include "rc3d/soccer/skills/go_to_pose.hpp"
#include "rc3d/soccer/skills/goalie.hpp"

namespace rc3d::soccer::skills {
namespace {

/// Integrates walk commands as an ideal robot (the command is the motion).
Pose2 move(const Pose2& p, const nao::WalkCommand& c, double dt) {
  const double ch = std::cos(p.yaw_rad), sh = std::sin(p.yaw_rad);
  return {p.x_m + (ch * c.vx_mps - sh * c.vy_mps) * dt, p.y_m + (sh * c.vx_mps + ch * c.vy_mps) * dt,
          wrap_angle(p.yaw_rad + c.omega_radps * dt)};
}

TEST(GoToPose, WalksAndTurnsAtOnceAndArrives) {
  const GoToParams p;
  Pose2 pose{0, 0, 0};
  const Pose2 target{3.0, 2.0, std::numbers::pi / 2};
  const nao::WalkCommand first = go_to_pose(pose, target, p);
  // No stop-and-turn: the first command both translates and turns.
  EXPECT_GT(std::hypot(first.vx_mps, first.vy_mps), 0.2);
  EXPECT_GT(first.omega_radps, 0.1);
  for (int i = 0; i < 1000; ++i) pose = move(pose, go_to_pose(pose, target, p), 0.02);
  EXPECT_NEAR(pose.x_m, 3.0, 0.08);
  EXPECT_NEAR(pose.y_m, 2.0, 0.08);
  EXPECT_NEAR(wrap_angle(pose.yaw_rad - target.yaw_rad), 0.0, 0.15);
}

TEST(GoToPose, StaysWithinTheWalkLimits) {
  GoToParams p;
  for (double a = -3.1; a < 3.1; a += 0.3) {
    const auto c = go_to_pose({0, 0, 0}, {10 * std::cos(a), 10 * std::sin(a), a}, p);
    EXPECT_LE(c.vx_mps, p.limits.max_vx_mps + 1e-9);
    EXPECT_GE(c.vx_mps, -p.limits.max_vx_back_mps - 1e-9);
    EXPECT_LE(std::abs(c.vy_mps), p.limits.max_vy_mps + 1e-9);
    EXPECT_LE(std::abs(c.omega_radps), p.limits.max_omega_radps + 1e-9);
  }
}

TEST(GoToPose, TurnsLessAtSpeed) {
  // The walk falls when it turns fast at top speed: the turn limit shrinks with vx.
  const WalkLimits l;
  const auto fast = clamp_to_limits({l.max_vx_mps, 0.0}, 10.0, l);
  const auto slow = clamp_to_limits({0.0, 0.0}, 10.0, l);
  EXPECT_NEAR(slow.omega_radps, l.max_omega_radps, 1e-12);
  EXPECT_NEAR(fast.omega_radps, l.max_omega_radps * l.turn_at_speed_fraction, 1e-12);
}

TEST(ApproachBall, LinesUpBehindTheBallFromTheWrongSideWithoutWalkingThroughIt) {
  const ApproachParams p;
  const Vec2 ball(0, 0), target(5, 0);
  Pose2 pose{1.0, 0.05, std::numbers::pi};  // in front of the ball, facing it
  double closest = 1e9;
  bool aligned = false;
  for (int i = 0; i < 1500 && !aligned; ++i) {
    const ApproachOutput a = approach_ball(pose, ball, target, p);
    aligned = a.aligned;
    pose = move(pose, a.walk, 0.02);
    closest = std::min(closest, (position(pose) - ball).norm());
  }
  EXPECT_TRUE(aligned);
  EXPECT_LT(pose.x_m, -0.05);
  EXPECT_NEAR(pose.y_m, 0.0, p.aligned_lateral_m);
  EXPECT_GT(closest, 0.12);  // went round, not through
}

TEST(Dribble, PushesForwardOnceLinedUpAndSteersToTheTarget) {
  Dribble d;
  const Vec2 ball(0, 0), target(5, 1);
  const double dir = bearing(ball, target);
  const Pose2 behind{-0.17 * std::cos(dir), -0.17 * std::sin(dir), dir};
  const Dribble::Output o = d.update(behind, ball, target);
  EXPECT_TRUE(o.dribbling);
  EXPECT_NEAR(o.walk.vx_mps, d.params().speed_mps, 1e-9);
  // The ball far to the side: line up again.
  const Dribble::Output lost = d.update(behind, {0.0, 1.0}, target);
  EXPECT_FALSE(lost.dribbling);
}

TEST(Dribble, ChasesABallRolledAheadAndStepsOntoItsLineWithoutTurning) {
  Dribble d;
  const Vec2 target(10, 0);
  // Lined up, then the ball rolls 1.5 m ahead: still pushing, at full speed.
  ASSERT_TRUE(d.update({-0.17, 0.0, 0.0}, {0.0, 0.0}, target).dribbling);
  const Dribble::Output chase = d.update({-0.17, 0.0, 0.0}, {1.5, 0.0}, target);
  EXPECT_TRUE(chase.dribbling);
  EXPECT_NEAR(chase.walk.vx_mps, d.params().speed_mps, 1e-9);
  // 0.1 m left of the ball's line, facing along it: the translation, not the
  // heading, takes the robot back onto the line.
  const Dribble::Output off = d.update({-0.5, 0.1, 0.0}, {0.0, 0.0}, target);
  EXPECT_TRUE(off.dribbling);
  EXPECT_LT(off.walk.vy_mps, -0.05);
  EXPECT_GT(off.walk.vx_mps, 0.4);
  EXPECT_NEAR(off.walk.omega_radps, 0.0, 1e-9);
  // Level with the ball: lost, lining up again.
  EXPECT_FALSE(d.update({0.0, 0.2, 0.0}, {0.0, 0.0}, target).dribbling);
}

TEST(Goalie, StandsOnTheBallGoalLineInFrontOfTheMouth) {
  const GoalieParams p;
  const Pose2 g = goalie_pose({-10.0, 3.0}, p);
  const Vec2 to_ball = Vec2(-10.0, 3.0) - kOwnGoal_m;
  const Vec2 to_goalie = position(g) - kOwnGoal_m;
  EXPECT_NEAR(to_ball.x() * to_goalie.y() - to_ball.y() * to_goalie.x(), 0.0, 1e-9);
  EXPECT_LE(std::abs(g.y_m), p.max_abs_y_m);
  EXPECT_GT(g.x_m, kOwnGoal_m.x());
  EXPECT_TRUE(goalie_clears({-13.5, 0.5}, p));
  EXPECT_FALSE(goalie_clears({-5.0, 0.0}, p));
}

}  // namespace
}  // namespace rc3d::soccer::skills
