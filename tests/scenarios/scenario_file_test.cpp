// The scenario file format: every bundled file validates, and bad files give
// file:line: reason with the line of the offending key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <variant>

#include "rc3d/scenario/scenario.hpp"

namespace rc3d::scenario {
namespace {

const Scenario& ok(const LoadResult& r) {
  if (const auto* e = std::get_if<ScenarioError>(&r)) ADD_FAILURE() << e->message();
  static const Scenario empty;
  return std::holds_alternative<Scenario>(r) ? std::get<Scenario>(r) : empty;
}

ScenarioError bad(const std::string& text) {
  const LoadResult r = parse_scenario(text, "bad.yaml");
  EXPECT_TRUE(std::holds_alternative<ScenarioError>(r)) << "accepted:\n" << text;
  return std::holds_alternative<ScenarioError>(r) ? std::get<ScenarioError>(r) : ScenarioError{};
}

constexpr const char* kGood = R"(description: test
robot_type: 2
start: {x_m: -3.5, y_m: 1.5, rot_deg: 90}
duration_s: 12
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, vx_mps: 0.4, vy_mps: -0.1, omega_dps: 45}
  - {t_s: 8, action: go_to_start}
measure:
  speed: {from_s: 2, to_s: 8}
  turn: {turns: 3, from_s: 1.5}
  return_to_start: {max_error_m: 0.3}
  min_distance_m: 1
  stand_at_end: true
)";

TEST(ScenarioFile, GoodFileGivesSiValues) {
  const LoadResult r = parse_scenario(kGood, "dir/good.yaml");
  const Scenario& s = ok(r);
  EXPECT_EQ(s.name, "good");
  EXPECT_EQ(s.robot_type, nao::RobotType::kType2);
  EXPECT_DOUBLE_EQ(s.start.x_m, -3.5);
  EXPECT_DOUBLE_EQ(s.start.y_m, 1.5);
  EXPECT_NEAR(s.start.rot_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s.duration_s, 12);
  ASSERT_EQ(s.timeline.size(), 3u);
  EXPECT_EQ(s.timeline[0].command, nao::WalkCommand{});
  EXPECT_DOUBLE_EQ(s.timeline[1].command.vx_mps, 0.4);
  EXPECT_DOUBLE_EQ(s.timeline[1].command.vy_mps, -0.1);
  EXPECT_NEAR(s.timeline[1].command.omega_radps, 45 * std::numbers::pi / 180, 1e-12);
  EXPECT_EQ(s.timeline[1].line, 7);
  EXPECT_EQ(s.timeline[2].action, Action::kGoToStart);
  ASSERT_TRUE(s.measure.speed_window_s);
  EXPECT_DOUBLE_EQ(s.measure.speed_window_s->first, 2);
  EXPECT_DOUBLE_EQ(s.measure.speed_window_s->second, 8);
  EXPECT_EQ(s.measure.turns, 3);
  EXPECT_DOUBLE_EQ(s.measure.turn_from_s, 1.5);
  EXPECT_EQ(s.measure.return_to_start_max_error_m, 0.3);
  EXPECT_EQ(s.measure.min_distance_m, 1.0);
  EXPECT_TRUE(s.measure.stand_at_end);
}

TEST(ScenarioFile, EntryAtFollowsTheTimeline) {
  const LoadResult r = parse_scenario(kGood, "good.yaml");
  const Scenario& s = ok(r);
  ASSERT_EQ(s.timeline.size(), 3u);
  EXPECT_EQ(entry_at(s, 0.5), &s.timeline[0]);
  EXPECT_EQ(entry_at(s, 1.0), &s.timeline[1]);
  EXPECT_EQ(entry_at(s, 7.99), &s.timeline[1]);
  EXPECT_EQ(entry_at(s, 100), &s.timeline[2]);
  Scenario late = s;
  late.timeline.erase(late.timeline.begin());
  EXPECT_EQ(entry_at(late, 0.5), nullptr);
}

TEST(ScenarioFile, JsonCarriesTheCommands) {
  const LoadResult r = parse_scenario(kGood, "good.yaml");
  const std::string json = to_json(ok(r));
  EXPECT_NE(json.find("\"vx_mps\": 0.4"), std::string::npos) << json;
  EXPECT_NE(json.find("\"omega_dps\": 45"), std::string::npos) << json;
  EXPECT_NE(json.find("\"go_to_start\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"turns\": 3"), std::string::npos) << json;
}

struct BadCase {
  const char* text;
  int line;
  const char* reason_part;
};

