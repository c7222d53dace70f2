// World model from typed Perceptions (built by hand and parsed from a captured
// real-server message), behaviour from a scenario, options, think-time summary.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <variant>

#include "rc3d/agent/scenario_behaviour.hpp"
#include "rc3d/agent/options.hpp"
#include "rc3d/agent/think_time.hpp"
#include "rc3d/agent/world_model.hpp"
#include "rc3d/parser/perception.hpp"

namespace rc3d::agent {
namespace {

using nao::JointId;
using parser::FootSensor;
using parser::Perception;
using parser::PlayMode;

constexpr double kDeg = std::numbers::pi / 180.0;

Perception upright(double t) {
  Perception p;
  p.time_s = t;
  p.gyro_radps = parser::Vec3{0, 0, 0};
  p.acc_mps2 = parser::Vec3{0, 0, 9.81};
  return p;
}

TEST(WorldModel, KeepsUnumTeamAndJointsAcrossPercepts) {
  WorldModel wm;
  Perception p = upright(1.0);
  parser::GameState gs;
  gs.unum = 7;
  gs.team = parser::TeamSide::kRight;
  gs.play_mode = PlayMode::kBeforeKickOff;
  p.game_state = gs;
  p.joint_angle_rad[static_cast<std::size_t>(nao::index(JointId::kLKneePitch))] = -0.5;
  parser::ForceResistance frp;
  frp.force_n = {0.1, -0.2, 22.6};
  frp.point_m = {0.01, 0.02, -0.01};
  p.foot_pressure[static_cast<std::size_t>(FootSensor::kLeftFoot)] = frp;
  wm.update(p, 0.02);
  const WorldState& s = wm.state();
  EXPECT_EQ(s.game.unum, 7);
  EXPECT_EQ(s.game.side, parser::TeamSide::kRight);
  EXPECT_EQ(s.game.play_mode, PlayMode::kBeforeKickOff);
  EXPECT_DOUBLE_EQ(s.joint(JointId::kLKneePitch), -0.5);
  EXPECT_TRUE(s.joint_seen[static_cast<std::size_t>(nao::index(JointId::kLKneePitch))]);
  EXPECT_FALSE(s.joint_seen[static_cast<std::size_t>(nao::index(JointId::kRKneePitch))]);
  EXPECT_TRUE(s.foot(FootSensor::kLeftFoot).in_contact);
  EXPECT_DOUBLE_EQ(s.foot(FootSensor::kLeftFoot).force_n.z(), 22.6);
  EXPECT_FALSE(s.foot(FootSensor::kRightFoot).in_contact);

  // Next GS has no unum/team (sent once); a missing HJ keeps the last angle,
  // a missing FRP means no contact.
  Perception q = upright(1.02);
  parser::GameState gs2;
  gs2.play_mode = PlayMode::kPlayOn;
  q.game_state = gs2;
  wm.update(q, 0.02);
  EXPECT_EQ(s.game.unum, 7);
  EXPECT_EQ(s.game.side, parser::TeamSide::kRight);
  EXPECT_EQ(s.game.play_mode, PlayMode::kPlayOn);
  EXPECT_DOUBLE_EQ(s.joint(JointId::kLKneePitch), -0.5);
  EXPECT_FALSE(s.foot(FootSensor::kLeftFoot).in_contact);
  EXPECT_EQ(s.cycles, 2);
  EXPECT_DOUBLE_EQ(s.server_time_s, 1.02);
}

TEST(WorldModel, TiltFromTheImuAndAFallOnTheGround) {
  WorldModel wm;
  // Lying on the back: up points along torso +y... forward lean of -90 deg means
  // the torso's forward axis points up: ACC reads +g along torso y.
  for (int i = 0; i < 50; ++i) {
    Perception p = upright(i * 0.02);
    p.acc_mps2 = parser::Vec3{0, 9.81, 0.0};
    wm.update(p, 0.02);
  }
  EXPECT_NEAR(wm.state().trunk.pitch_rad, -90 * kDeg, 1 * kDeg);
  EXPECT_EQ(wm.state().fall.state, FallDetector::State::kFallen);
  EXPECT_EQ(wm.state().fall.falls, 1);
}

TEST(WorldModel, CapturedRealServerMessages) {
  // Real percepts of a robot standing after the drop (tests/data/rcssserver3d): upright,
  // both feet loaded.
  const std::filesystem::path dir = RC3D_SHARED_DATA_DIR;
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  std::filesystem::path file;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().find("standing") != std::string::npos &&
        e.path().filename().string().find("sent") == std::string::npos)
      file = e.path();
  ASSERT_FALSE(file.empty()) << "no standing capture in " << dir;
  std::ifstream in(file);
  ASSERT_TRUE(in) << file;
  WorldModel wm;
  Perception p;
  std::string line;
  int parsed = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '(') continue;
    if (!parser::parse_perception(line, p)) continue;
    wm.update(p, 0.02);
    ++parsed;
  }
  ASSERT_GT(parsed, 100) << file;
  const WorldState& s = wm.state();
  EXPECT_LT(s.trunk.tilt_rad, 5 * kDeg);
  EXPECT_TRUE(s.foot(FootSensor::kLeftFoot).in_contact);
  EXPECT_TRUE(s.foot(FootSensor::kRightFoot).in_contact);
  EXPECT_EQ(s.fall.falls, 0);
}

