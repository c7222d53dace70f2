// Goals and the ball leaving the field (docs/referee.md §3.8-§3.12).
#include <gtest/gtest.h>

#include "match.hpp"

namespace rc3d::sim::referee::test {
namespace {

/// PlayOn with one robot of each team; the left one has just touched the ball.
class BallOut : public ::testing::Test {
 protected:
  void SetUp() override {
    left_ = m_.add(Team::kLeft, 5, 2.0, 5.0);
    right_ = m_.add(Team::kRight, 5, 6.0, -5.0, M_PI);
    m_.cycles(50);
    m_.referee.set_play_mode(PlayMode::kPlayOn);
    ASSERT_TRUE(m_.touch(left_));
    m_.cycle();
  }
  /// The ball put at `p` (trainer): out of the field after the next step.
  void put_ball(double x, double y, double vx = 0, double vy = 0) {
    m_.world.place_ball(Eigen::Vector3d(x, y, 0.042), Eigen::Vector3d(vx, vy, 0));
  }
  Match m_;
  RobotId left_, right_;
};

TEST_F(BallOut, OverATouchLineKickInForTheOtherTeamPlacedAfterThePause) {
  put_ball(4.0, 9.9, 0.0, 2.0);
  const int n = m_.until_mode(PlayMode::kKickInRight, 10);
  ASSERT_GT(n, 0);
  // During the 1 s pause the ball is not placed: it rolls on outside the field.
  m_.cycles(10);
  EXPECT_GT(m_.ball().y(), 10.1);
  const float since = m_.referee.state().mode_time_s();
  const int placed = m_.until([&] { return std::abs(m_.ball().y() - 9.958) < 1e-5; }, 60);
  ASSERT_GT(placed, 0);
  EXPECT_GE(m_.referee.state().mode_time_s(), 1.0f);
  EXPECT_LT(since, 1.0f);
  EXPECT_NEAR(m_.ball().x(), 4.0, 0.05) << "where it crossed (its last position inside)";
  EXPECT_EQ(m_.mode(), PlayMode::kKickInRight);
}

TEST_F(BallOut, OverTheOpponentsGoalLineAGoalKickOverTheOwnACornerKick) {
  put_ball(15.2, 4.0);
  m_.cycle();
  EXPECT_EQ(m_.mode(), PlayMode::kGoalKickRight) << "left touched last, right goal line";
  m_.referee.set_play_mode(PlayMode::kPlayOn);
  put_ball(-15.2, -4.0);
  m_.cycle();
  EXPECT_EQ(m_.mode(), PlayMode::kCornerKickRight) << "over the left team's own line";
  m_.cycles(55);
  EXPECT_NEAR(m_.ball().x(), -14.958, 1e-5);
  EXPECT_NEAR(m_.ball().y(), -5.483, 1e-5) << "(20 + 2.1) / 4 - 0.042, on the ball's side";
}

TEST_F(BallOut, AGoalKickHoldsTheBallOnTheSpotAndClearsTheArea) {
  const RobotId intruder = m_.add(Team::kLeft, 6, 14.0, 2.0);
  put_ball(15.3, 2.0);
  m_.cycle();
  ASSERT_EQ(m_.mode(), PlayMode::kGoalKickRight);
  m_.cycles(52);
  EXPECT_NEAR(m_.ball().x(), 14.0, 1e-6);
  EXPECT_NEAR(m_.ball().y(), 0.0, 1e-6);
  EXPECT_NEAR(m_.torso(intruder).x(), 10.7, 1e-5) << "out of the right penalty area";
}

TEST_F(BallOut, ABallNobodyTouchedRollsOnAndNothingIsAwarded) {
  Match fresh;
  fresh.add(Team::kLeft, 5, -5.0, 0.0);
  fresh.cycles(2);
  fresh.referee.set_play_mode(PlayMode::kPlayOn);
  fresh.world.place_ball(Eigen::Vector3d(3, 9.9, 0.042), Eigen::Vector3d(0, 2, 0));
  fresh.cycles(20);
  EXPECT_EQ(fresh.mode(), PlayMode::kPlayOn);
  EXPECT_GT(fresh.ball().y(), 10.2);
}

TEST_F(BallOut, AGoalIsSeenByTheSensorBoxBeforeTheStepScoresAndRestartsAfterThreeSeconds) {
  put_ball(14.7, 0.2, 3.0, 0.0);
  int n = 0;
  while (m_.mode() == PlayMode::kPlayOn && n < 40) {
    const double x_before = m_.ball().x();
    m_.cycle();
    ++n;
    if (m_.mode() == PlayMode::kGoalLeft) {
      EXPECT_GT(x_before, 15.0) << "the sensor box saw the ball where it was before the step";
    }
  }
  ASSERT_EQ(m_.mode(), PlayMode::kGoalLeft);
  EXPECT_EQ(m_.referee.state().score_left(), 1);
  EXPECT_FALSE(m_.referee.state().paused()) << "the scoring update was PlayOn's";
  m_.cycle();
  EXPECT_TRUE(m_.referee.state().paused()) << "Goal_Left's updates pause";
  const int pause = m_.until_mode(PlayMode::kKickOffRight, 200) + 1;
  EXPECT_GE(pause, 150);
  EXPECT_LE(pause, 151);
  EXPECT_EQ(m_.ball(), Eigen::Vector3d(0, 0, 0.042f));
  // The scene graph (what the monitor and vision show) has the ball in the goal until
  // the next step copies ODE into it.
  EXPECT_GT(m_.world.scene_ball_position().x(), 15.0);
  m_.cycle();
  EXPECT_LT(m_.world.scene_ball_position().norm(), 0.1);
}

TEST_F(BallOut, BesideTheGoalOrOverTheBarIsNoGoal) {
  put_ball(14.9, 1.3, 3.0, 0.0);
  m_.until([&] { return m_.mode() != PlayMode::kPlayOn; }, 20);
  EXPECT_EQ(m_.mode(), PlayMode::kGoalKickRight);
  EXPECT_EQ(m_.referee.state().score_left(), 0);
}

}  // namespace
}  // namespace rc3d::sim::referee::test
