// The kick decision (skills/shoot.hpp): a shot is taken only near the goal, with
// no opponent at the ball, the heading between the posts and the ball on the
// kick's spot; the shot pose puts the ball there facing the goal.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rc3d/soccer/skills/shoot.hpp"

namespace rc3d::soccer::skills {
namespace {

/// Shots within 2 m of the goal (the default has shots off).
ShootParams shooting() {
  ShootParams p;
  p.max_range_m = 2.0;
  return p;
}
const ShootParams kParams = shooting();

/// A robot lined up with `foot` for the ball at `ball`.
Pose2 lined_up(const Vec2& ball, agent::KickFoot foot) {
  return shot_pose(ball, kTheirGoal_m, foot, kParams);
}

TEST(Shoot, TheShotPosePutsTheBallOnTheSpotFacingTheGoal) {
  const Vec2 ball(13.5, 0.8);
  for (agent::KickFoot foot : {agent::KickFoot::kRight, agent::KickFoot::kLeft}) {
    const Pose2 p = lined_up(ball, foot);
    const Vec2 b = to_robot(p, ball);
    EXPECT_NEAR((b - kick_spot_robot_m(foot, kParams)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(wrap_angle(p.yaw_rad - bearing(ball, kTheirGoal_m)), 0.0, 1e-9);
  }
  // The right foot's spot is to the right of the torso, the left one's to the left.
  EXPECT_LT(kick_spot_robot_m(agent::KickFoot::kRight, kParams).y(), 0.0);
  EXPECT_GT(kick_spot_robot_m(agent::KickFoot::kLeft, kParams).y(), 0.0);
  EXPECT_GT(kParams.right_spot_robot_m.x(), 0.05) << "the kick's spot is in front of the robot";
}

TEST(Shoot, KicksWhenLinedUpNearTheGoalWithNobodyAtTheBall) {
  const Vec2 ball(13.6, -0.5);
  const ShotCheck s = check_shot(lined_up(ball, agent::KickFoot::kRight), ball, kTheirGoal_m, {}, kParams);
  EXPECT_TRUE(s.kick_now());
  EXPECT_EQ(s.foot, agent::KickFoot::kRight);
  const ShotCheck left =
      check_shot(lined_up(ball, agent::KickFoot::kLeft), ball, kTheirGoal_m, {}, kParams);
  EXPECT_TRUE(left.kick_now());
  EXPECT_EQ(left.foot, agent::KickFoot::kLeft);
}

TEST(Shoot, DoesNotKickOffTheSpotOffAimFarOrWithAnOpponentAtTheBall) {
  const Vec2 ball(13.6, -0.5);
  const Pose2 good = lined_up(ball, agent::KickFoot::kRight);
  // The ball 4 cm off the spot (the robot 4 cm back).
  Pose2 back = good;
  back.x_m -= 0.04 * std::cos(good.yaw_rad);
  back.y_m -= 0.04 * std::sin(good.yaw_rad);
  const ShotCheck off = check_shot(back, ball, kTheirGoal_m, {}, kParams);
  EXPECT_FALSE(off.on_spot);
  EXPECT_FALSE(off.kick_now());
  // Turned 0.6 rad: the kick would pass the post.
  const Vec2 ball_wide(13.0, 0.0);
  Pose2 turned = lined_up(ball_wide, agent::KickFoot::kRight);
  turned.yaw_rad += 0.6;
  EXPECT_FALSE(check_shot(turned, ball_wide, kTheirGoal_m, {}, kParams).aimed);
  // Too far from the goal for the kick.
  const Vec2 far(8.0, 0.0);
  const ShotCheck f = check_shot(lined_up(far, agent::KickFoot::kRight), far, kTheirGoal_m, {}, kParams);
  EXPECT_FALSE(f.in_range);
  EXPECT_FALSE(f.kick_now());
  // An opponent 0.5 m from the ball would take it during the kick.
  const std::vector<Vec2> opponent{ball + Vec2(0.3, 0.4)};
  const ShotCheck blocked = check_shot(good, ball, kTheirGoal_m, opponent, kParams);
  EXPECT_FALSE(blocked.clear);
  EXPECT_FALSE(blocked.kick_now());
  // One 2 m away does not.
  EXPECT_TRUE(check_shot(good, ball, kTheirGoal_m, std::vector<Vec2>{ball + Vec2(0.0, 2.0)}, kParams).kick_now());
}

}  // namespace
}  // namespace rc3d::soccer::skills
