// The fouls that come from robots touching each other (docs/referee.md §4.2, §4.3):
// touching groups larger than two and charging, and the World's contact records they
// are built from.
#include <gtest/gtest.h>

#include "match.hpp"

#include <algorithm>
#include <array>

namespace rc3d::sim::referee::test {
namespace {

int records_of(const Match& m, FoulType type) {
  const auto& f = m.referee.fouls();
  return static_cast<int>(std::count_if(f.begin(), f.end(), [&](const FoulRecord& r) {
    return r.type == type;
  }));
}

TEST(RobotContacts, TheWorldRecordsEveryContactPointBetweenTwoRobots) {
  Match m;
  const RobotId a = m.add(Team::kLeft, 2, -3.0, 0.0);
  const RobotId b = m.add(Team::kRight, 2, -3.0, 0.25);  // arms overlap by 3.6 cm
  m.world.step();
  const auto contacts = m.world.robot_contacts();
  ASSERT_FALSE(contacts.empty());
  for (const RobotContact& c : contacts) {
    EXPECT_TRUE((c.a == a && c.b == b) || (c.a == b && c.b == a));
    EXPECT_TRUE(c.a_has_handler || c.b_has_handler) << "arms carry the handler";
    EXPECT_GT(c.p_world_m.y(), 0.0);
    EXPECT_LT(c.p_world_m.y(), 0.25);
  }
  m.world.place_robot(b, 3.0, 0.0, nao::Placement::kAgentRadius_m, 0.0);
  m.world.step();
  EXPECT_TRUE(m.world.robot_contacts().empty());
}

/// Three robots in a row along y, 0.25 m apart: each one's arms overlap its
/// neighbours' (they push apart within two steps, so a test puts them back).
void squeeze(Match& m, const std::array<RobotId, 3>& row) {
  for (std::size_t k = 0; k < row.size(); ++k)
    m.world.place_robot(row[k], -3.0, 0.25 * static_cast<double>(k),
                        nao::Placement::kAgentRadius_m, 0.0);
}

TEST(TouchGroups, AGroupOfThreeCostsOneRobotOfTheLargerSideAPush) {
  Match m;
  const RobotId a = m.add(Team::kLeft, 2, -3.0, 0.0);
  const RobotId c = m.add(Team::kRight, 5, 3.0, 0.0, M_PI);
  const RobotId b = m.add(Team::kLeft, 3, -3.0, 0.25);
  m.referee.set_play_mode(PlayMode::kPlayOn);
  m.cycles(3);
  EXPECT_TRUE(m.referee.fouls().empty()) << "a group of two is allowed";
  squeeze(m, {a, b, c});
  m.cycle();
  ASSERT_EQ(records_of(m, FoulType::kTouching), 1);
  const FoulRecord& f = m.referee.fouls().back();
  EXPECT_EQ(f.team, Team::kLeft) << "the right robot is outnumbered: a left one pays";
  EXPECT_TRUE(f.robot == a || f.robot == b);
  EXPECT_NEAR(m.torso(c).y(), 0.5, 0.05) << "the right robot stays";
  const Eigen::Vector3d pushed = m.torso(f.robot);
  const double from_centre = (pushed.head<2>() - Eigen::Vector2d(-3.0, 0.25)).norm();
  EXPECT_GT(from_centre, 0.4) << "at least a robot radius from the group's centre";
}

TEST(TouchGroups, ARobotIsNotInItsOwnGroupBeforeTheFirstUnpausedUpdate) {
  Match m;
  const RobotId a = m.add(Team::kLeft, 2, -3.0, 0.0);
  const RobotId b = m.add(Team::kLeft, 3, -3.0, 0.25);
  const RobotId c = m.add(Team::kLeft, 4, -3.0, 0.5);
  m.cycles(5);  // BeforeKickOff: contacts merge groups that hold nobody yet
  m.referee.kick_off(Team::kLeft, Team::kLeft);
  squeeze(m, {a, b, c});
  m.cycle();
  EXPECT_EQ(records_of(m, FoulType::kTouching), 0) << "the first unpaused update resets";
  squeeze(m, {a, b, c});
  m.cycle();
  EXPECT_EQ(records_of(m, FoulType::kTouching), 1) << "three of one team: one pays";
}

TEST(TouchGroups, ThePushedRobotKeepsClearOfTheOthersSelectionMarkers) {
  // The stock recording of this scene: the goalie L1 and R3 touch, L2 joins against R3;
  // only L2 can pay (the goalie never does, and R3's team is outnumbered). Pushed
  // 0.4 m from the group's centre it would stand at y = 0.8, where its 0.4 m sphere
  // meets R3's box (the selection marker reaches 0.2 m around R3's torso); the safe
  // reposition takes the nearest free place, 0.4 m back in x: (-5.4, 0.8). The robots
  // settle apart until ODE puts them to sleep and are then put side by side without
  // waking them, as the trainer's move does, so they do not push each other away.
  Match m;
  const RobotId goalie = m.add(Team::kLeft, 1, -8.0, 3.0);
  const RobotId r3 = m.add(Team::kRight, 3, -8.0, -3.0);
  const RobotId l2 = m.add(Team::kLeft, 2, -3.0, -3.0);
  m.referee.set_play_mode(PlayMode::kPlayOn);
  m.cycles(60);
  const auto put = [&](RobotId id, double y) {
    m.world.place_robot(id, -5.0, y, 0.385, 0.0, PlacementTiming::kBeforeAccelerometerSample,
                        BodyWake::kKeep);
  };
  put(goalie, 0.0);
  put(r3, 0.2);
  m.cycles(5);
  EXPECT_EQ(m.referee.fouls().size(), 0u) << "a group of two is allowed";
  put(l2, 0.4);
  m.cycle();
  ASSERT_EQ(records_of(m, FoulType::kTouching), 1);
  EXPECT_EQ(m.referee.fouls().back().robot, l2);
  EXPECT_NEAR(m.torso(l2).x(), -5.4, 1e-3);
  EXPECT_NEAR(m.torso(l2).y(), 0.8, 1e-3);
}

/// Two opponents 0.6 m apart in PlayOn, settled; `runner` pushed towards `standing`.
class Charging : public ::testing::Test {
 protected:
  void SetUp() override {
    runner_ = m_.add(Team::kLeft, 2, -3.0, 0.0);
    standing_ = m_.add(Team::kRight, 3, -2.4, 0.0, M_PI);
    m_.world.place_ball(Eigen::Vector3d(5, 5, 0.042));  // far from both
    m_.referee.set_play_mode(PlayMode::kPlayOn);
    m_.cycles(60);
  }
  /// Pushes the runner at about 1.1 m/s and cycles until the two touch (at most 40).
  bool run_into() {
    m_.world.push_robot(runner_, Eigen::Vector3d(5, 0, 0));
    return m_.until([&] { return !m_.world.robot_contacts().empty(); }, 40) > 0;
  }
  Match m_;
  RobotId runner_, standing_;
};

TEST_F(Charging, RunningIntoAStandingOpponentIsAFoulHeldThenOffTheField) {
  ASSERT_TRUE(run_into());
  ASSERT_EQ(records_of(m_, FoulType::kCharging), 1) << "judged in the contact's update";
  EXPECT_EQ(m_.referee.fouls()[0].robot, runner_);
  EXPECT_NEAR(m_.torso(runner_).z(), 1.02, 1e-5);
  m_.cycles(25);
  EXPECT_EQ(records_of(m_, FoulType::kCharging), 26);
  EXPECT_NEAR(m_.torso(runner_).y(), -10.5, 1e-5) << "ball at y > 0: the far touch line";
  EXPECT_LT(m_.torso(standing_).z(), 0.5) << "the charged robot is not held";
}

TEST_F(Charging, ARobotThatTouchedTheBallWithinASecondIsImmune) {
  // The ball touched by the runner just before the run (and sent away).
  ASSERT_TRUE(m_.touch(runner_, 1.0));
  m_.world.place_ball(Eigen::Vector3d(5, 5, 0.042));
  ASSERT_TRUE(run_into());
  m_.cycles(5);
  EXPECT_EQ(records_of(m_, FoulType::kCharging), 0);
}

TEST_F(Charging, ARobotTheRefereeMovedInTheLastSecondTakesNoPart) {
  // A drop ball 1.5 m from the runner clears it to 2.5 m from the ball (x = -7).
  m_.world.place_ball(Eigen::Vector3d(-4.5, 0.0, 0.042));
  m_.referee.drop_ball(m_.world, m_.agents);
  ASSERT_NEAR(m_.torso(runner_).x(), -7.0, 1e-4);
  m_.world.place_ball(Eigen::Vector3d(5, 5, 0.042));
  // The trainer puts the opponent in front of it (a trainer's move resets nothing).
  m_.world.place_robot(standing_, -6.4, 0.0, nao::Placement::kAgentRadius_m, M_PI);
  m_.cycles(10);
  ASSERT_TRUE(run_into());
  m_.cycles(5);
  EXPECT_EQ(records_of(m_, FoulType::kCharging), 0) << "moved by the referee < 50 updates ago";
}

}  // namespace
}  // namespace rc3d::sim::referee::test
