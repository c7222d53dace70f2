// The game log of --record (game_log.hpp): the stock sparkmonitor.log's cadence (a
// line every 10th cycle, a full state first, every 15 lines and when the robots
// change) and updates relative to the log's own previous line.
#include <gtest/gtest.h>

#include "rc3d/parser/sexp.hpp"
#include "rc3d/sim/server/game_log.hpp"

#include <string>
#include <vector>

namespace rc3d::sim::server {
namespace {

MonitorScene scene_with_robots(int robots, double x) {
  MonitorScene scene;
  scene.ball_world_m = Eigen::Vector3d(1, 2, 0.042);
  for (int r = 0; r < robots; ++r) {
    MonitorRobot robot;
    robot.team = Team::kLeft;
    robot.unum = r + 1;
    for (int b = 0; b < 23; ++b) {
      Pose p;
      p.p_world_m = Eigen::Vector3d(x + r, 0.01 * b, 0.3);
      robot.bodies.push_back(p);
    }
    scene.robots.push_back(robot);
  }
  return scene;
}

bool full_state(const std::string& line) {
  return line.find("(RSG 0 1)") != std::string::npos;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

TEST(GameLog, WritesEveryTenthCycleAsTheStockLogger) {
  std::vector<std::uint64_t> cycles;
  for (std::uint64_t c = 1; c <= 45; ++c)
    if (GameLog::logs(c)) cycles.push_back(c);
  EXPECT_EQ(cycles, (std::vector<std::uint64_t>{10, 20, 30, 40}));
}

TEST(GameLog, FullStateFirstThenEvery15LinesWithTheWholeHeader) {
  GameLog log;
  MonitorGameInfo info;
  info.team_left = "A";
  const auto scene = scene_with_robots(1, -3);
  for (int n = 1; n <= 31; ++n) {
    info.game_time_s = 0.2 * n;
    const std::string line = log.line(info, scene);
    ASSERT_EQ(line.back(), '\n');
    ASSERT_EQ(count(line, "\n"), 1) << "one message per line";
    const std::string message = line.substr(0, line.size() - 1);
    ASSERT_TRUE(parser::check_sexp(message)) << "line " << n;
    EXPECT_EQ(full_state(line), n == 1 || n == 16 || n == 31) << "line " << n;
    if (full_state(line)) {
      // What a player starting at this line needs: rule constants, play modes,
      // team, scores, play mode, and the whole scene with the robot's materials.
      EXPECT_EQ(line.rfind("((FieldLength 30)", 0), 0u);
      EXPECT_NE(line.find("(play_modes BeforeKickOff"), std::string::npos);
      EXPECT_NE(line.find("(team_left A)"), std::string::npos);
      EXPECT_NE(line.find("(score_left 0)(score_right 0)(play_mode 0)"), std::string::npos);
      EXPECT_NE(line.find("matNum1"), std::string::npos);
    } else {
      EXPECT_NE(line.find("(RDS 0 1)"), std::string::npos);
      EXPECT_EQ(line.find("team_left"), std::string::npos) << "sent once after a full state";
    }
  }
}

TEST(GameLog, AChangeOfRobotsIsAFullStateAndRestartsTheCount) {
  GameLog log;
  const MonitorGameInfo info;
  std::vector<int> full_lines;
  for (int n = 1; n <= 25; ++n) {
    const auto scene = scene_with_robots(n < 5 ? 1 : 2, -3);
    if (full_state(log.line(info, scene))) full_lines.push_back(n);
  }
  EXPECT_EQ(full_lines, (std::vector<int>{1, 5, 20}));
}

TEST(GameLog, UpdatesAreRelativeToTheLogsOwnPreviousLine) {
  // A robot creeping 3 mm a line: one line moves it less than the 0.005 threshold,
  // two lines more. A log that compared with anything but its own last line (the
  // stock logger shares its memory with the monitor connections) would differ.
  GameLog log;
  const MonitorGameInfo info;
  (void)log.line(info, scene_with_robots(1, 0.0));
  std::vector<int> slts;
  for (int n = 1; n <= 4; ++n)
    slts.push_back(count(log.line(info, scene_with_robots(1, 0.003 * n)), "(SLT"));
  EXPECT_EQ(slts, (std::vector<int>{0, 23, 0, 23}));
}

TEST(MonitorStreamValue, FirstMessageIsFullAndUpdatesFollowTheSameTree) {
  MonitorStream stream;
  const MonitorGameInfo info;
  const auto scene = scene_with_robots(2, 1);
  const auto first = stream.message(info, scene, false);
  EXPECT_TRUE(first.full);
  const auto next = stream.message(info, scene, false);
  EXPECT_FALSE(next.full);
  EXPECT_EQ(count(next.text, "(nd"), count(first.text, "(nd"));
  EXPECT_TRUE(stream.message(info, scene, true).full);
  EXPECT_TRUE(stream.message(info, scene_with_robots(1, 1), false).full);
}

TEST(MonitorStreamValue, ARobotBeforeItsInitKeepsTheStockPlaceholderMaterials) {
  // Connected, its scene built, no init yet: no team, unum 0. The stock tree shows
  // the meshes' own matTeam and matNum until its init effector replaces them; a
  // matNum0 (no such material) crashed RoboViz's renderer, and a matLeft made log
  // players count it in the left team.
  MonitorStream stream;
  auto scene = scene_with_robots(2, 1);
  scene.robots[1].team = Team::kNone;
  scene.robots[1].unum = 0;
  const auto text = stream.message(MonitorGameInfo{}, scene, true).text;
  EXPECT_EQ(count(text, "(resetMaterials matNum matTeam matType0 naowhite)"), 1);
  EXPECT_EQ(count(text, "(resetMaterials matTeam naoblack naogrey naowhite)"), 1);
  EXPECT_EQ(count(text, "matNum0"), 0);
  EXPECT_EQ(count(text, "(resetMaterials matNum1 matLeft matType0 naowhite)"), 1);
  EXPECT_EQ(count(text, "matLeft"), 12);  // robot 1's meshes only
  EXPECT_EQ(count(text, "matTeam"), 12);
}

}  // namespace
}  // namespace rc3d::sim::server
