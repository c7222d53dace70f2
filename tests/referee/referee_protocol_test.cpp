// The referee on the wire (real sockets, sync mode): score, play mode and half reach
// the agent's GS and the monitor stream in the same cycle, and the monitor carries the
// foul and pass-mode predicates of the stock server (docs/referee.md §6).
#include <gtest/gtest.h>

#include "../server/protocol_test_support.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <regex>
#include <string>

namespace rc3d::sim::server::test {
namespace {

/// `(name value)` of the first list of a monitor message, if present.
std::optional<std::string> predicate(const std::string& message, const std::string& name) {
  const std::regex re("\\(" + name + " ([^()]*)\\)");
  std::smatch m;
  const std::string head = message.substr(0, message.find("(RSG"));
  const std::string list = head.substr(0, head.find("(RDS"));
  if (!std::regex_search(list, m, re)) return std::nullopt;
  return m[1].str();
}

/// A one-agent game on the left team with a monitor, in sync mode.
class RefereeOnTheWire : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(server_.ok());
    ASSERT_FALSE(monitor_.next().empty());  // the full state on connect
    ASSERT_TRUE(agent_.start());
    run_cycles(agent_, 4, "(init (unum 2)(teamname Wire))");
  }
  /// One cycle: the next percept (parsed); monitor messages are read by `monitor()`.
  parser::Perception cycle(std::string_view reply = "") {
    const auto p = parse(agent_.next());
    agent_.reply(reply);
    return p;
  }
  /// Every monitor message so far.
  const std::vector<std::string>& monitor() {
    monitor_.drain();
    return monitor_.received;
  }
  /// Cycles until the GS shows `mode` (at most `max`); that percept.
  std::optional<parser::Perception> until_gs(parser::PlayMode mode, int max) {
    for (int k = 0; k < max; ++k) {
      auto p = cycle();
      if (p.game_state && p.game_state->play_mode == mode) return p;
    }
    return std::nullopt;
  }
  /// The first monitor message with `(play_mode idx)`.
  std::optional<std::string> monitor_with_mode(int idx) {
    for (const auto& m : monitor())
      if (predicate(m, "play_mode") == std::to_string(idx)) return m;
    return std::nullopt;
  }

  ServerThread server_{sync_options()};
  Monitor monitor_{server_.monitor_port()};
  Agent agent_{server_.agent_port()};
};

TEST_F(RefereeOnTheWire, ATrainersModeChangeIsOnTheMonitorAtTheEndOfTheNextCycle) {
  // The stock monitor node reads the trainer in one cycle and writes at the end of the
  // next: the message shows the game time of the GS one cycle after the change.
  ASSERT_TRUE(send_trainer(server_, monitor_, "(playMode PlayOn)"));
  const auto play_on = until_gs(parser::PlayMode::kPlayOn, 10);
  ASSERT_TRUE(play_on);
  for (int k = 0; k < 3; ++k) cycle();
  const auto m = monitor_with_mode(3);
  ASSERT_TRUE(m) << "no (play_mode 3) on the monitor";
  EXPECT_NEAR(std::stod(*predicate(*m, "time")), play_on->game_state->game_time_s + 0.02, 1e-4);
}

TEST_F(RefereeOnTheWire, AGoalShowsItsScoreWithItsPlayModeInGSAndOnTheMonitor) {
  ASSERT_TRUE(send_trainer(server_, monitor_, "(playMode PlayOn)"));
  ASSERT_TRUE(until_gs(parser::PlayMode::kPlayOn, 10));
  ASSERT_TRUE(send_trainer(server_, monitor_, "(ball (pos 14.8 0 0.042) (vel 3 0 0))"));
  const auto goal = until_gs(parser::PlayMode::kGoalLeft, 20);
  ASSERT_TRUE(goal) << "no Goal_Left in GS";
  EXPECT_EQ(goal->game_state->score_left, 1) << "the score changes with the play mode";
  EXPECT_EQ(goal->game_state->score_right, 0);
  for (int k = 0; k < 3; ++k) cycle();
  const auto m = monitor_with_mode(13);
  ASSERT_TRUE(m) << "no (play_mode 13) on the monitor";
  EXPECT_EQ(predicate(*m, "score_left"), "1") << "in the same message";
  // The monitor message of the goal's cycle (or of the next cycle, a monitor cycle)
  // shows the GS's game time or 0.02 s more.
  const double t_monitor = std::stod(*predicate(*m, "time"));
  EXPECT_GE(t_monitor, goal->game_state->game_time_s - 1e-3);
  EXPECT_LE(t_monitor, goal->game_state->game_time_s + 0.021);
  // Three seconds later the conceding team kicks off.
  const auto kick_off = until_gs(parser::PlayMode::kKickOffRight, 200);
  ASSERT_TRUE(kick_off);
  EXPECT_NEAR(kick_off->game_state->game_time_s - goal->game_state->game_time_s, 3.0, 0.03);
}

