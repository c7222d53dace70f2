// Pure rules of simserver-lite's game layer: beam, say/hear, command line (the
// referee's and the init rules: tests/referee/). protocol.md sections.
#include <gtest/gtest.h>

#include "rc3d/sim/server/game_state.hpp"
#include "rc3d/sim/server/hear.hpp"
#include "rc3d/sim/server/options.hpp"

#include <cmath>
#include <numbers>

namespace rc3d::sim::server {
namespace {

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
  // Before a successful init the stock server beams too: no flip, rot 0 faces +y.
  auto teamless = beam_target(Team::kNone, PlayMode::kBeforeKickOff, {-5, 1, 0}, no_noise);
  ASSERT_TRUE(teamless.place) << teamless.error;
  EXPECT_EQ(teamless.place->p_world_m, Eigen::Vector3d(-5, 1, 0.4));
  EXPECT_NEAR(teamless.place->heading_rad, std::numbers::pi / 2, 1e-12);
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
  EXPECT_EQ(parsed.options->physics_threads, 1) << "the stock server steps in one thread";

  parsed = parse_command_line({"--agent-port", "0", "--monitor-port=41235", "--sync", "--noise",
                               "off", "--seed", "42", "--duration", "2.5", "--log", "gt.csv",
                               "--ground-truth-in-see", "--bind", "0.0.0.0", "--sync-timeout", "3",
                               "--decimals", "3", "--first-see", "2", "--sync-grace-wait", "30",
                               "--sync-start-agents=22", "--physics-threads", "2"});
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
  EXPECT_EQ(o.physics_threads, 2);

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
                                                                    {"--sync-start-agents", "x"},
                                                                    {"--physics-threads", "0"},
                                                                    {"--physics-threads", "17"}}) {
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
