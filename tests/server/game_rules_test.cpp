// Pure rules of simserver-lite's game layer: init/team/quota rules, default
// places, beam, say/hear, command line (the referee's rules: tests/referee/).
// protocol.md sections.
#include <gtest/gtest.h>

#include "rc3d/sim/server/game_state.hpp"
#include "rc3d/sim/server/hear.hpp"
#include "rc3d/sim/server/options.hpp"

#include <cmath>
#include <numbers>

namespace rc3d::sim::server {
namespace {

using nao::RobotType;

TEST(TeamRegistry, FirstTeamLeftSecondRightThirdRejected) {
  TeamRegistry teams;
  EXPECT_EQ(teams.try_init(1, "A", RobotType::kType0).team, Team::kLeft);
  EXPECT_EQ(teams.try_init(1, "B", RobotType::kType0).team, Team::kRight);
  EXPECT_EQ(teams.try_init(2, "A", RobotType::kType1).team, Team::kLeft);
  const auto third = teams.try_init(1, "C", RobotType::kType0);
  EXPECT_EQ(third.team, Team::kNone);
  EXPECT_NE(third.error.find("third team"), std::string::npos) << third.error;
  EXPECT_EQ(third.place.p_world_m, Eigen::Vector3d(0, 0, 10));
  EXPECT_EQ(teams.name(Team::kLeft), "A");
  EXPECT_EQ(teams.name(Team::kRight), "B");
}

TEST(TeamRegistry, UnumZeroPicksSmallestFreeAndDuplicatesAreRejected) {
  TeamRegistry teams;
  ASSERT_EQ(teams.try_init(2, "A", RobotType::kType0).unum, 2);
  EXPECT_EQ(teams.try_init(0, "A", RobotType::kType1).unum, 1);
  EXPECT_EQ(teams.try_init(0, "A", RobotType::kType2).unum, 3);
  const auto dup = teams.try_init(2, "A", RobotType::kType0);
  EXPECT_EQ(dup.team, Team::kNone);
  EXPECT_NE(dup.error.find("taken"), std::string::npos) << dup.error;
  teams.release(Team::kLeft, 2);
  EXPECT_EQ(teams.try_init(0, "A", RobotType::kType0).unum, 2);
  EXPECT_EQ(teams.try_init(12, "A", RobotType::kType0).team, Team::kNone);
  EXPECT_EQ(teams.try_init(-1, "A", RobotType::kType0).team, Team::kNone);
}

TEST(TeamRegistry, ElevenPlayersFillATeam) {
  TeamRegistry teams;
  // 4+4+3 over three types satisfies every quota rule.
  const RobotType types[11] = {RobotType::kType0, RobotType::kType0, RobotType::kType0,
                               RobotType::kType0, RobotType::kType1, RobotType::kType1,
                               RobotType::kType1, RobotType::kType1, RobotType::kType2,
                               RobotType::kType2, RobotType::kType2};
  for (int i = 0; i < 11; ++i) {
    const auto r = teams.try_init(0, "A", types[i]);
    ASSERT_EQ(r.team, Team::kLeft) << i << ": " << r.error;
    EXPECT_EQ(r.unum, i + 1);
  }
  const auto twelfth = teams.try_init(0, "A", RobotType::kType3);
  EXPECT_EQ(twelfth.team, Team::kNone);
  EXPECT_NE(twelfth.error.find("11 players"), std::string::npos) << twelfth.error;
}

TEST(TeamRegistry, TypeQuotaAtMostSevenOfOneType) {
  TeamRegistry teams;
  for (int i = 0; i < 7; ++i)
    ASSERT_EQ(teams.try_init(0, "A", RobotType::kType0).team, Team::kLeft);
  const auto eighth = teams.try_init(0, "A", RobotType::kType0);
  EXPECT_EQ(eighth.team, Team::kNone);
  EXPECT_NE(eighth.error.find("more than 7"), std::string::npos) << eighth.error;
  EXPECT_EQ(teams.try_init(0, "A", RobotType::kType1).team, Team::kLeft);
}

TEST(TeamRegistry, TypeQuotaAtMostNineInTheTwoMostUsedTypes) {
  TeamRegistry teams;
  for (int i = 0; i < 5; ++i)
    ASSERT_EQ(teams.try_init(0, "A", RobotType::kType0).team, Team::kLeft);
  for (int i = 0; i < 4; ++i)
    ASSERT_EQ(teams.try_init(0, "A", RobotType::kType1).team, Team::kLeft);
  const auto tenth = teams.try_init(0, "A", RobotType::kType1);
  EXPECT_EQ(tenth.team, Team::kNone);
  EXPECT_NE(tenth.error.find("two most used"), std::string::npos) << tenth.error;
  EXPECT_EQ(teams.try_init(0, "A", RobotType::kType2).team, Team::kLeft);
}

TEST(TeamRegistry, NineInTwoTypesForceTheThirdType) {
  // With 11 slots and the 7/9 limits, the "at least 3 types" rule never decides
  // alone (2 types hold at most 9 players, leaving 2 slots for 1 missing type); at
  // 9 players in 2 types only a new type is accepted, by both rules.
  TeamRegistry teams;
  for (int i = 0; i < 5; ++i)
    ASSERT_EQ(teams.try_init(0, "A", RobotType::kType0).team, Team::kLeft);
  for (int i = 0; i < 4; ++i)
    ASSERT_EQ(teams.try_init(0, "A", RobotType::kType1).team, Team::kLeft);
  EXPECT_TRUE(teams.type_quota_violation(Team::kLeft, RobotType::kType0).has_value());
  EXPECT_TRUE(teams.type_quota_violation(Team::kLeft, RobotType::kType1).has_value());
  for (auto t : {RobotType::kType2, RobotType::kType3, RobotType::kType4}) {
    EXPECT_FALSE(teams.type_quota_violation(Team::kLeft, t).has_value());
  }
  ASSERT_EQ(teams.try_init(0, "A", RobotType::kType3).team, Team::kLeft);
  // 10 players in 3 types, 1 slot: a used type is fine again (not 0/1: sum rule).
  EXPECT_FALSE(teams.type_quota_violation(Team::kLeft, RobotType::kType3).has_value());
  EXPECT_EQ(teams.try_init(0, "A", RobotType::kType3).unum, 11);
  // A small team may repeat a type.
  TeamRegistry small;
  ASSERT_EQ(small.try_init(0, "S", RobotType::kType0).team, Team::kLeft);
  EXPECT_FALSE(small.type_quota_violation(Team::kLeft, RobotType::kType0).has_value());
}

TEST(TeamRegistry, DefaultPlacesWalkDownTheTouchLineAndMirrorForTheRightTeam) {
  TeamRegistry teams;
  const auto a1 = teams.try_init(1, "A", RobotType::kType0);
  const auto a2 = teams.try_init(2, "A", RobotType::kType1);
  const auto b1 = teams.try_init(1, "B", RobotType::kType0);
  EXPECT_NEAR(a1.place.p_world_m.x(), -14.2, 1e-9);
  EXPECT_NEAR(a1.place.p_world_m.y(), 9.2, 1e-9);
  EXPECT_NEAR(a1.place.p_world_m.z(), 0.4, 1e-9);
  EXPECT_NEAR(a2.place.p_world_m.y(), 8.0, 1e-9);
  EXPECT_NEAR(a1.place.heading_rad, 0.0, 1e-9);
  EXPECT_NEAR(b1.place.p_world_m.x(), 14.2, 1e-9);
  EXPECT_NEAR(b1.place.p_world_m.y(), 9.2, 1e-9);
  EXPECT_NEAR(std::abs(b1.place.heading_rad), std::numbers::pi, 1e-9);
}

TEST(TeamRegistry, DefaultPlacesWrapBelowMinusTenMetres) {
  TeamRegistry teams;
  // y = 9.2 - 1.2 k stays >= -10 for k <= 16: the 17th place wraps.
  // A team holds 11, so release numbers to keep initialising.
  double last_x = 0;
  double last_y = 0;
  for (int k = 0; k < 17; ++k) {
    const auto r = teams.try_init(1, "A", RobotType::kType0);
    ASSERT_EQ(r.team, Team::kLeft) << r.error;
    last_x = r.place.p_world_m.x();
    last_y = r.place.p_world_m.y();
    if (k == 15) {
      EXPECT_NEAR(last_y, 9.2 - 1.2 * 15, 1e-9);
    }
    teams.release(Team::kLeft, 1);
  }
  EXPECT_NEAR(last_y, 9.2, 1e-9);
  EXPECT_NEAR(last_x, -14.2 + 0.8, 1e-9);
}

TEST(Beam, RulesFrameClampAndNoise) {
  const std::array<double, 3> no_noise{0, 0, 0};
  auto left = beam_target(Team::kLeft, PlayMode::kBeforeKickOff, {-5, 2, 90}, no_noise);
  ASSERT_TRUE(left.place) << left.error;
  EXPECT_EQ(left.place->p_world_m, Eigen::Vector3d(-5, 2, 0.4));
  EXPECT_NEAR(left.place->heading_rad, std::numbers::pi / 2, 1e-12);

  auto right = beam_target(Team::kRight, PlayMode::kGoalLeft, {-5, 2, 0}, no_noise);
  ASSERT_TRUE(right.place) << right.error;
  EXPECT_EQ(right.place->p_world_m, Eigen::Vector3d(5, -2, 0.4));
  EXPECT_NEAR(std::abs(right.place->heading_rad), std::numbers::pi, 1e-12);

  auto clamped = beam_target(Team::kLeft, PlayMode::kGoalRight, {3, -12, 0}, no_noise);
  ASSERT_TRUE(clamped.place);
  EXPECT_EQ(clamped.place->p_world_m, Eigen::Vector3d(0, -10, 0.4));
  clamped = beam_target(Team::kLeft, PlayMode::kBeforeKickOff, {-20, 12, 0}, no_noise);
  EXPECT_EQ(clamped.place->p_world_m, Eigen::Vector3d(-15, 10, 0.4));

  // Noise: +-0.05 m, +-10 deg, before clamping.
  auto noisy = beam_target(Team::kLeft, PlayMode::kBeforeKickOff, {-5, 2, 0}, {1, -1, 1});
  ASSERT_TRUE(noisy.place);
  EXPECT_NEAR(noisy.place->p_world_m.x(), -4.95, 1e-12);
  EXPECT_NEAR(noisy.place->p_world_m.y(), 1.95, 1e-12);
  EXPECT_NEAR(noisy.place->heading_rad, 10.0 * std::numbers::pi / 180, 1e-12);
  noisy = beam_target(Team::kLeft, PlayMode::kBeforeKickOff, {0, 0, 0}, {1, 0, 0});
  EXPECT_NEAR(noisy.place->p_world_m.x(), 0.0, 1e-12);  // clamped after the noise

  EXPECT_FALSE(beam_target(Team::kLeft, PlayMode::kPlayOn, {-5, 0, 0}, no_noise).place);
  EXPECT_FALSE(beam_target(Team::kLeft, PlayMode::kKickOffLeft, {-5, 0, 0}, no_noise).place);
  EXPECT_FALSE(beam_target(Team::kNone, PlayMode::kBeforeKickOff, {-5, 0, 0}, no_noise).place);
  EXPECT_FALSE(
      beam_target(Team::kLeft, PlayMode::kBeforeKickOff, {std::nan(""), 0, 0}, no_noise).place);
  EXPECT_FALSE(
      beam_target(Team::kLeft, PlayMode::kBeforeKickOff, {-1, INFINITY, 0}, no_noise).place);
}

TEST(Hear, BudgetOneMessagePerTwoCyclesPerKind) {
  HearBudget budget;
  EXPECT_TRUE(budget.try_accept(true));
  EXPECT_FALSE(budget.try_accept(true));  // same cycle: first wins
  EXPECT_TRUE(budget.try_accept(false));  // opponents have their own budget
  budget.tick();
  EXPECT_FALSE(budget.try_accept(true));  // one cycle later: not yet
  budget.tick();
  EXPECT_TRUE(budget.try_accept(true));  // two cycles later
}

TEST(Hear, DirectionInTheListenersTeamFrame) {
  const Eigen::Vector3d listener(0, 0, 0.4);
  const Eigen::Vector3d speaker(0, 1, 0.4);  // world +y of the listener
  EXPECT_NEAR(hear_direction_rad(Team::kLeft, speaker, listener), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(hear_direction_rad(Team::kRight, speaker, listener), -std::numbers::pi / 2, 1e-12);
  EXPECT_TRUE(in_hear_range(Eigen::Vector3d(49.9, 0, 0), Eigen::Vector3d::Zero()));
  EXPECT_FALSE(in_hear_range(Eigen::Vector3d(50.1, 0, 0), Eigen::Vector3d::Zero()));
}

TEST(Options, DefaultsFlagsAndErrors) {
  auto parsed = parse_command_line({});
  ASSERT_TRUE(parsed.options);
  EXPECT_EQ(parsed.options->agent_port, 3100);
  EXPECT_EQ(parsed.options->monitor_port, 3200);
  EXPECT_EQ(parsed.options->bind_address, "127.0.0.1");
  EXPECT_FALSE(parsed.options->sync_mode);
  EXPECT_TRUE(parsed.options->noise);
  EXPECT_EQ(parsed.options->percept_decimals, 2) << "the release server prints 2 decimals";
  EXPECT_EQ(parsed.options->first_see_message, 1) << "the stock server's first See";
  EXPECT_DOUBLE_EQ(parsed.options->sync_grace_wait_s, 0.1);
  EXPECT_EQ(parsed.options->sync_start_agents, 0u) << "no start hold unless asked";

  parsed = parse_command_line({"--agent-port", "0", "--monitor-port=41235", "--sync", "--noise",
                               "off", "--seed", "42", "--duration", "2.5", "--log", "gt.csv",
                               "--ground-truth-in-see", "--bind", "0.0.0.0", "--sync-timeout", "3",
                               "--decimals", "3", "--first-see", "2", "--sync-grace-wait", "30",
                               "--sync-start-agents=22"});
  ASSERT_TRUE(parsed.options) << parsed.error;
  const auto& o = *parsed.options;
  EXPECT_EQ(o.agent_port, 0);
  EXPECT_EQ(o.monitor_port, 41235);
  EXPECT_TRUE(o.sync_mode);
  EXPECT_FALSE(o.noise);
  EXPECT_EQ(o.seed, 42u);
  ASSERT_TRUE(o.duration_s);
  EXPECT_DOUBLE_EQ(*o.duration_s, 2.5);
  EXPECT_EQ(o.log_path, "gt.csv");
  EXPECT_TRUE(o.ground_truth_in_see);
  EXPECT_EQ(o.bind_address, "0.0.0.0");
  EXPECT_DOUBLE_EQ(o.sync_timeout_s, 3.0);
  EXPECT_EQ(o.percept_decimals, 3);
  EXPECT_EQ(o.first_see_message, 2);
  EXPECT_DOUBLE_EQ(o.sync_grace_wait_s, 30.0);
  EXPECT_EQ(o.sync_start_agents, 22u);

  EXPECT_TRUE(parse_command_line({"--help"}).options->help);
  for (const auto& bad : std::vector<std::vector<std::string_view>>{{"--agent-port", "70000"},
                                                                    {"--agent-port"},
                                                                    {"--noise", "maybe"},
                                                                    {"--duration", "-1"},
                                                                    {"--duration", "0"},
                                                                    {"--seed", "x"},
                                                                    {"--frobnicate"},
                                                                    {"--sync=1"},
                                                                    {"--decimals", "4"},
                                                                    {"--decimals", "1"},
                                                                    {"--first-see", "0"},
                                                                    {"--sync-grace-wait", "-1"},
                                                                    {"--sync-start-agents", "23"},
                                                                    {"--sync-start-agents", "x"}}) {
    const auto r = parse_command_line(bad);
    EXPECT_FALSE(r.options) << bad[0];
    EXPECT_FALSE(r.error.empty());
  }
  EXPECT_EQ(parse_command_line({"--frobnicate", "1"}).error,
            "unknown option '--frobnicate' (see --help)")
      << "the flag is named, not its value";
  EXPECT_EQ(ports_line(41234, 41235), "simserver-lite: agent port 41234 monitor port 41235");
}

}  // namespace
}  // namespace rc3d::sim::server
