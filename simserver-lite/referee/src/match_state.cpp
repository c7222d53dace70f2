// GameStateAspect's clock, play mode and kick-off side (docs/referee.md §2.2, §2.5).
#include "rc3d/sim/referee/match_state.hpp"

namespace rc3d::sim::referee {

Team opponent(Team team) {
  if (team == Team::kLeft) return Team::kRight;
  if (team == Team::kRight) return Team::kLeft;
  return Team::kNone;
}

void MatchState::update_time(float dt_s) {
  switch (mode_) {
    case PlayMode::kBeforeKickOff:
      lead_time_s_ += dt_s;
      break;
    case PlayMode::kGameOver:
      follow_time_s_ += dt_s;
      break;
    default:
      time_s_ += dt_s;
      break;
  }
}

void MatchState::set_play_mode(PlayMode mode) {
  if (mode == mode_) return;
  mode_ = mode;
  last_mode_change_s_ = time_s_;
  lead_time_s_ = 0.0f;
  follow_time_s_ = 0.0f;
}

void MatchState::kick_off(Team team, Team coin) {
  if (team == Team::kNone) {
    team = coin == Team::kRight ? Team::kRight : Team::kLeft;
    if (half_ != last_kick_off_half_) {
      if (next_half_kick_off_ != Team::kNone) team = next_half_kick_off_;
      // ChangeSidesInSecondHalf is off: the other team kicks off the next half.
      next_half_kick_off_ = opponent(team);
    }
  }
  set_play_mode(team == Team::kLeft ? PlayMode::kKickOffLeft : PlayMode::kKickOffRight);
  last_kick_off_half_ = half_;
}

float MatchState::mode_time_s() const {
  switch (mode_) {
    case PlayMode::kBeforeKickOff:
      return lead_time_s_;
    case PlayMode::kGameOver:
      return follow_time_s_;
    default:
      return time_s_ - last_mode_change_s_;
  }
}

void MatchState::score(Team team) {
  const int i = slot(team);
  if (i >= 0) ++score_[static_cast<std::size_t>(i)];
}

float MatchState::last_time_in_pass_mode_s(Team team) const {
  const int i = slot(team);
  return i < 0 ? 0.0f : last_time_in_pass_mode_s_[static_cast<std::size_t>(i)];
}

void MatchState::set_last_time_in_pass_mode_s(Team team, float time_s) {
  const int i = slot(team);
  if (i >= 0) last_time_in_pass_mode_s_[static_cast<std::size_t>(i)] = time_s;
}

bool MatchState::pass_mode_cleared_to_score(Team team) const {
  const int i = slot(team);
  return i >= 0 && pass_mode_cleared_to_score_[static_cast<std::size_t>(i)];
}

void MatchState::set_pass_mode_cleared_to_score(Team team, bool cleared) {
  const int i = slot(team);
  if (i >= 0) pass_mode_cleared_to_score_[static_cast<std::size_t>(i)] = cleared;
}

}  // namespace rc3d::sim::referee
