// The referee through simserver-lite's Simulation (no sockets): the init rules with
// their refusals, a beam before the init, and (pass) from an agent's message.
#include <gtest/gtest.h>

#include "rc3d/parser/server.hpp"
#include "rc3d/sim/server/simulation.hpp"

#include <string>
#include <vector>

namespace rc3d::sim::server {
namespace {

parser::command::Scene nao(nao::RobotType type = nao::RobotType::kType0) {
  return parser::command::Scene{"rsg/agent/nao/nao_hetero.rsg", type};
}

/// A Simulation whose players are added one by one; every complaint is kept.
class SimulationReferee : public ::testing::Test {
 protected:
  static ServerOptions options() {
    ServerOptions o;
    o.noise = false;
    return o;
  }
  Player& connect(nao::RobotType type = nao::RobotType::kType0) {
    players_.push_back(std::make_unique<Player>());
    list_.push_back(players_.back().get());
    players_.back()->pending.push_back(nao(type));
    cycle();
    return *players_.back();
  }
  void cycle() {
    for (Player* p : list_) sim_.execute_commands(*p, complain_);
    const auto report = sim_.physics_and_referee(list_);
    log_.insert(log_.end(), report.log.begin(), report.log.end());
    for (Player* p : list_) percepts_.push_back(sim_.make_percept(*p));
  }
  void init(Player& p, int unum, std::string team) {
    p.pending.push_back(parser::command::Init{unum, std::move(team)});
    cycle();
  }
  /// An agent message, parsed as the server parses it, executed in the next cycle.
  void send(Player& p, std::string_view message) {
    parser::EffectorMessage parsed;
    parser::parse_effector_message(message, parsed);
    ASSERT_TRUE(parsed.errors.empty()) << message;
    for (auto& command : parsed.commands) p.pending.push_back(std::move(command));
    cycle();
  }
  bool complained(const std::string& a, const std::string& b) const {
    for (const auto& c : complaints_)
      if (c.find(a) != std::string::npos && c.find(b) != std::string::npos) return true;
    return false;
  }
  Eigen::Vector3d torso(const Player& p) const {
    return sim_.world.ground_truth(*p.robot).torso.p_world_m;
  }

  Simulation sim_{options()};
  std::vector<std::unique_ptr<Player>> players_;
  std::vector<Player*> list_;
  std::vector<std::string> complaints_;
  std::vector<std::string> log_;
  std::vector<std::string> percepts_;
  Complaint complain_ = [this](std::string_view reason) { complaints_.emplace_back(reason); };
};

TEST_F(SimulationReferee, AThirdTeamIsRefusedWithALogLineAndTheRobotKeepsRunning) {
  Player& a = connect();
  Player& b = connect();
  Player& c = connect();
  init(a, 1, "A");
  init(b, 1, "B");
  init(c, 1, "C");
  EXPECT_TRUE(complained("init refused", "third team name 'C'"));
  EXPECT_TRUE(complained("init refused", "keeps running"));
  EXPECT_EQ(c.team, Team::kNone);
  EXPECT_GT(torso(c).z(), 5.0) << "the stock server's place for a robot without a team";
  percepts_.clear();
  for (int k = 0; k < 3; ++k) cycle();
  EXPECT_FALSE(percepts_.back().empty()) << "it still gets its percepts";
}

TEST_F(SimulationReferee, ATooLongTeamNameAndAnEighthRobotOfOneTypeAreRefused) {
  Player& x = connect();
  init(x, 1, std::string(100, 'n'));
  EXPECT_TRUE(complained("init refused", "100 characters"));
  std::vector<Player*> team;
  for (int k = 0; k < 8; ++k) team.push_back(&connect());
  for (Player* p : team) init(*p, 0, "Seven");
  EXPECT_TRUE(complained("init refused", "already 7 robots of type 0"));
  EXPECT_EQ(team.back()->team, Team::kNone);
  EXPECT_TRUE(sim_.teams.occupied(Team::kLeft, 8)) << "the stock leaves the number taken";
}

TEST_F(SimulationReferee, ASecondInitTakesARegisteredRobotToItsTeamsNextPlace) {
  Player& a = connect();
  init(a, 3, "A");
  ASSERT_EQ(a.team, Team::kLeft);
  EXPECT_NEAR(torso(a).y(), 9.2, 0.05);
  init(a, 3, "A");  // its own number: taken
  EXPECT_TRUE(complained("init refused", "is taken"));
  EXPECT_EQ(a.team, Team::kLeft) << "the team is kept";
  EXPECT_EQ(a.unum, 3);
  EXPECT_NEAR(torso(a).y(), 8.0, 0.05) << "moved to the next place all the same";
}

TEST_F(SimulationReferee, ARobotWithoutATeamMayBeam) {
  Player& a = connect();
  for (int k = 0; k < 3; ++k) cycle();
  send(a, "(beam -4 2 0)");
  EXPECT_NEAR(torso(a).x(), -4.0, 0.01) << "no flip, as in the stock server";
  EXPECT_NEAR(torso(a).y(), 2.0, 0.01);
}

TEST_F(SimulationReferee, PassFromAnAgentStartsPassModeBeforeTheStep) {
  Player& a = connect();
  init(a, 6, "A");
  sim_.referee.set_play_mode(PlayMode::kPlayOn);
  sim_.world.place_robot(*a.robot, -3.0, 0.0, 0.4, 0.0);
  for (int k = 0; k < 40; ++k) cycle();
  sim_.world.place_ball(Eigen::Vector3d(-2.7, 0.0, 0.042));
  for (int k = 0; k < 3; ++k) cycle();
  send(a, "(pass)");
  EXPECT_EQ(sim_.game().play_mode(), PlayMode::kPassLeft);
  for (const auto& c : complaints_) EXPECT_EQ(c.find("pass"), std::string::npos) << c;
}

}  // namespace
}  // namespace rc3d::sim::server
