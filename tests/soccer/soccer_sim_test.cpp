// Soccer players on simserver-lite, in one process (in_process_match.hpp): the
// ball model against the ground truth while walking, a goal into an empty goal,
// the indirect kick-off, our kick-off and a kick-in of the right team each taken with
// one kick, one on-ball player in a team, and a dead teammate's role.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dribble_episode.hpp"
#include "in_process_match.hpp"

namespace rc3d::soccer::test {
namespace {

namespace server = sim::server;
using parser::PlayMode;

constexpr int kCyclesPerSecond = 50;

/// Every seat past its init and beam (BeforeKickOff).
void settle(InProcessMatch& m) { m.run_cycles(3 * kCyclesPerSecond); }

void play_on_with_ball_at(InProcessMatch& m, double x, double y) {
  m.trainer(server::trainer::KickOff{server::Team::kLeft});
  m.trainer(server::trainer::SetPlayMode{PlayMode::kPlayOn});
  m.trainer(server::trainer::Ball{Eigen::Vector3d(x, y, nao::Ball::kRadius_m),
                                  Eigen::Vector3d::Zero()});
}

TEST(SoccerSim, BallModelWithinFifteenCentimetresRmsWhileWalking) {
  InProcessMatch m(7);
  auto& seat = m.add_player("rc3d", 9);
  settle(m);
  play_on_with_ball_at(m, 1.5, -4.0);
  double sum_sq = 0.0;
  int n = 0, walking = 0;
  for (int c = 0; c < 25 * kCyclesPerSecond; ++c) {
    m.step();
    const BallModel::Output& b = seat.behaviour->ball();
    const Pose2 me = m.truth(seat);
    const Eigen::Vector3d ball = m.ball_world_m();
    const double range = std::hypot(ball.x() - me.x_m, ball.y() - me.y_m);
    // Tracking: an own sighting within the stale time (the trainer moves the ball
    // at the start, unseen until the player looks).
    if (!b.known || b.from_teammate || b.age_s > BallModel::Params{}.stale_s || range > 5.0)
      continue;
    sum_sq += (b.position_m - Vec2(ball.x(), ball.y())).squaredNorm();
    ++n;
    walking += seat.behaviour->role() == Role::kOnBall;
  }
  ASSERT_GT(n, 10 * kCyclesPerSecond) << "the ball was within 5 m too rarely";
  EXPECT_GT(walking, n / 2) << "the player did not go for the ball";
  const double rms = std::sqrt(sum_sq / n);
  RecordProperty("ball_rms_m", std::to_string(rms));
  EXPECT_LE(rms, 0.15) << "over " << n << " cycles";
}

TEST(SoccerSim, OnePlayerDribblesIntoAnEmptyGoal) {
  InProcessMatch m(3);
  m.add_player("rc3d", 11);
  settle(m);
  play_on_with_ball_at(m, 8.0, 0.5);
  int c = 0;
  for (; c < 90 * kCyclesPerSecond && m.sim().game().score_left() == 0; ++c) m.step();
  EXPECT_EQ(m.sim().game().score_left(), 1) << "no goal in 90 s; ball at " << m.ball_world_m().transpose();
  EXPECT_EQ(m.sim().game().score_right(), 0);
}

TEST(SoccerSim, AnUnopposedDribbleFromTheCentreScoresWithinFiftySeconds) {
  // The dribble benchmark's episode (./run experiment dribble): the ball at the
  // centre spot, the player 0.6 m behind it. A dribble that lines up again after
  // every touch (0.5 m/s, lined up within 6 cm) took 71 s on this seed (46-76 s on
  // seeds 1-10); the pursuit of the ball along its line to the goal, 36 s.
  DribbleEpisodeOptions o;
  o.seed = 3;
  o.spot = dribble_spots()[0];
  o.timeout_s = 50.0;
  const DribbleEpisodeResult r = run_dribble_episode(o);
  RecordProperty("time_s", std::to_string(r.time_s));
  EXPECT_TRUE(r.goal) << r.end << " after " << r.time_s << " s, ball at " << r.ball_end_m.transpose();
  EXPECT_EQ(r.falls, 0);
}

TEST(SoccerSim, OurKickOffTakesTheBallSidewaysOutOfTheCircleFirst) {
  InProcessMatch m(5);
  m.add_player("rc3d", 11);
  settle(m);
  m.trainer(server::trainer::KickOff{server::Team::kLeft});
  std::optional<Eigen::Vector3d> left_circle_at;
  for (int c = 0; c < 40 * kCyclesPerSecond && !left_circle_at; ++c) {
    m.step();
    const Eigen::Vector3d b = m.ball_world_m();
    if (std::hypot(b.x(), b.y()) > nao::Field::kCentreCircleRadius_m) left_circle_at = b;
  }
  ASSERT_TRUE(left_circle_at) << "the ball never left the centre circle";
  // Out of the side of the circle, not toward the goal: no direct score.
  EXPECT_GT(std::abs(std::atan2(left_circle_at->y(), left_circle_at->x())), 0.6)
      << left_circle_at->transpose();
  EXPECT_EQ(m.sim().game().score_left(), 0);
}

/// Runs until the play mode is `done` or `cycles` pass; every mode seen on the way.
std::vector<PlayMode> run_until(InProcessMatch& m, PlayMode done, int cycles) {
  std::vector<PlayMode> seen;
  for (int c = 0; c < cycles; ++c) {
    m.step();
    const PlayMode now = m.sim().game().play_mode();
    if (seen.empty() || seen.back() != now) seen.push_back(now);
    if (now == done) break;
  }
  return seen;
}

bool contains(const std::vector<PlayMode>& modes, PlayMode mode) {
  return std::find(modes.begin(), modes.end(), mode) != modes.end();
}

TEST(SoccerSim, OurKickOffIsOneKickAndTheTakerLeavesTheBallToATeammate) {
  InProcessMatch m(5);
  auto& taker = m.add_player("rc3d", 11);
  m.add_player("rc3d", 10);
  settle(m);
  m.trainer(server::trainer::KickOff{server::Team::kLeft});
  // The kick starts play; a dribble's second touch would give them a free kick.
  const auto modes = run_until(m, PlayMode::kFreeKickRight, 30 * kCyclesPerSecond);
  EXPECT_TRUE(contains(modes, PlayMode::kPlayOn)) << "the kick-off was never taken";
  EXPECT_FALSE(contains(modes, PlayMode::kFreeKickRight)) << "the taker touched the ball twice";
  EXPECT_GE(taker.behaviour->kicks(), 1) << "the kick-off was not a kick";
  EXPECT_EQ(m.sim().game().score_left(), 0);
}

TEST(SoccerSim, AKickInOfTheRightTeamIsTakenByTheRightTeam) {
  InProcessMatch m(9);
  m.add_player("left", 1);  // the left team: a goalie far away
  m.add_player("rc3d", 7);  // the right team (the second to init)
  m.add_player("rc3d", 8);
  settle(m);
  // The ball at the touch line in the right team's half (its frame: x = 3 m,
  // y = 9.9 m), seen for a while in play; then the kick-in is theirs.
  play_on_with_ball_at(m, -3.0, -9.9);
  // Number 8 near it (its frame: 1.8 m from the ball), so that the kick-in is taken
  // before the referee's drop ball.
  m.trainer(server::trainer::Agent{{8, server::Team::kRight}, Eigen::Vector3d(-1.5, -8.8, 0.36),
                                   std::nullopt, std::nullopt});
  m.run_cycles(2 * kCyclesPerSecond);
  m.trainer(server::trainer::SetPlayMode{PlayMode::kKickInRight});
  m.run_cycles(2);
  ASSERT_EQ(m.sim().game().play_mode(), PlayMode::kKickInRight);
  // Taken (PlayOn by a touch) before the referee's drop ball at 15 s: the left
  // team's goalie is 17 m away, so the touch was the right team's.
  const auto modes = run_until(m, PlayMode::kPlayOn, 14 * kCyclesPerSecond);
  ASSERT_EQ(modes.back(), PlayMode::kPlayOn) << "the kick-in was not taken in 14 s";
  EXPECT_FALSE(contains(modes, PlayMode::kFreeKickLeft));
  // A second touch by the taker before anyone else's would be their free kick.
  const auto after = run_until(m, PlayMode::kFreeKickLeft, 10 * kCyclesPerSecond);
  EXPECT_FALSE(contains(after, PlayMode::kFreeKickLeft)) << "the taker touched the ball twice";
}

TEST(SoccerSim, ElevenAgainstElevenForSixtySecondsWithoutIllegalDefence) {
  InProcessMatch m(17);
  for (const char* team : {"rc3d", "other"})
    for (int u = 1; u <= formation::kPlayers; ++u) m.add_player(team, u);
  settle(m);
  m.trainer(server::trainer::KickOff{server::Team::kLeft});
  m.run_cycles(60 * kCyclesPerSecond);
  int illegal_defence = 0, charging = 0;
  for (const sim::referee::FoulRecord& f : m.sim().referee.fouls()) {
    illegal_defence += f.type == sim::referee::FoulType::kIllegalDefence;
    charging += f.type == sim::referee::FoulType::kCharging;
  }
  RecordProperty("charging_records", std::to_string(charging));
  // No fourth defender in the own penalty area, for either team.
  EXPECT_EQ(illegal_defence, 0);
  EXPECT_NE(m.sim().game().play_mode(), PlayMode::kKickOffLeft) << "the kick-off was never taken";
}

/// How many of a team's seats claim the ball now.
int on_ball_count(InProcessMatch& m) {
  int n = 0;
  for (auto& s : m.seats()) n += s.behaviour->role() == Role::kOnBall;
  return n;
}

TEST(SoccerSim, ATeamSendsOnePlayerToTheBallAndAnotherTakesOverWhenItDies) {
  InProcessMatch m(11);
  for (int u : {1, 6, 7, 8}) m.add_player("rc3d", u);
  settle(m);
  play_on_with_ball_at(m, -2.0, 0.5);
  int two = 0, cycles = 0;
  std::optional<int> holder;
  for (int c = 0; c < 12 * kCyclesPerSecond; ++c) {
    m.step();
    if (c < 2 * kCyclesPerSecond) continue;  // the radio's first round
    ++cycles;
    two += on_ball_count(m) > 1;
    for (auto& s : m.seats())
      if (s.behaviour->role() == Role::kOnBall) holder = s.unum;
  }
  EXPECT_LE(two, cycles / 50) << "two players on the ball in " << two << " of " << cycles;
  ASSERT_TRUE(holder);
  // Kill the on-ball player: a teammate notices the silence and takes the ball.
  m.trainer(server::trainer::Kill{{*holder, server::Team::kLeft}});
  bool taken = false;
  for (int c = 0; c < 6 * kCyclesPerSecond && !taken; ++c) {
    m.step();
    for (auto& s : m.seats())
      if (s.unum != *holder && s.behaviour->role() == Role::kOnBall) taken = true;
  }
  EXPECT_TRUE(taken) << "no one took over from number " << *holder;
  for (auto& s : m.seats())
    if (s.unum != *holder) {
      EXPECT_GT(s.behaviour->team().accepted(), 10) << s.unum;
    }
}

}  // namespace
}  // namespace rc3d::soccer::test