TEST(ScenarioFile, BadFilesGiveLineAndReason) {
  const BadCase cases[] = {
      {"duration_s: 10\ntimeline:\n  - {t_s: 0, vx_mps: 0.5}\n  - {t_s: 1, vx_mps: 5}\n", 4,
       "'vx_mps' = 5 is outside"},
      {"duration_s: 10\ntimeline:\n  - {t_s: 0, speed: 0.5}\n", 3, "unknown key 'speed'"},
      {"duration_s: 10\ntimeline:\n  - {t_s: 2}\n  - {t_s: 1}\n", 4, "must increase"},
      {"duration_s: 10\ntimeline:\n  - {t_s: 11}\n", 3, "'t_s' = 11 is outside"},
      {"duration_s: 10\ntimeline:\n  - {vx_mps: 0.1}\n", 3, "missing 't_s'"},
      {"duration_s: ten\ntimeline:\n  - {t_s: 0}\n", 1, "must be a number"},
      {"timeline:\n  - {t_s: 0}\n", 1, "missing 'duration_s'"},
      {"duration_s: 10\n", 1, "missing 'timeline'"},
      {"duration_s: 10\ntimeline: []\n", 2, "non-empty list"},
      {"duration_s: 10\nrobot_type: 5\ntimeline:\n  - {t_s: 0}\n", 2, "'robot_type' = 5"},
      {"duration_s: 10\nstart: {x_m: 3}\ntimeline:\n  - {t_s: 0}\n", 2, "'x_m' = 3 is outside"},
      {"duration_s: 10\ntimeline:\n  - {t_s: 0, action: dance}\n", 3, "unknown action 'dance'"},
      {"duration_s: 10\ntimeline:\n  - {t_s: 0, action: stop, vx_mps: 1}\n", 3, "takes no"},
      {"duration_s: 10\ntimeline:\n  - {t_s: 0}\nmeasure:\n  speed: {from_s: 5, to_s: 2}\n", 5,
       "to_s must be after"},
      {"duration_s: 10\ntimeline:\n  - {t_s: 0}\nmeasure:\n  turn: {turns: 2.5}\n", 5,
       "must be whole"},
      {"duration_s: 10\ntimeline:\n  - {t_s: 0, vx_mps: .nan}\n", 3, "finite"},
      {"duration_s: 10\ntimeline:\n  - {t_s: 0\n", 4, "YAML syntax"},
      {"", 1, "empty"},
      {"- 1\n- 2\n", 1, "must be a mapping"},
  };
  for (const auto& c : cases) {
    const ScenarioError e = bad(c.text);
    EXPECT_EQ(e.line, c.line) << e.message() << "\nfor:\n" << c.text;
    EXPECT_NE(e.reason.find(c.reason_part), std::string::npos) << e.message();
    EXPECT_EQ(e.message().rfind("bad.yaml:" + std::to_string(e.line) + ": ", 0), 0u) << e.message();
  }
}

TEST(ScenarioFile, MissingFileIsAnError) {
  const LoadResult r = load_scenario("/nonexistent/x.yaml");
  ASSERT_TRUE(std::holds_alternative<ScenarioError>(r));
  EXPECT_NE(std::get<ScenarioError>(r).message().find("/nonexistent/x.yaml"), std::string::npos);
  const LoadResult n = load_scenario("no-such-scenario-name");
  ASSERT_TRUE(std::holds_alternative<ScenarioError>(n));
  EXPECT_NE(std::get<ScenarioError>(n).reason.find("no such scenario"), std::string::npos);
}

TEST(ScenarioFile, EveryBundledFileValidates) {
  const std::filesystem::path dir = std::string(RC3D_SOURCE_DIR) + "/scenarios/files";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  for (const char* name : {"forward", "backward", "side-left", "side-right", "diagonal-45",
                           "turn-in-place", "paper-scenario-1", "curved", "table2-forward",
                           "table2-backward", "table2-side", "table2-diagonal", "table2-turn"}) {
    const std::filesystem::path path = dir / (std::string(name) + ".yaml");
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    const LoadResult r = load_scenario_file(path.string());
    const Scenario& s = ok(r);
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.timeline.empty()) << name;
  }
}

