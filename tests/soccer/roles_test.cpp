// Role assignment: one on-ball player, the same from every player's view, stable
// under small changes, taken over when its player goes silent.
#include <gtest/gtest.h>

#include "rc3d/soccer/formation.hpp"
#include "rc3d/soccer/play_modes.hpp"
#include "rc3d/soccer/roles.hpp"

namespace rc3d::soccer {
namespace {

using Team = std::array<RoleAssigner::Candidate, 12>;

Team formation_team() {
  Team t{};
  for (int u = 1; u <= 11; ++u) t[static_cast<std::size_t>(u)] = {true, formation::home(u), false, false};
  return t;
}

TEST(Roles, TheClosestNonGoalieGoesAndTheNextSupports) {
  const Team t = formation_team();
  const RoleAssigner::Params p;
  const auto r = RoleAssigner::assign(t, formation::home(7) + Vec2(0.5, 0.0), p);
  ASSERT_TRUE(r.on_ball);
  EXPECT_EQ(*r.on_ball, 7);
  ASSERT_TRUE(r.supporter);
  EXPECT_NE(*r.supporter, 7);
  EXPECT_EQ(RoleAssigner::role_of(1, r, p), Role::kGoalie);
  // A ball at the goalie's feet is still a field player's.
  const auto g = RoleAssigner::assign(t, formation::home(1), p);
  ASSERT_TRUE(g.on_ball);
  EXPECT_NE(*g.on_ball, 1);
}

TEST(Roles, ExactlyOneOnBallPlayerForEveryBall) {
  const Team t = formation_team();
  const RoleAssigner::Params p;
  for (double x = -14; x <= 14; x += 1.0)
    for (double y = -9; y <= 9; y += 1.5) {
      const auto r = RoleAssigner::assign(t, {x, y}, p);
      int on_ball = 0;
      for (int u = 1; u <= 11; ++u) on_ball += RoleAssigner::role_of(u, r, p) == Role::kOnBall;
      EXPECT_EQ(on_ball, 1) << x << " " << y;
    }
}

TEST(Roles, TheOnBallPlayerKeepsItAgainstASlightlyCloserOne) {
  Team t{};
  t[2] = {true, {0.0, 1.0}, false, true};   // on the ball now
  t[3] = {true, {0.0, -0.8}, false, false};  // 0.2 m closer
  const RoleAssigner::Params p;
  EXPECT_EQ(*RoleAssigner::assign(t, {0, 0}, p).on_ball, 2);
  // Without the claim the closer one takes it, so the bonus is what keeps it.
  t[2].on_ball = false;
  EXPECT_EQ(*RoleAssigner::assign(t, {0, 0}, p).on_ball, 3);
  // Much closer: the role changes hands even against the claim.
  t[2].on_ball = true;
  t[3].position_m = {0.0, -0.1};
  t[2].position_m = {0.0, 3.0};
  EXPECT_EQ(*RoleAssigner::assign(t, {0, 0}, p).on_ball, 3);
}

TEST(Roles, AFallenPlayerLosesTheBallToAStandingOne) {
  Team t{};
  t[4] = {true, {0.3, 0.0}, true, false};
  t[5] = {true, {1.5, 0.0}, false, false};
  EXPECT_EQ(*RoleAssigner::assign(t, {0, 0}, {}).on_ball, 5);
}

TEST(Roles, ADeadPlayersRoleIsTakenOver) {
  Team t = formation_team();
  const Vec2 ball = formation::home(9);
  EXPECT_EQ(*RoleAssigner::assign(t, ball, {}).on_ball, 9);
  t[9].alive = false;
  const auto r = RoleAssigner::assign(t, ball, {});
  ASSERT_TRUE(r.on_ball);
  EXPECT_NE(*r.on_ball, 9);
}

TEST(Formation, KickOffPlacesAreInTheOwnHalfAndOutOfTheCircleButTheTakers) {
  for (int u = 1; u <= 11; ++u) {
    const Pose2 p = formation::kick_off_beam(u, false);
    EXPECT_LT(p.x_m, 0.0);
    EXPECT_GT(std::hypot(p.x_m, p.y_m), 2.0) << u;
    const Pose2 q = formation::kick_off_beam(u, true);
    EXPECT_LT(q.x_m, 0.0);
  }
  const Pose2 taker = formation::kick_off_beam(formation::kKickOffTaker, true);
  EXPECT_LT(std::hypot(taker.x_m, taker.y_m), 0.5);
}

TEST(Formation, OnlyTheGoalieStaysInTheOwnPenaltyArea) {
  for (int u = 2; u <= 11; ++u)
    for (double x = -15; x <= 15; x += 2.5)
      EXPECT_FALSE(in_own_penalty_area(formation::shifted(u, {x, 0.0}))) << u << " " << x;
}

TEST(PlayModes, SidesAreReadFromTheModeName) {
  using M = parser::PlayMode;
  const auto L = parser::TeamSide::kLeft, R = parser::TeamSide::kRight;
  EXPECT_EQ(situation(M::kKickOffLeft, L), Situation::kOurKickOff);
  EXPECT_EQ(situation(M::kKickOffLeft, R), Situation::kTheirKickOff);
  EXPECT_EQ(situation(M::kKickInRight, R), Situation::kOurSetPiece);
  EXPECT_EQ(situation(M::kCornerKickRight, L), Situation::kTheirSetPiece);
  EXPECT_EQ(situation(M::kOffsideLeft, L), Situation::kTheirSetPiece);
  EXPECT_EQ(situation(M::kGoalLeft, R), Situation::kBeamAndWait);
  EXPECT_EQ(situation(M::kGameOver, R), Situation::kStop);
  EXPECT_TRUE(we_scored(M::kGoalRight, R));
  EXPECT_FALSE(we_scored(M::kGoalRight, L));
}

}  // namespace
}  // namespace rc3d::soccer
