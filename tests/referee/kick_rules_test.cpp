// The kick rules (docs/referee.md §4.1): the indirect kick-off, goals straight from an
// indirect kick, own goals from a direct one, and the taker's second touch.
#include <gtest/gtest.h>

#include "match.hpp"

namespace rc3d::sim::referee::test {
namespace {

/// The ball put at `p` with velocity `v` by the trainer (no touch).
void put_ball(Match& m, double x, double y, double vx = 0.0) {
  m.world.place_ball(Eigen::Vector3d(x, y, 0.042), Eigen::Vector3d(vx, 0, 0));
}

/// Into the right goal: the sensor box sees it within a few cycles.
void shoot_into_right_goal(Match& m) {
  put_ball(m, 14.8, 0.0, 3.0);
  m.until([&] { return m.mode() != PlayMode::kPlayOn; }, 20);
}

TEST(KickOffRule, TheKickOffTeamCannotScoreBeforeTheBallWasPlayedOn) {
  Match m;
  const RobotId taker = m.add(Team::kLeft, 9, -0.35, 0.0);
  const RobotId mate = m.add(Team::kLeft, 10, -0.35, 1.0);
  m.connect_without_body();  // more than two agents: the kick-off is indirect
  m.cycles(50);
  m.referee.kick_off(Team::kLeft, Team::kLeft);
  ASSERT_TRUE(m.touch(taker, 0.5));
  ASSERT_EQ(m.mode(), PlayMode::kPlayOn);
  put_ball(m, 0.0, 0.7);
  m.cycles(3);
  ASSERT_TRUE(m.touch(mate, 0.5)) << "a teammate, inside the centre circle";
  put_ball(m, 0.0, 3.0);
  m.cycle();
  shoot_into_right_goal(m);
  EXPECT_EQ(m.mode(), PlayMode::kGoalKickRight) << "no goal: the ban still holds";
  EXPECT_EQ(m.referee.state().score_left(), 0);
}

TEST(KickOffRule, ATouchOutsideTheCircleLiftsTheBan) {
  Match m;
  const RobotId taker = m.add(Team::kLeft, 9, -0.35, 0.0);
  const RobotId mate = m.add(Team::kLeft, 10, -0.35, 3.0);
  m.connect_without_body();
  m.cycles(50);
  m.referee.kick_off(Team::kLeft, Team::kLeft);
  ASSERT_TRUE(m.touch(taker, 0.5));
  put_ball(m, 0.0, 5.0);
  m.cycles(3);
  ASSERT_TRUE(m.touch(mate, 0.5)) << "outside the 2 m circle";
  m.cycle();
  shoot_into_right_goal(m);
  EXPECT_EQ(m.mode(), PlayMode::kGoalLeft);
  EXPECT_EQ(m.referee.state().score_left(), 1);
}

TEST(KickOffRule, WithTwoAgentsTheKickOffIsDirect) {
  Match m;
  const RobotId taker = m.add(Team::kLeft, 9, -0.35, 0.0);
  m.cycles(50);
  m.referee.kick_off(Team::kLeft, Team::kLeft);
  ASSERT_TRUE(m.touch(taker, 0.5));
  put_ball(m, 0.0, 5.0);
  m.cycle();
  shoot_into_right_goal(m);
  EXPECT_EQ(m.mode(), PlayMode::kGoalLeft) << "one robot: no kick taker recorded";
}

/// A kick-in for the right team taken by `taker` (the ball placed, touched after the
/// pause); returns false if the touch did not happen.
bool take_kick_in(Match& m, RobotId taker, RobotId left) {
  if (!m.touch(left)) return false;
  put_ball(m, 3.0, -9.95);
  m.world.place_ball(Eigen::Vector3d(3.0, -9.95, 0.042), Eigen::Vector3d(0, -2, 0));
  if (m.until_mode(PlayMode::kKickInRight, 5) < 0) return false;
  m.until([&] { return std::abs(m.ball().y() + 9.958) < 1e-5; }, 60);  // placed
  m.cycles(3);  // the taker's touch must come later than the pause + 0.03 s
  if (!m.step_onto_ball(taker) || m.mode() != PlayMode::kPlayOn) return false;
  // The ball played into the field; the taker turned to face it.
  m.world.place_ball(Eigen::Vector3d(3.0, -6.0, 0.042));
  m.world.place_robot(taker, 3.0, -8.0, nao::Placement::kAgentRadius_m, M_PI / 2);
  return true;
}

/// PlayOn with a left robot and a right one near the right touch line, settled.
class KickInRule : public ::testing::Test {
 protected:
  void SetUp() override {
    left_ = m_.add(Team::kLeft, 5, -3.0, 0.0);
    taker_ = m_.add(Team::kRight, 5, 3.0, -9.3, -M_PI / 2);
    m_.referee.set_play_mode(PlayMode::kPlayOn);
  }
  void start() {
    m_.cycles(50);
    ASSERT_TRUE(take_kick_in(m_, taker_, left_));
  }
  Match m_;
  RobotId left_, taker_;
};

TEST_F(KickInRule, AGoalStraightFromTheIndirectKickInIsAGoalKick) {
  m_.connect_without_body();
  start();
  // Straight into the left goal: the last touch is the taker's kick.
  m_.world.place_ball(Eigen::Vector3d(-14.8, 0.0, 0.042), Eigen::Vector3d(-3, 0, 0));
  m_.until([&] { return m_.mode() != PlayMode::kPlayOn; }, 20);
  EXPECT_EQ(m_.mode(), PlayMode::kGoalKickLeft);
  EXPECT_EQ(m_.referee.state().score_right(), 0);
}

TEST_F(KickInRule, TheTakersSecondTouchIsAnIndirectFreeKickForTheOtherTeam) {
  start();
  m_.cycles(10);  // 0.2 s later: not the same kick any more
  ASSERT_TRUE(m_.touch(taker_, 0.5));
  EXPECT_EQ(m_.mode(), PlayMode::kFreeKickLeft) << "also with only two agents";
}

TEST_F(KickInRule, AnotherPlayersTouchEndsTheCheck) {
  start();
  m_.cycles(10);
  ASSERT_TRUE(m_.touch(left_, 0.5));
  m_.cycles(10);
  ASSERT_TRUE(m_.touch(taker_, 0.5));
  EXPECT_EQ(m_.mode(), PlayMode::kPlayOn);
}

TEST(CornerKickRule, AnOwnGoalStraightFromTheDirectCornerIsACornerForTheOtherTeam) {
  Match m;
  const RobotId left = m.add(Team::kLeft, 5, -3.0, 0.0);
  const RobotId taker = m.add(Team::kRight, 5, 13.0, 5.0, 0.0);
  m.connect_without_body();
  m.referee.set_play_mode(PlayMode::kPlayOn);
  m.cycles(50);
  ASSERT_TRUE(m.touch(left));
  put_ball(m, 15.2, 5.0);  // over the right goal line, left touched last
  ASSERT_GT(m.until_mode(PlayMode::kGoalKickRight, 3), 0);
  // The trainer makes it a corner for the right team, to be taken by `taker`.
  m.referee.set_play_mode(PlayMode::kCornerKickRight);
  m.until([&] { return std::abs(m.ball().x() + 14.958) < 1e-5; }, 60);
  m.cycles(3);
  ASSERT_TRUE(m.step_onto_ball(taker));
  ASSERT_EQ(m.mode(), PlayMode::kPlayOn);
  // Straight into its own (right) goal.
  m.world.place_ball(Eigen::Vector3d(14.8, 0.0, 0.042), Eigen::Vector3d(3, 0, 0));
  m.until([&] { return m.mode() != PlayMode::kPlayOn; }, 20);
  EXPECT_EQ(m.mode(), PlayMode::kCornerKickLeft);
  EXPECT_EQ(m.referee.state().score_left(), 0);
}

}  // namespace
}  // namespace rc3d::sim::referee::test
