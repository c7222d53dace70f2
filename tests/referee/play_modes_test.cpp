// The play modes on scripted World states (docs/referee.md §3.5-§3.7, §2.5): what each
// update does with the ball and the robots, and the cycle of every mode change.
#include <gtest/gtest.h>

#include "match.hpp"

#include <cmath>

namespace rc3d::sim::referee::test {
namespace {

TEST(BeforeKickOff, NothingBeforeAnAgentConnectsThenTheBallIsHeldAndOneCoinIsDrawn) {
  Match m;
  m.world.place_ball(Eigen::Vector3d(3, 2, 0.042), Eigen::Vector3d(1, 0, 0));
  m.cycles(5);
  EXPECT_GT(m.ball().x(), 3.0) << "no agent: the ball rolls";
  EXPECT_EQ(m.referee.rand_calls(), 0u);
  m.connect_without_body();  // a connection without a body counts
  m.cycle();
  EXPECT_EQ(m.ball(), Eigen::Vector3d(0, 0, 0.042f)) << "held on the centre spot";
  EXPECT_EQ(m.referee.rand_calls(), 1u) << "the clearing order's coin, nothing else";
  EXPECT_TRUE(m.referee.state().paused());
  EXPECT_EQ(m.referee.state().time_s(), 0.0f);
}

TEST(BeforeKickOff, RobotsInTheOpponentHalfGoTwoAndAHalfMetresIntoTheirOwn) {
  Match m;
  const RobotId left = m.add(Team::kLeft, 2, 1.0, 3.0);
  const RobotId right = m.add(Team::kRight, 2, -4.0, -3.0, M_PI);
  const RobotId home = m.add(Team::kLeft, 3, -6.0, 0.0);
  m.cycle();
  EXPECT_NEAR(m.torso(left).x(), -2.5, 1e-5);
  EXPECT_NEAR(m.torso(left).y(), 3.0, 0.01) << "y kept";
  EXPECT_NEAR(m.torso(right).x(), 2.5, 1e-5);
  EXPECT_NEAR(m.torso(home).x(), -6.0, 0.01) << "in its own half: left alone";
  // One coin and the two team shuffles (2 left robots: 1 draw, 1 right robot: none).
  EXPECT_EQ(m.referee.rand_calls(), 2u);
}

TEST(KickOff, DefendersLeaveTheHalfAndTheCircleTheKickOffTeamOnlyTheOtherHalf) {
  Match m;
  const RobotId defender_in_half = m.add(Team::kRight, 2, -3.0, 4.0, M_PI);
  const RobotId defender_in_circle = m.add(Team::kRight, 3, 1.2, 0.6, M_PI);
  const RobotId kicker_in_circle = m.add(Team::kLeft, 2, 0.3, -0.5);
  const RobotId kicker_beyond = m.add(Team::kLeft, 3, 4.0, -6.0);
  m.referee.kick_off(Team::kLeft, Team::kLeft);
  m.cycle();
  EXPECT_NEAR(m.torso(defender_in_half).x(), 2.5, 1e-5);
  EXPECT_NEAR(m.torso(defender_in_circle).x(), 2.5, 1e-5) << "out of the 2 m circle";
  EXPECT_NEAR(m.torso(kicker_in_circle).x(), 0.3, 0.01) << "wholly inside the circle: stays";
  EXPECT_NEAR(m.torso(kicker_beyond).x(), -2.5, 1e-5);
  EXPECT_FALSE(m.referee.state().paused());
  EXPECT_EQ(m.mode(), PlayMode::kKickOffLeft);
}

TEST(KickOff, TheFirstTouchStartsPlayInItsOwnCycle) {
  Match m;
  const RobotId kicker = m.add(Team::kLeft, 9, -0.35, 0.0);
  m.cycles(50);  // BeforeKickOff: lands and settles
  m.referee.kick_off(Team::kLeft, Team::kLeft);
  m.cycle();
  ASSERT_EQ(m.mode(), PlayMode::kKickOffLeft);
  ASSERT_TRUE(m.touch(kicker, 0.5));
  EXPECT_EQ(m.mode(), PlayMode::kPlayOn) << "the touching cycle's update";
}

TEST(KickOff, NoTouchForFifteenSecondsIsADropBallAtTheBallsPlace) {
  Match m;
  const RobotId near = m.add(Team::kRight, 4, 1.5, 0.0, M_PI);
  m.cycles(50);
  m.referee.kick_off(Team::kLeft, Team::kLeft);  // trainer: before the next step
  const int n = m.until_mode(PlayMode::kPlayOn, 800);
  // The trainer's kick-off comes before the update's increment: the n-th update sees
  // n increments, and 750 of them are the first float sum above 15 s.
  EXPECT_EQ(n, 750) << "mode time > 15 s";
  EXPECT_NEAR(m.ball().x(), 0.0, 1e-6);
  EXPECT_NEAR(m.torso(near).x(), 2.5, 1e-5) << "the kick-off clearing put it at 2.5 m";
}

TEST(Halves, HalfTimeIsBeforeKickOffOfHalfTwoThenGameOver) {
  Match m;
  m.add(Team::kLeft, 2, -5.0, 0.0);
  m.referee.kick_off(Team::kNone, Team::kRight);
  EXPECT_EQ(m.mode(), PlayMode::kKickOffLeft) << "half 1's first kickOff None: left";
  m.referee.set_play_mode(PlayMode::kPlayOn);
  m.referee.set_time(299.9f);
  const int n = m.until_mode(PlayMode::kBeforeKickOff, 20);
  ASSERT_GT(n, 0);
  EXPECT_EQ(m.referee.state().half(), 2);
  EXPECT_GE(m.referee.state().time_s(), 300.0f);
  const float frozen = m.referee.state().time_s();
  m.cycles(3);
  EXPECT_EQ(m.referee.state().time_s(), frozen) << "the clock stands until the kick-off";
  // The second half's kickOff None goes to the right team.
  m.referee.kick_off(Team::kNone, Team::kLeft);
  EXPECT_EQ(m.mode(), PlayMode::kKickOffRight);
  m.referee.set_time(599.95f);
  m.until_mode(PlayMode::kGameOver, 10);
  EXPECT_EQ(m.mode(), PlayMode::kGameOver);
  // A trainer mode after the end is undone one update later.
  m.referee.set_play_mode(PlayMode::kPlayOn);
  m.cycle();
  EXPECT_EQ(m.mode(), PlayMode::kGameOver);
  EXPECT_FALSE(m.referee.state().paused()) << "GameOver is unpaused";
}

TEST(PlayOn, TheTrainersPlayOnUnpausesAsUpdatePlayOnDoes) {
  Match m;
  m.add(Team::kLeft, 2, -5.0, 0.0);
  m.cycle();
  EXPECT_TRUE(m.referee.state().paused());
  m.referee.set_play_mode(PlayMode::kPlayOn);
  m.cycle();
  EXPECT_FALSE(m.referee.state().paused());
  m.referee.set_play_mode(PlayMode::kGoalLeft);
  m.cycle();
  EXPECT_TRUE(m.referee.state().paused()) << "a goal pauses";
  m.referee.set_play_mode(PlayMode::kOffsideLeft);
  m.cycle();
  EXPECT_TRUE(m.referee.state().paused()) << "offside leaves the flag as it was";
}

TEST(DropBall, OutOfThePenaltyAreaOntoTheFieldBothTeamsClearedThenPlayOn) {
  Match m;
  const RobotId left = m.add(Team::kLeft, 2, -12.5, 2.6);
  const RobotId right = m.add(Team::kRight, 2, -13.0, 4.0, M_PI);
  m.referee.set_play_mode(PlayMode::kPlayOn);  // BeforeKickOff would clear the halves
  m.cycles(2);
  m.world.place_ball(Eigen::Vector3d(-14.0, 1.0, 0.3));
  m.referee.drop_ball(m.world, m.agents);
  EXPECT_EQ(m.mode(), PlayMode::kPlayOn);
  EXPECT_NEAR(m.ball().x(), -13.2, 1e-6) << "the area's front corner";
  EXPECT_NEAR(m.ball().y(), 3.0, 1e-6);
  EXPECT_NEAR(m.ball().z(), 0.3, 1e-6) << "dropped from its height";
  // Both robots were within 2 m: moved 2.5 m from the ball towards their own goal
  // (the left one sideways: -13.2 - 2.5 is behind its goal line).
  EXPECT_NEAR(m.torso(left).y(), 0.5, 1e-5);
  EXPECT_NEAR(m.torso(left).x(), -12.5, 0.01);
  EXPECT_NEAR(m.torso(right).x(), -10.7, 1e-5);
}

}  // namespace
}  // namespace rc3d::sim::referee::test