TEST_F(RefereeOnTheWire, HalfTimeIsHalfTwoAndBeforeKickOffInTheSameMessage) {
  ASSERT_TRUE(send_trainer(server_, monitor_, "(playMode PlayOn)"));
  ASSERT_TRUE(until_gs(parser::PlayMode::kPlayOn, 10));
  ASSERT_TRUE(send_trainer(server_, monitor_, "(time 299.9)"));
  const auto half_time = until_gs(parser::PlayMode::kBeforeKickOff, 30);
  ASSERT_TRUE(half_time);
  // The stock's float clock: 299.9f plus 0.02f until it is >= 300 (six steps, the
  // trainer's time is set before the cycle's own step), printed with two decimals.
  float t = 299.9f;
  while (!(t >= 300.0f)) t += 0.02f;
  EXPECT_NEAR(half_time->game_state->game_time_s, std::round(t * 100.0) / 100.0, 1e-6);
  for (int k = 0; k < 3; ++k) cycle();
  // The first message that says half 2 also says BeforeKickOff (the full state on
  // connect said BeforeKickOff with half 1).
  std::optional<std::string> m;
  for (const auto& msg : monitor())
    if (!m && predicate(msg, "half") == "2") m = msg;
  ASSERT_TRUE(m) << "no (half 2) on the monitor";
  EXPECT_EQ(predicate(*m, "play_mode"), "0");
}

TEST_F(RefereeOnTheWire, AFoulRecordIsAFoulPredicateOnce) {
  ASSERT_TRUE(send_trainer(server_, monitor_, "(playMode PlayOn)"));
  ASSERT_TRUE(until_gs(parser::PlayMode::kPlayOn, 10));
  ASSERT_TRUE(send_trainer(server_, monitor_, "(rc3dPush (team Left) (unum 2) (impulse 0 8 0))"));
  // On the ground for more than 15 s: 750 cycles and more.
  for (int k = 0; k < 850; ++k) cycle();
  std::vector<std::string> fouls;
  for (const auto& msg : monitor()) {
    const std::regex foul(R"(\(foul ([0-9 ]+)\))");
    for (auto it = std::sregex_iterator(msg.begin(), msg.end(), foul); it != std::sregex_iterator();
         ++it)
      fouls.push_back((*it)[1]);
  }
  ASSERT_GE(fouls.size(), 13u) << "held in the air: a record every update, 26 in all";
  EXPECT_EQ(fouls[0], "1 4 1 2") << "index 1, Incapable, left team, unum 2";
  EXPECT_EQ(fouls[1], "2 4 1 2") << "each record once, in order";
}

TEST_F(RefereeOnTheWire, PassModeAndThenItsScoringWaitOnTheMonitor) {
  ASSERT_TRUE(send_trainer(server_, monitor_, "(playMode PlayOn)"));
  ASSERT_TRUE(until_gs(parser::PlayMode::kPlayOn, 10));
  ASSERT_TRUE(send_trainer(server_, monitor_,
                           "(agent (unum 2) (team Left) (move -3 0 0.4 -90))(ball (pos -2.7 0 0.042))"));
  for (int k = 0; k < 30; ++k) cycle();
  cycle("(pass)");
  const auto pass = until_gs(parser::PlayMode::kPassLeft, 5);
  ASSERT_TRUE(pass) << "(pass) refused";
  ASSERT_TRUE(until_gs(parser::PlayMode::kPlayOn, 250)) << "pass mode lasts 4 s";
  for (int k = 0; k < 4; ++k) cycle();
  std::optional<double> wait;
  for (const auto& msg : monitor())
    if (auto w = predicate(msg, "pass_mode_score_wait_left")) wait = std::stod(*w);
  ASSERT_TRUE(wait) << "no (pass_mode_score_wait_left ..) after pass mode";
  EXPECT_GT(*wait, 9.8);
  EXPECT_LT(*wait, 10.0);
  EXPECT_TRUE(monitor_with_mode(19)) << "pass_left was on the monitor";
}

TEST(RefereeInit, AThirdTeamIsRefusedWithALogLineAndItsAgentKeepsGettingPercepts) {
  ServerThread server(sync_options_for(3));
  ASSERT_TRUE(server.ok());
  std::vector<std::unique_ptr<Agent>> agents;
  for (int i = 0; i < 3; ++i) {
    agents.push_back(std::make_unique<Agent>(server.agent_port()));
    ASSERT_TRUE(agents.back()->start());
  }
  const char* names[3] = {"One", "Two", "Three"};
  std::string last;
  for (int k = 1; k <= 10; ++k) {
    for (int i = 0; i < 3; ++i) {
      const std::string m = agents[static_cast<std::size_t>(i)]->next();
      ASSERT_FALSE(m.empty()) << "agent " << i << " message " << k;
      if (i == 2) last = m;
      agents[static_cast<std::size_t>(i)]->reply(
          k == 1 ? "(init (unum 1)(teamname " + std::string(names[i]) + "))" : "");
    }
  }
  EXPECT_TRUE(server.find_log({"init refused", "third team name 'Three'", "keeps running"}));
  const auto p = parse(last);
  ASSERT_TRUE(p.game_state);
  EXPECT_FALSE(p.game_state->unum) << "no identity: " << last.substr(0, 120);
}

}  // namespace
}  // namespace rc3d::sim::server::test
