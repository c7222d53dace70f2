// The stock init rules (docs/referee.md §5) with simserver-lite's two extra refusals:
// teams, uniform numbers, the robot-type limits and the default places.
#include <gtest/gtest.h>

#include "rc3d/sim/referee/team_registry.hpp"

#include <numbers>

namespace rc3d::sim::referee {
namespace {

using nao::RobotType;

TEST(TeamRegistry, FirstNameLeftSecondRightAThirdIsRefused) {
  TeamRegistry teams;
  EXPECT_EQ(teams.request_uniform(1, "A", RobotType::kType0).team, Team::kLeft);
  EXPECT_EQ(teams.request_uniform(1, "B", RobotType::kType0).team, Team::kRight);
  EXPECT_EQ(teams.request_uniform(2, "A", RobotType::kType1).team, Team::kLeft);
  const auto third = teams.request_uniform(1, "C", RobotType::kType0);
  EXPECT_EQ(third.team, Team::kNone);
  EXPECT_NE(third.error.find("third team"), std::string::npos) << third.error;
  EXPECT_EQ(teams.name(Team::kLeft), "A");
  EXPECT_EQ(teams.name(Team::kRight), "B");
}

TEST(TeamRegistry, ANameIsKeptEvenWhenItsInitIsRefused) {
  TeamRegistry teams;
  EXPECT_EQ(teams.request_uniform(12, "A", RobotType::kType0).team, Team::kNone);
  EXPECT_EQ(teams.name(Team::kLeft), "A") << "GetTeamIndex stored it first";
  EXPECT_EQ(teams.request_uniform(1, "B", RobotType::kType0).team, Team::kRight);
}

TEST(TeamRegistry, AnEmptyNameLeavesItsSlotToTheNextName) {
  TeamRegistry teams;
  EXPECT_EQ(teams.request_uniform(1, "", RobotType::kType0).team, Team::kLeft);
  EXPECT_EQ(teams.request_uniform(2, "A", RobotType::kType0).team, Team::kLeft)
      << "the slot was still empty";
  EXPECT_EQ(teams.name(Team::kLeft), "A");
}

TEST(TeamRegistry, ATooLongNameIsRefusedBeforeItTakesASide) {
  TeamRegistry teams;
  const auto r = teams.request_uniform(1, std::string(65, 'x'), RobotType::kType0);
  EXPECT_EQ(r.team, Team::kNone);
  EXPECT_NE(r.error.find("65 characters"), std::string::npos) << r.error;
  EXPECT_EQ(teams.name(Team::kLeft), "");
  EXPECT_EQ(teams.request_uniform(1, std::string(64, 'x'), RobotType::kType0).team, Team::kLeft);
}

TEST(TeamRegistry, UnumZeroPicksTheSmallestFreeOneTakenAndOutOfRangeAreRefused) {
  TeamRegistry teams;
  ASSERT_EQ(teams.request_uniform(2, "A", RobotType::kType0).unum, 2);
  EXPECT_EQ(teams.request_uniform(0, "A", RobotType::kType1).unum, 1);
  EXPECT_EQ(teams.request_uniform(0, "A", RobotType::kType2).unum, 3);
  const auto dup = teams.request_uniform(2, "A", RobotType::kType0);
  EXPECT_EQ(dup.team, Team::kNone);
  EXPECT_NE(dup.error.find("taken"), std::string::npos) << dup.error;
  teams.release(Team::kLeft, 2, RobotType::kType0);
  EXPECT_EQ(teams.request_uniform(0, "A", RobotType::kType0).unum, 2);
  EXPECT_EQ(teams.request_uniform(12, "A", RobotType::kType0).team, Team::kNone);
  EXPECT_EQ(teams.request_uniform(-1, "A", RobotType::kType0).team, Team::kNone);
}

TEST(TeamRegistry, ElevenPlayersFillATeam) {
  TeamRegistry teams;
  // 4 + 4 + 3 over three types satisfies every type limit.
  const RobotType types[11] = {RobotType::kType0, RobotType::kType0, RobotType::kType0,
                               RobotType::kType0, RobotType::kType1, RobotType::kType1,
                               RobotType::kType1, RobotType::kType1, RobotType::kType2,
                               RobotType::kType2, RobotType::kType2};
  for (int i = 0; i < 11; ++i) {
    const auto r = teams.request_uniform(0, "A", types[i]);
    ASSERT_EQ(r.team, Team::kLeft) << i << ": " << r.error;
    EXPECT_EQ(r.unum, i + 1);
  }
  const auto twelfth = teams.request_uniform(0, "A", RobotType::kType3);
  EXPECT_EQ(twelfth.team, Team::kNone);
  EXPECT_NE(twelfth.error.find("11 players"), std::string::npos) << twelfth.error;
}

TEST(TeamRegistry, AtMostSevenOfOneTypeAndARefusedTypeLeavesItsNumberTaken) {
  TeamRegistry teams;
  for (int i = 0; i < 7; ++i)
    ASSERT_EQ(teams.request_uniform(0, "A", RobotType::kType0).team, Team::kLeft);
  const auto eighth = teams.request_uniform(0, "A", RobotType::kType0);
  EXPECT_EQ(eighth.team, Team::kNone);
  EXPECT_NE(eighth.error.find("already 7 robots of type 0"), std::string::npos) << eighth.error;
  EXPECT_TRUE(teams.occupied(Team::kLeft, 8)) << "InsertUnum came first: 8 stays taken";
  EXPECT_EQ(teams.type_count(Team::kLeft, RobotType::kType0), 7);
  EXPECT_EQ(teams.request_uniform(0, "A", RobotType::kType1).unum, 9);
}

TEST(TeamRegistry, AtMostNineInAnyTwoTypesWithTheNewOne) {
  TeamRegistry teams;
  for (int i = 0; i < 5; ++i)
    ASSERT_EQ(teams.request_uniform(0, "A", RobotType::kType0).team, Team::kLeft);
  for (int i = 0; i < 4; ++i)
    ASSERT_EQ(teams.request_uniform(0, "A", RobotType::kType1).team, Team::kLeft);
  const auto tenth = teams.request_uniform(0, "A", RobotType::kType1);
  EXPECT_EQ(tenth.team, Team::kNone);
  EXPECT_NE(tenth.error.find("more than 9 robots of two types"), std::string::npos)
      << tenth.error;
  EXPECT_EQ(teams.request_uniform(0, "A", RobotType::kType2).team, Team::kLeft);
}

TEST(TeamRegistry, ReleaseGivesTheNumberAndTheTypeBack) {
  TeamRegistry teams;
  ASSERT_EQ(teams.request_uniform(3, "A", RobotType::kType4).unum, 3);
  EXPECT_EQ(teams.type_count(Team::kLeft, RobotType::kType4), 1);
  teams.release(Team::kLeft, 3, RobotType::kType4);
  EXPECT_FALSE(teams.occupied(Team::kLeft, 3));
  EXPECT_EQ(teams.type_count(Team::kLeft, RobotType::kType4), 0);
  teams.release(Team::kNone, 0, RobotType::kType0);  // a team-less robot: nothing
}

TEST(TeamRegistry, DefaultPlacesWalkDownTheTouchLineFacingTheOtherGoal) {
  TeamRegistry teams;
  const auto a1 = teams.next_init_place(Team::kLeft);
  const auto a2 = teams.next_init_place(Team::kLeft);
  const auto b1 = teams.next_init_place(Team::kRight);
  EXPECT_EQ(a1.p_world_m, Eigen::Vector3d(-14.2f, 9.2f, 0.4f)) << "float, as the stock's";
  EXPECT_FLOAT_EQ(static_cast<float>(a2.p_world_m.y()), 9.2f - 1.2f);
  EXPECT_EQ(a1.yaw_rad, 0.0);
  EXPECT_EQ(b1.p_world_m, Eigen::Vector3d(14.2f, 9.2f, 0.4f));
  EXPECT_NEAR(b1.yaw_rad, std::numbers::pi, 1e-12);
  const auto none = teams.next_init_place(Team::kNone);
  EXPECT_EQ(none.p_world_m, Eigen::Vector3d(0, 0, 10));
  EXPECT_NEAR(none.yaw_rad, std::numbers::pi / 2, 1e-12) << "orientation 0: facing +y";
}

TEST(TeamRegistry, DefaultPlacesWrapBelowMinusTenMetresTowardsPlusXForBothTeams) {
  TeamRegistry teams;
  // y = 9.2 - 1.2 k stays >= -10 for k <= 16: the 17th place is the first of a new row.
  InitPlace left, right;
  for (int k = 0; k < 18; ++k) {
    left = teams.next_init_place(Team::kLeft);
    right = teams.next_init_place(Team::kRight);
  }
  EXPECT_NEAR(left.p_world_m.y(), 9.2, 1e-5);
  EXPECT_NEAR(left.p_world_m.x(), -14.2 + 0.8, 1e-5);
  EXPECT_NEAR(right.p_world_m.x(), 14.2 + 0.8, 1e-5) << "onto the goal line, as the stock";
}

}  // namespace
}  // namespace rc3d::sim::referee