TEST(ScenarioFile, PaperScenarioOneIsThePapers) {
  const LoadResult r =
      load_scenario_file(std::string(RC3D_SOURCE_DIR) + "/scenarios/files/paper-scenario-1.yaml");
  const Scenario& s = ok(r);
  ASSERT_GE(s.timeline.size(), 5u);
  // forward 0.5 m/s 10 s, side 0.3 m/s 10 s, diagonal back (-0.5, -0.3) 10 s, back to start.
  EXPECT_DOUBLE_EQ(s.timeline[1].command.vx_mps, 0.5);
  EXPECT_DOUBLE_EQ(s.timeline[2].t_s - s.timeline[1].t_s, 10);
  EXPECT_DOUBLE_EQ(s.timeline[2].command.vy_mps, 0.3);
  EXPECT_DOUBLE_EQ(s.timeline[3].t_s - s.timeline[2].t_s, 10);
  EXPECT_DOUBLE_EQ(s.timeline[3].command.vx_mps, -0.5);
  EXPECT_DOUBLE_EQ(s.timeline[3].command.vy_mps, -0.3);
  EXPECT_DOUBLE_EQ(s.timeline[4].t_s - s.timeline[3].t_s, 10);
  EXPECT_EQ(s.timeline[4].action, Action::kGoToStart);
  EXPECT_EQ(s.measure.return_to_start_max_error_m, 0.3);
}

TEST(ScenarioFile, PushesAreKeptApartFromTheTimeline) {
  const LoadResult r = parse_scenario(R"(duration_s: 10
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, vx_mps: 0.3}
  - {t_s: 4, action: push, push: {dir_deg: 90, impulse_ns: 3.5}}
  - {t_s: 6, action: push, push: {dir_deg: -180, impulse_ns: 2, frame: world}}
)",
                                      "push.yaml");
  const Scenario& s = ok(r);
  ASSERT_EQ(s.timeline.size(), 2u);
  ASSERT_EQ(s.pushes.size(), 2u);
  // The agent keeps walking with the entry before the push.
  ASSERT_NE(entry_at(s, 5.0), nullptr);
  EXPECT_DOUBLE_EQ(entry_at(s, 5.0)->command.vx_mps, 0.3);
  EXPECT_DOUBLE_EQ(s.pushes[0].t_s, 4.0);
  EXPECT_NEAR(s.pushes[0].dir_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s.pushes[0].impulse_ns, 3.5);
  EXPECT_TRUE(s.pushes[0].robot_frame);
  EXPECT_EQ(s.pushes[0].line, 5);
  EXPECT_FALSE(s.pushes[1].robot_frame);
  const std::string json = to_json(s);
  EXPECT_NE(json.find("\"pushes\": [{\"t_s\": 4, \"dir_rad\": "), std::string::npos) << json;
  EXPECT_NE(json.find("\"impulse_ns\": 2, \"frame\": \"world\""), std::string::npos) << json;
  EXPECT_NE(to_json(ok(parse_scenario(kGood, "good.yaml"))).find("\"pushes\": []"),
            std::string::npos);
}

TEST(ScenarioFile, BadPushesGiveLineAndReason) {
  const std::string head = "duration_s: 10\ntimeline:\n  - {t_s: 0}\n";
  const BadCase cases[] = {
      {"  - {t_s: 1, action: push}\n", 4, "needs 'push:"},
      {"  - {t_s: 1, action: push, push: {impulse_ns: 2}}\n", 4, "missing 'dir_deg'"},
      {"  - {t_s: 1, action: push, push: {dir_deg: 0}}\n", 4, "missing 'impulse_ns'"},
      {"  - {t_s: 1, action: push, push: {dir_deg: 0, impulse_ns: -1}}\n", 4,
       "'impulse_ns' = -1 is outside"},
      {"  - {t_s: 1, action: push, push: {dir_deg: 0, impulse_ns: 0}}\n", 4, "must be positive"},
      {"  - {t_s: 1, action: push, push: {dir_deg: 0, impulse_ns: 500}}\n", 4, "outside"},
      {"  - {t_s: 1, action: push, push: {dir_deg: 400, impulse_ns: 1}}\n", 4,
       "'dir_deg' = 400 is outside"},
      {"  - {t_s: 1, action: push, push: {dir_deg: 0, impulse_ns: 1, frame: torso}}\n", 4,
       "unknown push frame 'torso'"},
      {"  - {t_s: 1, action: push, push: {dir_deg: 0, impulse_ns: 1, force_n: 3}}\n", 4,
       "unknown key 'force_n'"},
      {"  - {t_s: 1, action: push, vx_mps: 0.2, push: {dir_deg: 0, impulse_ns: 1}}\n", 4,
       "unknown key 'vx_mps' in a push entry"},
      {"  - {t_s: 12, action: push, push: {dir_deg: 0, impulse_ns: 1}}\n", 4,
       "'t_s' = 12 is outside"},
      {"  - {t_s: 2, action: push, push: {dir_deg: 0, impulse_ns: 1}}\n"
       "  - {t_s: 2, action: push, push: {dir_deg: 0, impulse_ns: 1}}\n",
       5, "push times must increase"},
  };
  for (const auto& c : cases) {
    const ScenarioError e = bad(head + c.text);
    EXPECT_EQ(e.line, c.line) << e.message() << "\nfor:\n" << c.text;
    EXPECT_NE(e.reason.find(c.reason_part), std::string::npos) << e.message();
  }
  const ScenarioError only =
      bad("duration_s: 10\ntimeline:\n  - {t_s: 1, action: push, push: {dir_deg: 0, "
          "impulse_ns: 1}}\n");
  EXPECT_NE(only.reason.find("not a push"), std::string::npos) << only.message();
}

