// MatchState: the stock GameStateAspect's float clock, mode times and kick-off side. The
// increment counts below come from the stock arithmetic (float += 0.02f) replayed in a
// separate C program: a double clock gives 15000, 50, 750 and 150 instead.
#include <gtest/gtest.h>

#include "rc3d/sim/referee/match_state.hpp"

namespace rc3d::sim::referee {
namespace {

constexpr float kStep = 0.02f;

/// Increments after a mode change at game time `start_increments` · 0.02f until
/// `done(mode time)`.
template <typename Done>
int increments_until(int start_increments, PlayMode mode, Done done) {
  MatchState s;
  s.set_play_mode(PlayMode::kPlayOn);
  for (int k = 0; k < start_increments; ++k) s.update_time(kStep);
  s.set_play_mode(mode);
  int n = 0;
  while (!done(s.mode_time_s())) {
    s.update_time(kStep);
    ++n;
  }
  return n;
}

TEST(MatchState, ClockStandsBeforeKickOffAndInGameOver) {
  MatchState s;
  for (int k = 0; k < 10; ++k) s.update_time(kStep);
  EXPECT_EQ(s.time_s(), 0.0f);
  EXPECT_NEAR(s.mode_time_s(), 0.2f, 1e-6) << "BeforeKickOff's own lead time";
  s.set_play_mode(PlayMode::kKickOffLeft);
  EXPECT_EQ(s.mode_time_s(), 0.0f);
  s.update_time(kStep);
  EXPECT_EQ(s.time_s(), kStep);
  s.set_play_mode(PlayMode::kGameOver);
  s.update_time(kStep);
  EXPECT_EQ(s.time_s(), kStep);
  EXPECT_EQ(s.mode_time_s(), kStep);
}

TEST(MatchState, TheSameModeAgainDoesNotRestartItsTime) {
  MatchState s;
  s.set_play_mode(PlayMode::kPlayOn);
  s.update_time(kStep);
  s.update_time(kStep);
  s.set_play_mode(PlayMode::kPlayOn);
  EXPECT_EQ(s.mode_time_s(), kStep + kStep);
  s.set_time(100.0f);  // the trainer's (time): the mode's start stays
  EXPECT_FLOAT_EQ(s.mode_time_s(), 100.0f);
}

TEST(MatchState, FloatClockReachesHalfTimeAfter15001Increments) {
  MatchState s;
  s.set_play_mode(PlayMode::kPlayOn);
  int n = 0;
  while (!(s.time_s() >= 300.0f)) {
    s.update_time(kStep);
    ++n;
  }
  EXPECT_EQ(n, 15001);
  EXPECT_FLOAT_EQ(s.time_s(), 300.013672f);
}

TEST(MatchState, PauseLengthsDependOnWhenTheModeBegan) {
  const auto pause_over = [](float t) { return !(t < 1.0f); };
  EXPECT_EQ(increments_until(0, PlayMode::kKickInLeft, pause_over), 51);
  EXPECT_EQ(increments_until(1000, PlayMode::kKickInLeft, pause_over), 50);
  const auto drop = [](float t) { return t > 15.0f; };
  EXPECT_EQ(increments_until(0, PlayMode::kKickOffLeft, drop), 750);
  EXPECT_EQ(increments_until(5000, PlayMode::kKickOffLeft, drop), 751);
  const auto goal_pause_over = [](float t) { return !(t < 3.0f); };
  EXPECT_EQ(increments_until(0, PlayMode::kGoalLeft, goal_pause_over), 151);
  EXPECT_EQ(increments_until(1000, PlayMode::kGoalLeft, goal_pause_over), 150);
}

TEST(MatchState, KickOffNoneTakesTheStoredTeamOnTheFirstKickOffOfAnyKindInAHalf) {
  MatchState s;
  s.kick_off(Team::kNone, Team::kRight);
  EXPECT_EQ(s.play_mode(), PlayMode::kKickOffLeft) << "half 1: the stored team, Left";
  s.kick_off(Team::kNone, Team::kRight);
  EXPECT_EQ(s.play_mode(), PlayMode::kKickOffRight) << "later in the half: the coin";
  s.set_half(2);
  s.kick_off(Team::kLeft, Team::kRight);  // explicit: marks the half as used
  s.kick_off(Team::kNone, Team::kLeft);
  EXPECT_EQ(s.play_mode(), PlayMode::kKickOffLeft) << "the coin, not the stored Right";
  MatchState fresh;
  fresh.set_half(2);
  fresh.kick_off(Team::kNone, Team::kLeft);
  EXPECT_EQ(fresh.play_mode(), PlayMode::kKickOffLeft) << "nothing used the store in half 1";
  MatchState halves;
  halves.kick_off(Team::kNone, Team::kLeft);
  halves.set_half(2);
  halves.kick_off(Team::kNone, Team::kLeft);
  EXPECT_EQ(halves.play_mode(), PlayMode::kKickOffRight) << "half 2: the other team";
  MatchState coin_toss(true);
  coin_toss.kick_off(Team::kNone, Team::kRight);
  EXPECT_EQ(coin_toss.play_mode(), PlayMode::kKickOffRight) << "CoinTossForKickOff on";
}

TEST(MatchState, PassModeTimesOfNoTeamReadZeroAndWriteNothing) {
  MatchState s;
  EXPECT_EQ(s.last_time_in_pass_mode_s(Team::kLeft), -1000.0f);
  EXPECT_EQ(s.last_time_in_pass_mode_s(Team::kNone), 0.0f);
  s.set_last_time_in_pass_mode_s(Team::kNone, 5.0f);
  s.set_pass_mode_cleared_to_score(Team::kNone, true);
  EXPECT_FALSE(s.pass_mode_cleared_to_score(Team::kNone));
  s.score(Team::kNone);
  EXPECT_EQ(s.score_left() + s.score_right(), 0);
  s.score(Team::kRight);
  EXPECT_EQ(s.score_right(), 1);
}

}  // namespace
}  // namespace rc3d::sim::referee
