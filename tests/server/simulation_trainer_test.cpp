// Simulation::execute_trainer without sockets: the trainer commands act on the world
// and the referee, name players by team and unum (or the selection), complain about
// players that do not exist, and hand the transport its part (killsim, full state,
// ground-truth stream, the killed player).
#include <gtest/gtest.h>

#include "rc3d/parser/server.hpp"
#include "rc3d/sim/server/simulation.hpp"
#include "rc3d/sim/server/trainer.hpp"

#include <string>
#include <vector>

namespace rc3d::sim::server {
namespace {

/// A Simulation with two players, Left 1 and Right 1, standing after their init.
class TrainerInterpreter : public ::testing::Test {
 protected:
  void SetUp() override {
    for (Player* p : players_)
      p->pending.push_back(parser::command::Scene{"rsg/agent/nao/nao.rsg", nao::RobotType::kType0});
    cycle();
    left_.pending.push_back(parser::command::Init{1, "L"});
    right_.pending.push_back(parser::command::Init{1, "R"});
    for (int k = 0; k < 5; ++k) cycle();
    ASSERT_TRUE(left_.robot && right_.robot);
    ASSERT_EQ(left_.team, Team::kLeft);
    ASSERT_EQ(right_.team, Team::kRight);
  }

  /// One cycle without the transport: commands, physics, percepts.
  void cycle() {
    for (Player* p : players_) sim_.execute_commands(*p, complain_);
    sim_.deliver_says(players_);
    sim_.physics_and_referee(players_);
    for (Player* p : players_) (void)sim_.make_percept(*p);
  }

  TrainerOutcome trainer(const std::string& message) {
    const auto parsed = parse_trainer_message(message);
    EXPECT_TRUE(parsed.errors.empty()) << message;
    EXPECT_EQ(parsed.commands.size(), 1u) << message;
    return sim_.execute_trainer(parsed.commands.at(0), players_, complain_);
  }

  Eigen::Vector3d torso(const Player& p) const {
    return sim_.world.ground_truth(*p.robot).torso.p_world_m;
  }

  static ServerOptions options() {
    ServerOptions o;
    o.noise = false;
    return o;
  }

