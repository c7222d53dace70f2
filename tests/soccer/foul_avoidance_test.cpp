// Not charging (foul_avoidance.hpp): a player walking at speed toward an opponent
// close by slows below the rule's 0.4 m/s and steps aside; one going for the ball
// near it, or with nobody in the way, keeps its speed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rc3d/soccer/foul_avoidance.hpp"

namespace rc3d::soccer {
namespace {

nao::WalkCommand forward(double v) {
  nao::WalkCommand c;
  c.vx_mps = v;
  c.omega_radps = 0.2;
  return c;
}

double speed(const nao::WalkCommand& c) { return std::hypot(c.vx_mps, c.vy_mps); }

const Pose2 kPose{2.0, 1.0, 0.5};  // heading 0.5 rad on the field

/// A field point at `range` and `bearing` (robot frame) from kPose.
Vec2 ahead(double range, double bearing) {
  return to_field(kPose, Vec2(range * std::cos(bearing), range * std::sin(bearing)));
}

TEST(AvoidCharging, SlowsBelowTheRulesSpeedForAnOpponentInTheWay) {
  const ChargingParams p;
  const std::vector<Vec2> opponents{ahead(0.6, 0.2)};
  const Vec2 ball = ahead(5.0, 0.0);  // far: no exemption
  const ChargingCheck c = avoid_charging(forward(0.6), kPose, opponents, ball, p);
  EXPECT_TRUE(c.slowed);
  EXPECT_LE(speed(c.walk), p.max_speed_mps + 1e-9);
  EXPECT_LT(speed(c.walk), 0.4);
  EXPECT_GT(c.walk.vx_mps, 0.1) << "it still walks on";
  // The opponent is a little to the left: pass it on the right.
  EXPECT_LT(c.walk.vy_mps, 0.0);
  EXPECT_DOUBLE_EQ(c.walk.omega_radps, 0.2) << "the turn is left alone";
}

TEST(AvoidCharging, KeepsSpeedWhenNobodyIsInTheWay) {
  const ChargingParams p;
  const Vec2 ball = ahead(5.0, 0.0);
  // Behind, beside (outside the cone) and far ahead.
  const std::vector<Vec2> opponents{ahead(0.5, 3.0), ahead(0.5, 1.6), ahead(2.0, 0.0)};
  const ChargingCheck c = avoid_charging(forward(0.6), kPose, opponents, ball, p);
  EXPECT_FALSE(c.slowed);
  EXPECT_DOUBLE_EQ(c.walk.vx_mps, 0.6);
  // A walk already slow enough is never changed.
  const ChargingCheck slow = avoid_charging(forward(0.25), kPose, std::vector<Vec2>{ahead(0.4, 0.0)}, ball, p);
  EXPECT_FALSE(slow.slowed);
}

TEST(AvoidCharging, GoingForTheBallNearItIsNotCharging) {
  const ChargingParams p;
  // The ball straight ahead 0.5 m, the opponent beyond it a little aside: the rule
  // calls no charge (near the ball, going more toward the ball than the opponent).
  const std::vector<Vec2> opponents{ahead(0.8, 0.4)};
  const ChargingCheck c = avoid_charging(forward(0.6), kPose, opponents, ahead(0.5, 0.0), p);
  EXPECT_FALSE(c.slowed);
  // The same opponent with the ball off to the side: slow.
  const ChargingCheck side = avoid_charging(forward(0.6), kPose, opponents, ahead(0.5, -1.2), p);
  EXPECT_TRUE(side.slowed);
}

}  // namespace
}  // namespace rc3d::soccer
