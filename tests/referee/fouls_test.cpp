// The positional fouls and what a foul does (docs/referee.md §4.4, §4.6, §4.8), on
// robots lying on the field and robots crowding their own penalty area.
#include <gtest/gtest.h>

#include "match.hpp"

#include <algorithm>

namespace rc3d::sim::referee::test {
namespace {

/// Pushes the robot over and cycles until its torso is below 0.15 m (at most 200).
bool knock_down(Match& m, RobotId id) {
  m.world.push_robot(id, Eigen::Vector3d(0, 8, 0));
  return m.until([&] { return m.torso(id).z() < 0.15; }, 200) > 0;
}

int records_of(const Match& m, FoulType type) {
  const auto& f = m.referee.fouls();
  return static_cast<int>(std::count_if(f.begin(), f.end(), [&](const FoulRecord& r) {
    return r.type == type;
  }));
}

/// Cycles while counting the updates that saw `id`'s torso below `z`, the last cycle
/// of `knock_down` included; returns the count at the update that recorded the first
/// foul (which saw it low too, then lifted it), or -1 within `max`.
int low_updates_until_foul(Match& m, RobotId id, double z, int max) {
  int low = m.torso(id).z() < z ? 1 : 0;
  for (int k = 0; k < max; ++k) {
    m.cycle();
    if (!m.referee.fouls().empty()) return low + 1;
    // The referee reads the scene graph, which the step left where ODE has it now.
    if (m.torso(id).z() < z) ++low;
  }
  return -1;
}

TEST(Incapable, AFieldPlayerOnTheGroundFor751UpdatesIsHeldThenPutOffTheField) {
  Match m;
  const RobotId id = m.add(Team::kLeft, 4, -3.0, 0.0);
  m.world.place_ball(Eigen::Vector3d(2, 3, 0.042));  // y > 0: it goes to the -y line
  m.referee.set_play_mode(PlayMode::kPlayOn);
  m.cycles(30);
  ASSERT_TRUE(knock_down(m, id));
  EXPECT_EQ(low_updates_until_foul(m, id, 0.15, 1000), 751)
      << "ground > 15 s / 0.02: the 751st update below 0.15 m";
  ASSERT_EQ(m.referee.fouls().size(), 1u);
  EXPECT_EQ(m.referee.fouls()[0].type, FoulType::kIncapable);
  EXPECT_EQ(m.referee.fouls()[0].unum, 4);
  EXPECT_EQ(m.referee.fouls()[0].team, Team::kLeft);
  EXPECT_NEAR(m.torso(id).z(), 1.02, 1e-5) << "lifted at once";
  m.cycles(24);
  EXPECT_NEAR(m.torso(id).z(), 1.26, 1e-5) << "a centimetre higher every update";
  EXPECT_EQ(records_of(m, FoulType::kIncapable), 25);
  m.cycle();
  EXPECT_EQ(records_of(m, FoulType::kIncapable), 26) << "one record per hold update";
  EXPECT_NEAR(m.torso(id).x(), -0.6 * (7 - 4), 1e-5);
  EXPECT_NEAR(m.torso(id).y(), -10.5, 1e-5) << "the touch line away from the ball";
  EXPECT_NEAR(m.torso(id).z(), 0.4, 1e-5);
  m.cycles(5);
  EXPECT_EQ(records_of(m, FoulType::kIncapable), 26) << "counters reset; outside the band";
}

TEST(Incapable, TheGoalieMayLieTwiceAsLong) {
  Match m;
  const RobotId id = m.add(Team::kRight, 1, 12.0, 0.0, M_PI);
  m.referee.set_play_mode(PlayMode::kPlayOn);
  m.cycles(30);
  ASSERT_TRUE(knock_down(m, id));
  EXPECT_EQ(low_updates_until_foul(m, id, 0.15, 2000), 1501) << "goalie: ground > 30 s";
  EXPECT_NEAR(m.torso(id).z(), 1.02, 1e-5);
}

TEST(Incapable, NotStandingCountsWhenTheGroundRuleIsOff) {
  RefereeParams params;
  params.ground_max_time_s = 1000;  // leaves the not-standing rule: > 30 s below 0.25 m
  Match m(params);
  const RobotId id = m.add(Team::kLeft, 7, -3.0, 0.0);
  m.referee.set_play_mode(PlayMode::kPlayOn);
  m.cycles(30);
  ASSERT_TRUE(knock_down(m, id));
  const int below_quarter = low_updates_until_foul(m, id, 0.25, 2000);
  EXPECT_GE(below_quarter, 1501 - 10) << "the fall's own updates below 0.25 m count too";
  EXPECT_LE(below_quarter, 1501);
  EXPECT_EQ(m.referee.fouls().at(0).type, FoulType::kIncapable);
}

TEST(Incapable, PausedUpdatesResetTheCountersAndStopAHold) {
  Match m;
  const RobotId id = m.add(Team::kLeft, 4, -3.0, 0.0);
  m.referee.set_play_mode(PlayMode::kPlayOn);
  m.cycles(30);
  ASSERT_TRUE(knock_down(m, id));
  m.cycles(700);
  m.referee.set_play_mode(PlayMode::kGoalLeft);  // paused: every counter back to 0
  m.cycle();
  m.referee.set_play_mode(PlayMode::kPlayOn);
  m.cycles(700);
  EXPECT_TRUE(m.referee.fouls().empty()) << "700 + 700 updates, but not in a row";
}

/// PlayOn; `inside` left robots in the left penalty area, settled, plus one outside.
class IllegalDefence : public ::testing::Test {
 protected:
  void SetUp() override {
    m_.referee.set_play_mode(PlayMode::kPlayOn);
    m_.world.place_ball(Eigen::Vector3d(5, 0, 0.042));
  }
  Match m_;
};

TEST_F(IllegalDefence, AFourthRobotEnteringTheAreaIsPushedOutOverItsNearestSide) {
  m_.add(Team::kLeft, 1, -14.5, 0.0);
  m_.add(Team::kLeft, 2, -14.0, 1.5);
  m_.add(Team::kLeft, 3, -14.0, -1.5);
  const RobotId late = m_.add(Team::kLeft, 4, -11.0, 2.6);
  m_.cycles(20);
  EXPECT_TRUE(m_.referee.fouls().empty()) << "three inside, the goalie counted: allowed";
  m_.world.place_robot(late, -13.5, 2.6, nao::Placement::kAgentRadius_m, 0.0);
  m_.cycle();
  ASSERT_EQ(m_.referee.fouls().size(), 1u);
  EXPECT_EQ(m_.referee.fouls()[0].type, FoulType::kIllegalDefence);
  EXPECT_EQ(m_.referee.fouls()[0].unum, 4);
  // Nearest side: y = 3 (0.4 m away) before x = -13.2 (0.3 m): x is nearer, so
  // x = -13.2 + 0.4.
  EXPECT_NEAR(m_.torso(late).x(), -12.8, 1e-3);
  m_.cycles(5);
  EXPECT_EQ(m_.referee.fouls().size(), 1u) << "outside now";
}

TEST_F(IllegalDefence, TheGoalieEnteringLastPushesTheFarthestOfTheOthers) {
  const RobotId goalie = m_.add(Team::kLeft, 1, -11.0, 0.0);
  m_.add(Team::kLeft, 2, -14.6, 1.0);
  m_.add(Team::kLeft, 3, -14.6, -1.0);
  const RobotId far = m_.add(Team::kLeft, 4, -13.4, 0.5);
  m_.cycles(20);
  EXPECT_TRUE(m_.referee.fouls().empty());
  m_.world.place_robot(goalie, -14.2, 0.0, nao::Placement::kAgentRadius_m, 0.0);
  m_.cycle();
  ASSERT_EQ(m_.referee.fouls().size(), 1u);
  EXPECT_EQ(m_.referee.fouls()[0].unum, 4) << "rank 4 by distance to the goal";
  EXPECT_NEAR(m_.torso(far).x(), -12.8, 1e-3);
}

}  // namespace
}  // namespace rc3d::sim::referee::test
