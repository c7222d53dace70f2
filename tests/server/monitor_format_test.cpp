// Monitor port formats (protocol.md §10): the environment predicates against the
// real server's capture, the scene graph writer, trainer command parsing and the
// rc3dGT message.
#include <gtest/gtest.h>

#include "capture_text.hpp"
#include "rc3d/parser/sexp.hpp"
#include "rc3d/sim/server/monitor.hpp"
#include "rc3d/sim/server/trainer.hpp"

#include <cmath>
#include <fstream>
#include <regex>
#include <string>

namespace rc3d::sim::server {
namespace {

using test::capture_line;
using test::first_list;

TEST(MonitorGame, FullStateListEqualsTheRealServersHeader) {
  const std::string real = capture_line("monitor.txt", 1);
  ASSERT_FALSE(real.empty()) << "missing fixture monitor.txt";
  MonitorGameInfo info;
  info.team_left = "RefTest";  // the capture's agent had registered already
  MonitorGameSent sent;
  EXPECT_EQ(monitor_game_full(info, sent), first_list(real));
  EXPECT_TRUE(real.find("(RSG 0 1)") != std::string::npos);
}

TEST(MonitorGame, UpdatesCarryTimeAndOnlyChanges) {
  const std::string real_update = capture_line("monitor.txt", 2);
  MonitorGameInfo info;
  MonitorGameSent sent;
  (void)monitor_game_full(info, sent);
  EXPECT_EQ(monitor_game_update(info, sent), first_list(real_update));  // "((time 0))"
  info.team_left = "A";
  info.play_mode = PlayMode::kKickOffLeft;
  info.game_time_s = 1.5;
  EXPECT_EQ(monitor_game_update(info, sent), "((time 1.5)(team_left A)(play_mode 1))");
  EXPECT_EQ(monitor_game_update(info, sent), "((time 1.5))");
  info.score_right = 2;
  EXPECT_EQ(monitor_game_update(info, sent), "((time 1.5)(score_right 2))");
}

MonitorScene scene_with_robot(double x) {
  MonitorScene scene;
  scene.ball_world_m = Eigen::Vector3d(1, 2, 0.042);
  MonitorRobot robot;
  robot.team = Team::kLeft;
  robot.unum = 3;
  for (int b = 0; b < 23; ++b) {
    Pose p;
    p.p_world_m = Eigen::Vector3d(x, 0.01 * b, 0.3);
    robot.bodies.push_back(p);
  }
  scene.robots.push_back(robot);
  return scene;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

TEST(MonitorScene, FullAndUpdateHaveTheSameNodesAndUpdatesOnlyChangedTransforms) {
  MonitorSceneWriter writer;
  const auto scene = scene_with_robot(-5);
  const std::string full = writer.full(scene);
  ASSERT_TRUE(parser::check_sexp(full));
  EXPECT_NE(full.find("models/soccerball.obj"), std::string::npos);
  EXPECT_NE(full.find("models/naobody0.obj"), std::string::npos);
  EXPECT_NE(full.find("matLeft"), std::string::npos);
  EXPECT_NE(full.find("matNum3"), std::string::npos);
  EXPECT_NE(full.find("(SLT 1 0 0 0 0 1 0 0 0 0 1 0 1 2 0.042 1)"), std::string::npos);
  const std::string same = writer.update(scene);
  ASSERT_TRUE(parser::check_sexp(same));
  EXPECT_EQ(count(same, "(nd"), count(full, "(nd"));
  EXPECT_EQ(count(same, "SLT"), 0);
  EXPECT_TRUE(writer.same_structure(scene));

  auto moved = scene;
  moved.robots[0].bodies[4].p_world_m.x() += 0.004;  // below the 0.005 threshold
  moved.robots[0].bodies[5].p_world_m.x() += 0.01;
  const std::string update = writer.update(moved);
  EXPECT_EQ(count(update, "SLT"), 1);
  EXPECT_EQ(count(update, "(nd"), count(full, "(nd"));

  auto other = scene;
  other.robots.clear();
  EXPECT_FALSE(writer.same_structure(other));
}

TEST(MonitorScene, ARobotWithoutATeamKeepsTheRsgsMaterialNames) {
  // The StaticMeshInitEffector renames matTeam and matNum at a successful init only:
  // the real server's robot before (or after a refused) init shows the rsg's names.
  MonitorSceneWriter writer;
  auto scene = scene_with_robot(0);
  scene.robots[0].team = Team::kNone;
  scene.robots[0].unum = 0;
  const std::string full = writer.full(scene);
  EXPECT_NE(full.find("(resetMaterials matNum matTeam matType0 naowhite)"), std::string::npos);
  EXPECT_EQ(full.find("matLeft"), std::string::npos);
  EXPECT_EQ(full.find("matNum0"), std::string::npos);
}

TEST(MonitorScene, SltIsColumnMajorWithTranslationLast) {
  Pose p;
  p.R_world_body << 0, 1, 0, -1, 0, 0, 0, 0, 1;  // columns = body axes in world
  p.p_world_m = Eigen::Vector3d(-5, 0.5, 0.38);
  const auto m = slt_matrix(p);
  EXPECT_EQ(m[0], 0);
  EXPECT_EQ(m[1], -1);  // body x axis = world -y
  EXPECT_EQ(m[4], 1);   // body y axis = world +x
  EXPECT_EQ(m[12], -5);
  EXPECT_EQ(m[14], 0.38);
  EXPECT_EQ(m[15], 1);
}

TEST(Trainer, ParsesEveryCommandOfSection10_4) {
  const auto msg = parse_trainer_message(
      "(playMode PlayOn)(kickOff Left)(kickOff None)(dropBall)(ball (pos 1 2 0.042) (vel 0.5 0 "
      "0))(agent (unum 1) (team Left) (move -3 2 0.4 -90))(agent (team Right)(unum 2)(pos 1 2 "
      "0.4))(select (unum 1) (team Left))(select)(kill (unum 1) (team Right))(kill)(repos (unum "
      "4) (team Left))(time 12.5)(score (left 1) (right 2))(reqfullstate)(getAck)(init)"
      "(rc3dGroundTruth on)(killsim)");
  EXPECT_TRUE(msg.errors.empty()) << msg.errors.front();
  ASSERT_EQ(msg.commands.size(), 19u);
  EXPECT_EQ(std::get<trainer::SetPlayMode>(msg.commands[0]).mode, PlayMode::kPlayOn);
  EXPECT_EQ(std::get<trainer::KickOff>(msg.commands[1]).team, Team::kLeft);
  EXPECT_EQ(std::get<trainer::KickOff>(msg.commands[2]).team, Team::kNone);
  const auto& ball = std::get<trainer::Ball>(msg.commands[4]);
  EXPECT_EQ(*ball.p_world_m, Eigen::Vector3d(1, 2, 0.042));
  EXPECT_EQ(*ball.v_world_mps, Eigen::Vector3d(0.5, 0, 0));
  const auto& move = std::get<trainer::Agent>(msg.commands[5]);
  EXPECT_EQ(*move.player.unum, 1);
  EXPECT_EQ(*move.player.team, Team::kLeft);
  EXPECT_EQ(*move.move, Eigen::Vector4d(-3, 2, 0.4, -90));
  const auto& pos = std::get<trainer::Agent>(msg.commands[6]);
  EXPECT_EQ(*pos.player.team, Team::kRight);
  EXPECT_EQ(*pos.p_world_m, Eigen::Vector3d(1, 2, 0.4));
  EXPECT_TRUE(std::get<trainer::Select>(msg.commands[7]).player.complete());
  EXPECT_FALSE(std::get<trainer::Select>(msg.commands[8]).any_argument);
  EXPECT_FALSE(std::get<trainer::Kill>(msg.commands[10]).player.complete());
  EXPECT_DOUBLE_EQ(std::get<trainer::Time>(msg.commands[12]).game_time_s, 12.5);
  EXPECT_EQ(std::get<trainer::Score>(msg.commands[13]).right, 2);
  EXPECT_TRUE(std::holds_alternative<trainer::Ignored>(msg.commands[16]));
  EXPECT_EQ(std::get<trainer::GroundTruthStream>(msg.commands[17]).mode,
            trainer::GroundTruthStream::Mode::kOn);
  EXPECT_TRUE(std::holds_alternative<trainer::KillSim>(msg.commands[18]));
}

TEST(Trainer, BadCommandsAreDroppedWithAReasonAndTheRestKept) {
  const auto msg = parse_trainer_message(
      "(killSim)(playMode Foo)(kickOff left)(ball (pos 1 2))(score (left 1))(time -1)"
      "(agent (unum x) (team Left) (pos 0 0 0))(playMode KickOff_Right)");
  EXPECT_EQ(msg.errors.size(), 7u);
  ASSERT_EQ(msg.commands.size(), 1u);
  EXPECT_EQ(std::get<trainer::SetPlayMode>(msg.commands[0]).mode, PlayMode::kKickOffRight);
  EXPECT_NE(msg.errors[0].find("killSim"), std::string::npos);  // only lower-case killsim
  const auto broken = parse_trainer_message("(playMode PlayOn");
  EXPECT_TRUE(broken.commands.empty());
  EXPECT_EQ(broken.errors.size(), 1u);
}

TEST(Trainer, PushNeedsAPlayerAndAFiniteBoundedImpulse) {
  const auto msg = parse_trainer_message(
      "(rc3dPush (team Left) (unum 3) (impulse 1.5 -2 0))(rc3dPush (unum 3) (impulse 1 0 0))"
      "(rc3dPush (team Left) (unum 3))(rc3dPush (team Left) (unum 3) (impulse 1 0))"
      "(rc3dPush (team Left) (unum 3) (impulse nan 0 0))(rc3dPush (team Left) (unum 3) (impulse "
      "200 0 0))(rc3dPush (team Up) (unum 3) (impulse 1 0 0))");
  ASSERT_EQ(msg.commands.size(), 1u);
  const auto& push = std::get<trainer::Push>(msg.commands[0]);
  EXPECT_EQ(*push.player.team, Team::kLeft);
  EXPECT_EQ(*push.player.unum, 3);
  EXPECT_EQ(push.impulse_world_ns, Eigen::Vector3d(1.5, -2, 0));
  ASSERT_EQ(msg.errors.size(), 6u);
  EXPECT_NE(msg.errors[0].find("needs (team"), std::string::npos) << msg.errors[0];
  EXPECT_NE(msg.errors[2].find("bad (impulse"), std::string::npos) << msg.errors[2];
  EXPECT_NE(msg.errors[4].find("above 100"), std::string::npos) << msg.errors[4];
}

TEST(GroundTruthMessage, FormatAsDocumented) {
  GroundTruthEntry e;
  e.team = Team::kLeft;
  e.unum = 7;
  e.truth.torso.p_world_m = Eigen::Vector3d(-5, 0.25, 0.38);
  e.truth.com_world_m = Eigen::Vector3d(-5.01, 0.25, 0.3);
  e.truth.left_foot.pose.p_world_m = Eigen::Vector3d(-5, 0.3, 0.02);
  e.truth.left_foot.in_contact = true;
  e.truth.right_foot.pose.p_world_m = Eigen::Vector3d(-5, 0.2, 0.02);
  const std::string msg = ground_truth_message(1.5, {e}, Eigen::Vector3d(0, 0, 0.042));
  EXPECT_EQ(msg,
            "(rc3dGT (t 1.500000) (agent (team left) (unum 7) (torso -5.000000 0.250000 0.380000 "
            "1.000000 0.000000 0.000000 0.000000) (com -5.010000 0.250000 0.300000) (lfoot "
            "-5.000000 0.300000 0.020000 1.570796 1) (rfoot -5.000000 0.200000 0.020000 1.570796 "
            "0)) (ball 0.000000 0.000000 0.042000))");
  ASSERT_TRUE(parser::check_sexp(msg));
}

}  // namespace
}  // namespace rc3d::sim::server