TEST(WorldModel, CapturedFallIsDetectedOnce) {
  // moving.txt: the real server's robot falls while moving its legs.
  const std::filesystem::path file = std::filesystem::path(RC3D_SHARED_DATA_DIR) / "moving.txt";
  std::ifstream in(file);
  ASSERT_TRUE(in) << file;
  WorldModel wm;
  Perception p;
  std::string line;
  int parsed = 0;
  double fall_time = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '(' || !parser::parse_perception(line, p)) continue;
    ++parsed;
    if (wm.update(p, 0.02).fall.fell_now) fall_time = wm.state().server_time_s;
  }
  ASSERT_GT(parsed, 50);
  EXPECT_EQ(wm.state().fall.falls, 1);
  EXPECT_GT(fall_time, 0);
  EXPECT_EQ(wm.state().fall.state, FallDetector::State::kFallen);
}

scenario::Scenario make_scenario() {
  scenario::Scenario s;
  s.duration_s = 10;
  s.start = {-5.0, 1.0, 0.0};
  s.timeline = {{0.0, scenario::Action::kWalk, {}, 1, scenario::FallDirection::kFront, {}},
                {1.0, scenario::Action::kWalk, {0.5, 0.0, 0.0}, 2, scenario::FallDirection::kFront, {}},
                {5.0, scenario::Action::kGoToStart, {}, 3, scenario::FallDirection::kFront, {}}};
  return s;
}

TEST(Behaviour, FollowsTheTimelineAndStopsAtDuration) {
  const scenario::Scenario s = make_scenario();
  ScenarioBehaviour b(s);
  EXPECT_EQ(b.update({0.5, std::nullopt, false}, 0.02).command, nao::WalkCommand{});
  EXPECT_DOUBLE_EQ(b.update({1.5, std::nullopt, false}, 0.02).command.vx_mps, 0.5);
  EXPECT_FALSE(b.update({9.9, std::nullopt, false}, 0.02).finished);
  EXPECT_TRUE(b.update({10.0, std::nullopt, false}, 0.02).finished);
}

TEST(Behaviour, GoToStartWalksTowardsTheStartInTheRobotFrame) {
  const scenario::Scenario s = make_scenario();
  ScenarioBehaviour b(s);
  // 2 m ahead of the start, facing +x: must walk backward.
  auto out = b.update({6.0, Pose2{-3.0, 1.0, 0.0}, false}, 0.02);
  EXPECT_LT(out.command.vx_mps, 0);
  EXPECT_NEAR(out.command.vy_mps, 0, 1e-12);
  // Same place, facing +y: the start (towards -x) is on the robot's left.
  out = b.update({6.0, Pose2{-3.0, 1.0, std::numbers::pi / 2}, false}, 0.02);
  EXPECT_NEAR(out.command.vx_mps, 0, 1e-9);
  EXPECT_GT(out.command.vy_mps, 0);
  EXPECT_LT(out.command.omega_radps, 0);  // turn back to heading 0
  // At the start: stop.
  out = b.update({6.0, Pose2{-5.01, 1.0, 0.0}, false}, 0.02);
  EXPECT_TRUE(out.arrived);
  EXPECT_EQ(out.command, nao::WalkCommand{});
}

TEST(Behaviour, GoToStartReturnsToWhereTheRobotReallyStarted) {
  const scenario::Scenario s = make_scenario();  // start (-5, 1)
  ScenarioBehaviour b(s);
  // The beam put it 4 cm off the scenario's start: that is home.
  b.update({0.0, Pose2{-5.03, 1.03, 0.0}, false}, 0.02);
  EXPECT_NEAR(b.home().x_m, -5.03, 1e-12);
  EXPECT_TRUE(b.update({6.0, Pose2{-5.02, 1.03, 0.0}, false}, 0.02).arrived);
  // At the scenario's own start it is 6 cm from home, behind it to the left; facing
  // +x: it walks left and back, at no less than the slowest approach speed.
  ScenarioBehaviour c(s);
  c.update({0.0, Pose2{-5.04, 1.04, 0.0}, false}, 0.02);
  const auto out = c.update({6.0, Pose2{-5.0, 1.0, 0.0}, false}, 0.02);
  EXPECT_FALSE(out.arrived);
  EXPECT_LT(out.command.vx_mps, 0);
  EXPECT_GT(out.command.vy_mps, 0);
  EXPECT_NEAR(std::hypot(out.command.vx_mps, out.command.vy_mps),
              ScenarioBehaviour::Params{}.goto_min_speed_mps, 1e-12);
  // A heading error inside the dead band is not turned away.
  EXPECT_EQ(out.command.omega_radps, 0.0);
  EXPECT_NE(c.update({6.0, Pose2{-5.0, 1.0, 0.2}, false}, 0.02).command.omega_radps, 0.0);
}

