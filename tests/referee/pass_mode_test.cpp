// Pass mode (docs/referee.md §3.13, §4.7): when `(pass)` is accepted, what pass mode
// keeps away, when it ends, and the 10 s in which its team may not score.
#include <gtest/gtest.h>

#include "match.hpp"

namespace rc3d::sim::referee::test {
namespace {

/// PlayOn; a left robot 0.3 m behind the ball at rest, a right one far away.
class PassMode : public ::testing::Test {
 protected:
  void SetUp() override {
    passer_ = m_.add(Team::kLeft, 6, -3.0, 0.0);
    mate_ = m_.add(Team::kLeft, 7, -3.0, 4.0);
    opponent_ = m_.add(Team::kRight, 6, 5.0, 0.0, M_PI);
    m_.referee.set_play_mode(PlayMode::kPlayOn);
    m_.cycles(40);
    m_.world.place_ball(Eigen::Vector3d(-2.7, 0.0, 0.042));
    m_.cycles(3);  // the referee's distances see the ball at the robot's feet
  }
  PassResult pass(std::size_t agent = 0) {
    return m_.referee.request_pass(m_.world, m_.agents, m_.agents.at(agent));
  }
  Match m_;
  RobotId passer_, mate_, opponent_;
};

TEST_F(PassMode, AcceptedAtRestAtThePassersFeetItLastsFourSeconds) {
  const PassResult r = pass();
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_EQ(m_.mode(), PlayMode::kPassLeft) << "set when the request is executed";
  const int n = m_.until_mode(PlayMode::kPlayOn, 300);
  EXPECT_GE(n, 200);
  EXPECT_LE(n, 201) << "mode time >= 4 s";
}

TEST_F(PassMode, OpponentsAreKeptAMetreFromTheBall) {
  ASSERT_TRUE(pass().accepted);
  m_.cycle();
  m_.world.place_robot(opponent_, -2.7 + 0.6, 0.0, nao::Placement::kAgentRadius_m, M_PI);
  m_.cycle();
  EXPECT_NEAR((m_.torso(opponent_) - m_.ball()).head<2>().norm(), 1.1, 0.01)
      << "repelled to 1.0 + 0.1 m";
  EXPECT_EQ(m_.mode(), PlayMode::kPassLeft);
}

TEST_F(PassMode, TheFirstTouchEndsIt) {
  ASSERT_TRUE(pass().accepted);
  m_.cycles(5);
  ASSERT_TRUE(m_.touch(mate_, 0.5));
  EXPECT_EQ(m_.mode(), PlayMode::kPlayOn);
}

TEST_F(PassMode, RefusedWhenTheBallMovesTheRobotIsFarOrAnOpponentIsNear) {
  m_.world.place_ball(Eigen::Vector3d(-2.7, 0.0, 0.042), Eigen::Vector3d(0.2, 0, 0));
  EXPECT_FALSE(pass().accepted) << "ball moving";
  m_.world.place_ball(Eigen::Vector3d(-2.7, 0.0, 0.042));
  EXPECT_FALSE(pass(1).accepted) << "the teammate 4 m away";
  EXPECT_FALSE(pass(2).accepted) << "the right robot far from the ball";
  m_.world.place_robot(opponent_, -2.0, 0.5, nao::Placement::kAgentRadius_m, M_PI);
  EXPECT_FALSE(pass().accepted) << "an opponent within 1 m now";
  m_.world.place_robot(opponent_, 5.0, 0.0, nao::Placement::kAgentRadius_m, M_PI);
  m_.referee.set_play_mode(PlayMode::kKickInLeft);
  EXPECT_FALSE(pass().accepted) << "only in PlayOn";
  m_.referee.set_play_mode(PlayMode::kPlayOn);
  EXPECT_TRUE(pass().accepted);
}

TEST_F(PassMode, TheTeamMayNotRetryWithinThreeSecondsOfItsLast) {
  ASSERT_TRUE(pass().accepted);
  m_.cycle();
  m_.referee.set_play_mode(PlayMode::kPlayOn);  // ended after one update
  m_.world.place_ball(Eigen::Vector3d(-2.7, 0.0, 0.042));
  m_.cycles(100);
  EXPECT_FALSE(pass().accepted) << "2 s after";
  m_.cycles(60);
  m_.world.place_ball(Eigen::Vector3d(-2.7, 0.0, 0.042));
  m_.cycles(3);
  EXPECT_TRUE(pass().accepted) << "3.2 s after";
}

TEST_F(PassMode, AGoalInTheTenSecondsAfterIsAGoalKickUnlessTwoTeammatesPlayedIt) {
  ASSERT_TRUE(pass().accepted);
  m_.cycles(2);
  ASSERT_TRUE(m_.touch(passer_, 0.5));  // ends pass mode
  m_.world.place_ball(Eigen::Vector3d(14.8, 0.0, 0.042), Eigen::Vector3d(3, 0, 0));
  m_.until([&] { return m_.mode() != PlayMode::kPlayOn; }, 20);
  EXPECT_EQ(m_.mode(), PlayMode::kGoalKickRight);
  EXPECT_EQ(m_.referee.state().score_left(), 0);
}

TEST_F(PassMode, ASecondTeammatesTouchOutsideTheCircleClearsTheTeamToScore) {
  ASSERT_TRUE(pass().accepted);
  m_.cycles(2);
  ASSERT_TRUE(m_.touch(passer_, 0.5));
  m_.cycles(5);
  ASSERT_TRUE(m_.touch(mate_, 0.5)) << "4 m from where pass mode began";
  m_.cycle();
  m_.world.place_ball(Eigen::Vector3d(14.8, 0.0, 0.042), Eigen::Vector3d(3, 0, 0));
  m_.until([&] { return m_.mode() != PlayMode::kPlayOn; }, 20);
  EXPECT_EQ(m_.mode(), PlayMode::kGoalLeft);
  EXPECT_EQ(m_.referee.state().score_left(), 1);
}

}  // namespace
}  // namespace rc3d::sim::referee::test