  Simulation sim_{options()};
  Player left_;
  Player right_;
  std::vector<Player*> players_{&left_, &right_};
  std::vector<std::string> complaints_;
  Complaint complain_ = [this](std::string_view reason) { complaints_.emplace_back(reason); };
};

TEST_F(TrainerInterpreter, KickOffAndPlayModeDriveTheReferee) {
  EXPECT_EQ(sim_.game().play_mode(), PlayMode::kBeforeKickOff);
  trainer("(kickOff Right)");
  EXPECT_EQ(sim_.game().play_mode(), PlayMode::kKickOffRight);
  trainer("(playMode PlayOn)");
  EXPECT_EQ(sim_.game().play_mode(), PlayMode::kPlayOn);
  trainer("(time 42.5)");
  EXPECT_DOUBLE_EQ(sim_.game().game_time_s(), 42.5);
  trainer("(score (left 2) (right 3))");
  EXPECT_EQ(sim_.game().score_left(), 2);
  EXPECT_EQ(sim_.game().score_right(), 3);
  EXPECT_TRUE(complaints_.empty());
}

TEST_F(TrainerInterpreter, AgentMoveAndBallPlaceWhatTheyName) {
  trainer("(agent (unum 1) (team Right) (move 3 -2 0.4 -90))");
  EXPECT_NEAR(torso(right_).x(), 3.0, 1e-6);
  EXPECT_NEAR(torso(right_).y(), -2.0, 1e-6);
  EXPECT_LT(torso(left_).x(), -10.0) << "the other robot stays";
  trainer("(ball (pos 1 2 0.042))");
  EXPECT_NEAR(sim_.world.ball().p_world_m.x(), 1.0, 1e-9);
  EXPECT_NEAR(sim_.world.ball().p_world_m.y(), 2.0, 1e-9);
  trainer("(agent (unum 2) (team Left) (move 0 0 0.4 0))");
  ASSERT_EQ(complaints_.size(), 1u);
  EXPECT_EQ(complaints_[0], "agent: no such player");
}

TEST_F(TrainerInterpreter, AgentMoveAndPosLeaveASleepingRobotAsleep) {
  // SoccerBase::MoveAndRotateAgent and MoveAgent set positions and velocities only:
  // a robot ODE put to sleep (standing still, no motor command) floats where the
  // trainer put it, 10 cm up, until something wakes it.
  for (int k = 0; k < 60; ++k) cycle();
  trainer("(agent (unum 1) (team Right) (move 3 -2 0.5 -90))");
  trainer("(agent (unum 1) (team Left) (pos -3 2 0.5))");
  for (int k = 0; k < 20; ++k) cycle();
  EXPECT_NEAR(torso(right_).z(), 0.5, 1e-6) << "asleep after the move";
  EXPECT_NEAR(torso(left_).z(), 0.5, 1e-6) << "asleep after the pos";
  // A push wakes it: it falls.
  trainer("(rc3dPush (team Right) (unum 1) (impulse 0 0 -0.1))");
  for (int k = 0; k < 20; ++k) cycle();
  EXPECT_LT(torso(right_).z(), 0.45);
  EXPECT_TRUE(complaints_.empty());
}

TEST_F(TrainerInterpreter, ARobotPlacedOutsideTheFieldIsALogLineAndDoneAsAsked) {
  trainer("(agent (unum 1) (team Right) (move 16 -2 0.4 -90))");
  ASSERT_EQ(complaints_.size(), 1u);
  EXPECT_NE(complaints_[0].find("robot placed outside the field at (16.0"), std::string::npos)
      << complaints_[0];
  EXPECT_NEAR(torso(right_).x(), 16.0, 1e-6) << "the server goes on and does it";
  trainer("(agent (unum 1) (team Left) (pos 0 10.5 0.4))");
  ASSERT_EQ(complaints_.size(), 2u);
  EXPECT_NEAR(torso(left_).y(), 10.5, 1e-6);
  trainer("(agent (unum 1) (team Left) (pos 15 10 0.4))");
  EXPECT_EQ(complaints_.size(), 2u) << "on the lines is on the field";
}

TEST_F(TrainerInterpreter, PushMovesTheNamedRobotOnly) {
  const auto left0 = torso(left_);
  const auto right0 = torso(right_);
  // The typed command rc3d-episode hands over and the parsed one are the same.
  trainer::Push push;
  push.player.team = Team::kLeft;
  push.player.unum = 1;
  push.impulse_world_ns = Eigen::Vector3d(0, 6, 0);
  sim_.execute_trainer(push, players_, complain_);
  for (int k = 0; k < 10; ++k) cycle();
  EXPECT_GT(torso(left_).y() - left0.y(), 0.05) << "pushed along +y";
  EXPECT_LT((torso(right_) - right0).norm(), 0.01) << "the other robot did not move";
  trainer("(rc3dPush (team Left) (unum 7) (impulse 0 -6 0))");
  ASSERT_EQ(complaints_.size(), 1u);
  EXPECT_EQ(complaints_[0], "rc3dPush: no such player");
}

TEST_F(TrainerInterpreter, KillBySelectionRemovesTheRobotAndTellsTheTransport) {
  EXPECT_EQ(trainer("(kill)").killed, nullptr) << "nothing selected yet";
  ASSERT_EQ(complaints_.size(), 1u);
  EXPECT_EQ(complaints_[0], "kill: no such player");
  trainer("(select)");  // the first in (team, unum) order: Left 1; then Right 1
  trainer("(select)");
  const auto outcome = trainer("(kill)");
  EXPECT_EQ(outcome.killed, &right_);
  EXPECT_TRUE(right_.killed);
  EXPECT_FALSE(right_.robot);
  EXPECT_EQ(right_.team, Team::kNone);
  EXPECT_EQ(sim_.world.robots().size(), 1u);
  EXPECT_FALSE(sim_.teams.occupied(Team::kRight, 1)) << "its number is free again";
}

TEST_F(TrainerInterpreter, TransportRequestsAreReturnedNotActedOn) {
  EXPECT_TRUE(trainer("(killsim)").kill_simulation);
  EXPECT_TRUE(trainer("(reqfullstate)").full_state_requested);
  EXPECT_EQ(trainer("(rc3dGroundTruth once)").ground_truth,
            trainer::GroundTruthStream::Mode::kOnce);
  const auto none = trainer("(getAck)");
  EXPECT_FALSE(none.kill_simulation || none.full_state_requested || none.ground_truth ||
               none.killed);
  EXPECT_EQ(sim_.world.robots().size(), 2u);
}

}  // namespace
}  // namespace rc3d::sim::server