TEST(Behaviour, WithOnFallStopAFallStopsTheWalkAndEndsTheScenario) {
  scenario::Scenario s = make_scenario();
  s.on_fall = scenario::OnFall::kStop;
  ScenarioBehaviour b(s);
  EXPECT_EQ(b.update({2.0, std::nullopt, true}, 0.02).command, nao::WalkCommand{});
  // Even when upright again, it stays stopped and ends 1 s after the fall.
  EXPECT_EQ(b.update({2.5, std::nullopt, false}, 0.02).command, nao::WalkCommand{});
  EXPECT_FALSE(b.update({2.9, std::nullopt, false}, 0.02).finished);
  EXPECT_TRUE(b.update({3.0, std::nullopt, false}, 0.02).finished);
}

TEST(Behaviour, ByDefaultAFallOnlyPausesTheTimeline) {
  const scenario::Scenario s = make_scenario();
  ASSERT_EQ(s.on_fall, scenario::OnFall::kGetUp);
  ScenarioBehaviour b(s);
  EXPECT_EQ(b.update({2.0, std::nullopt, true}, 0.02).command, nao::WalkCommand{});
  EXPECT_FALSE(b.update({4.0, std::nullopt, true}, 0.02).finished);
  // Upright again: the current entry's command, and the run goes on to its duration.
  const auto out = b.update({4.5, std::nullopt, false}, 0.02);
  EXPECT_DOUBLE_EQ(out.command.vx_mps, 0.5);
  EXPECT_FALSE(out.finished);
  EXPECT_TRUE(b.update({10.0, std::nullopt, false}, 0.02).finished);
}

TEST(Behaviour, AFallEntryRequestsOneFallWhenItStarts) {
  scenario::Scenario s = make_scenario();
  s.timeline[1].action = scenario::Action::kFall;
  s.timeline[1].fall_direction = scenario::FallDirection::kBack;
  ScenarioBehaviour b(s);
  EXPECT_FALSE(b.update({0.5, std::nullopt, false}, 0.02).fall_request);
  const auto first = b.update({1.0, std::nullopt, false}, 0.02);
  ASSERT_TRUE(first.fall_request);
  EXPECT_EQ(*first.fall_request, scenario::FallDirection::kBack);
  EXPECT_FALSE(b.update({1.02, std::nullopt, false}, 0.02).fall_request);  // once only
  EXPECT_FALSE(b.update({1.5, std::nullopt, true}, 0.02).fall_request);
  b.reset();
  EXPECT_FALSE(b.update({0.5, std::nullopt, false}, 0.02).fall_request);
  EXPECT_TRUE(b.update({1.1, std::nullopt, false}, 0.02).fall_request);
}

TEST(ThinkTime, NearestRankPercentiles) {
  ThinkTimer t;
  for (int i = 1; i <= 200; ++i) t.add(i * 0.01);
  const ThinkTimeSummary s = t.summary();
  EXPECT_EQ(s.cycles, 200u);
  EXPECT_DOUBLE_EQ(s.p50_ms, 1.0);
  EXPECT_DOUBLE_EQ(s.p99_ms, 1.98);
  EXPECT_DOUBLE_EQ(s.max_ms, 2.0);
  EXPECT_EQ(ThinkTimer{}.summary().cycles, 0u);
}

TEST(Options, ParsesAndRejects) {
  const char* good[] = {"rc3d-agent", "--host", "10.0.0.2", "--port", "3101", "--team",
                        "abc",        "--unum", "3",        "--type", "4",    "--scenario",
                        "curved",     "--sync", "--log",    "x.csv"};
  const auto r = parse_options(static_cast<int>(std::size(good)), good);
  ASSERT_TRUE(std::holds_alternative<Options>(r));
  const Options& o = std::get<Options>(r);
  EXPECT_EQ(o.host, "10.0.0.2");
  EXPECT_EQ(o.port, 3101);
  EXPECT_EQ(o.team, "abc");
  EXPECT_EQ(o.unum, 3);
  EXPECT_EQ(o.robot_type, 4);
  EXPECT_EQ(o.scenario, "curved");
  EXPECT_TRUE(o.sync);
  EXPECT_EQ(o.log_path, "x.csv");
  for (std::vector<const char*> bad : {std::vector<const char*>{"a", "--type", "5"},
                                       {"a", "--port", "0"},
                                       {"a", "--port", "3x"},
                                       {"a", "--unum", "12"},
                                       {"a", "--team", "a b"},
                                       {"a", "--frobnicate"},
                                       {"a", "--host"}}) {
    const auto e = parse_options(static_cast<int>(bad.size()), bad.data());
    ASSERT_TRUE(std::holds_alternative<std::string>(e)) << bad[1];
    EXPECT_FALSE(std::get<std::string>(e).empty());
  }
  const char* help[] = {"a", "--help"};
  EXPECT_TRUE(std::holds_alternative<HelpRequested>(parse_options(2, help)));
}

}  // namespace
}  // namespace rc3d::agent
