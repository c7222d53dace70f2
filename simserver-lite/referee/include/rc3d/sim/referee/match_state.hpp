#pragma once
// The game state of the stock server's GameStateAspect: the game clock (a float that
// adds the float step in every mode but BeforeKickOff and GameOver), the play mode and
// when it changed, scores, half, the paused flag, the kick-off side of a new half and the
// pass-mode times. All times are float seconds, as the stock's TTime, so that every
// comparison lands on the stock's cycle (docs/referee.md §2.2, §2.4).

#include "rc3d/parser/perception.hpp"
#include "rc3d/sim/placement.hpp"

#include <array>

namespace rc3d::sim::referee {

using PlayMode = parser::PlayMode;
using Team = TeamSide;

/// The other team; kNone stays kNone (SoccerBase::OpponentTeam).
Team opponent(Team team);

class MatchState {
 public:
  /// CoinTossForKickOff: false (stock) stores the left team as the first `kickOff
  /// None` team; true leaves every such kick-off to the coin.
  explicit MatchState(bool coin_toss_for_kick_off = false)
      : next_half_kick_off_(coin_toss_for_kick_off ? Team::kNone : Team::kLeft) {}

  /// The clock: mode time of BeforeKickOff and GameOver grows, the game time stands
  /// still there; every other mode adds `dt_s` to the game time.
  void update_time(float dt_s);

  /// A new mode restarts the mode time; the current mode again changes nothing.
  void set_play_mode(PlayMode mode);
  /// GameStateAspect::KickOff: `team` kNone takes `coin` (the caller's draw), unless
  /// no kick-off of any kind happened in this half yet and a next-half team is
  /// stored: that team then kicks off and the store turns to its opponent.
  void kick_off(Team team, Team coin);
  /// Trainer (time t): the game time only, the mode's start stays (mode time jumps).
  void set_time(float game_time_s) { time_s_ = game_time_s; }
  void set_score(int left, int right) {
    score_[0] = left;
    score_[1] = right;
  }
  void score(Team team);
  void set_half(int half) { half_ = half; }
  void set_paused(bool paused) { paused_ = paused; }

  PlayMode play_mode() const { return mode_; }
  float time_s() const { return time_s_; }
  /// The stock's float game time as a double (what GS and the monitor print).
  double game_time_s() const { return time_s_; }
  float mode_time_s() const;
  float last_mode_change_s() const { return last_mode_change_s_; }
  int score_left() const { return score_[0]; }
  int score_right() const { return score_[1]; }
  int half() const { return half_; }
  /// Fouls and self collisions are judged only while this is false.
  bool paused() const { return paused_; }

  // Pass mode (docs/referee.md §4.7); kNone reads 0 / false and writes nothing.
  float last_time_in_pass_mode_s(Team team) const;
  void set_last_time_in_pass_mode_s(Team team, float time_s);
  bool pass_mode_cleared_to_score(Team team) const;
  void set_pass_mode_cleared_to_score(Team team, bool cleared);

 private:
  static int slot(Team team) { return team == Team::kLeft ? 0 : team == Team::kRight ? 1 : -1; }

  PlayMode mode_ = PlayMode::kBeforeKickOff;
  float time_s_ = 0.0f;
  float lead_time_s_ = 0.0f;    ///< mode time of BeforeKickOff
  float follow_time_s_ = 0.0f;  ///< mode time of GameOver
  float last_mode_change_s_ = 0.0f;
  std::array<int, 2> score_{0, 0};
  int half_ = 1;
  int last_kick_off_half_ = 0;  ///< 0 = no kick-off yet
  Team next_half_kick_off_;
  bool paused_ = true;
  std::array<float, 2> last_time_in_pass_mode_s_{-1000.0f, -1000.0f};
  std::array<bool, 2> pass_mode_cleared_to_score_{false, false};
};

}  // namespace rc3d::sim::referee