TEST(ScenarioFile, KickEntriesAndTheBallPlacement) {
  const LoadResult r = parse_scenario(
      "duration_s: 10\nball: {forward_m: 0.2, left_m: -0.05}\ntimeline:\n"
      "  - {t_s: 0, action: stop}\n"
      "  - {t_s: 1, action: kick, kick: {foot: left, distance_m: 4, direction_deg: 30}}\n"
      "  - {t_s: 4, action: kick, kick: {foot: right}}\n",
      "kick.yaml");
  const Scenario& s = ok(r);
  ASSERT_EQ(s.timeline.size(), 3u);
  ASSERT_TRUE(s.ball.has_value());
  EXPECT_DOUBLE_EQ(s.ball->forward_m, 0.2);
  EXPECT_DOUBLE_EQ(s.ball->left_m, -0.05);
  const KickSpec& a = s.timeline[1].kick;
  EXPECT_EQ(s.timeline[1].action, Action::kKick);
  EXPECT_FALSE(a.right_foot);
  ASSERT_TRUE(a.distance_m.has_value());
  EXPECT_DOUBLE_EQ(*a.distance_m, 4.0);
  EXPECT_NEAR(a.direction_rad, std::numbers::pi / 6, 1e-12);
  EXPECT_TRUE(s.timeline[2].kick.right_foot);
  EXPECT_FALSE(s.timeline[2].kick.distance_m.has_value());
  EXPECT_TRUE(s.timeline[2].command.is_zero());
  EXPECT_NE(to_json(s).find("\"kick\": {\"foot\": \"left\""), std::string::npos);
  EXPECT_NE(to_json(s).find("\"ball\": {\"forward_m\": 0.2"), std::string::npos);
  const LoadResult plain = parse_scenario("duration_s: 1\ntimeline:\n  - {t_s: 0}\n", "p.yaml");
  EXPECT_FALSE(ok(plain).ball.has_value());
}

TEST(ScenarioFile, BadKicksGiveLineAndReason) {
  const std::string head = "duration_s: 10\ntimeline:\n  - {t_s: 0}\n";
  const BadCase cases[] = {
      {"  - {t_s: 1, action: kick}\n", 4, "needs 'kick:"},
      {"  - {t_s: 1, action: kick, kick: {distance_m: 3}}\n", 4, "missing 'foot'"},
      {"  - {t_s: 1, action: kick, kick: {foot: middle}}\n", 4, "unknown foot 'middle'"},
      {"  - {t_s: 1, action: kick, kick: {foot: left, distance_m: 100}}\n", 4, "outside"},
      {"  - {t_s: 1, action: kick, kick: {foot: left, direction_deg: 120}}\n", 4, "outside"},
      {"  - {t_s: 1, action: kick, kick: {foot: left, power: 1}}\n", 4, "unknown key 'power'"},
      {"  - {t_s: 1, action: kick, vx_mps: 0.2, kick: {foot: left}}\n", 4, "takes no vx_mps"},
      {"  - {t_s: 1, vx_mps: 0.2, kick: {foot: left}}\n", 4, "belongs to action 'kick'"},
  };
  for (const auto& c : cases) {
    const ScenarioError e = bad(head + c.text);
    EXPECT_EQ(e.line, c.line) << e.message() << "\nfor:\n" << c.text;
    EXPECT_NE(e.reason.find(c.reason_part), std::string::npos) << e.message();
  }
  EXPECT_NE(
      bad("duration_s: 1\nball: {forward_m: 9}\ntimeline:\n  - {t_s: 0}\n").reason.find("outside"),
      std::string::npos);
}

}  // namespace
}  // namespace rc3d::scenario
