// The kick rules (docs/referee.md §4.1): the kick-off team may not score before the
// ball was played on, goals from indirect kicks (and own goals from direct ones) do not
// count, and the taker of a kick may not touch the ball again before someone else.
#include "referee_impl.hpp"

namespace rc3d::sim::referee {

void Referee::Impl::reset_kick_checks() {
  // The taker itself is kept: WasLastKickFromFreeKick still knows its kick.
  check_free_kick_taker = false;
  indirect_kick = false;
  state.set_last_time_in_pass_mode_s(Team::kLeft, -1000.0f);
  state.set_last_time_in_pass_mode_s(Team::kRight, -1000.0f);
}

void Referee::Impl::set_kick_taken(float time_s, RobotId agent, bool indirect) {
  check_free_kick_taker = true;
  last_free_kick_time_s = time_s;
  last_free_kick_taker = agent;
  indirect_kick = indirect;
}

void Referee::Impl::update_kick_off_scoring_ban(Pitch& p) {
  const Agent* taker = last_kick_off_taker ? p.find(*last_kick_off_taker) : nullptr;
  if (taker == nullptr) {
    p.log("referee: the kick-off taker has left; its team's scoring ban stays");
    return;
  }
  // Lifted by a touch of the other team, or a touch of the kick-off team with the ball
  // outside the centre circle, in this step.
  const bool by_kicking_team = touched_by(taker->team);
  const bool by_other_team = touched_by(opponent(taker->team));
  const bool outside_circle = p.ball_body().xy().length() > params.free_kick_distance_m;
  allow_kick_off_team_to_score = by_other_team || (by_kicking_team && outside_circle);
}

bool Referee::Impl::was_last_kick_from_free_kick(Pitch& p) {
  if (!last_free_kick_taker || !ball.last_toucher) return false;
  const Agent* kicker = p.find(*ball.last_toucher);
  const Agent* taker = p.find(*last_free_kick_taker);
  if (kicker == nullptr || taker == nullptr) {
    p.log("referee: the kick taker or the last toucher has left");
    return false;
  }
  // A kick takes some time: touches within 0.1 s of the kick are the same kick.
  const float since_kick = ball.last_touch_time_s - last_free_kick_time_s;
  return since_kick < 0.1 && kicker->unum == taker->unum && kicker->team == taker->team;
}

bool Referee::Impl::check_free_kick_taker_foul(Pitch& p) {
  if (!check_free_kick_taker || !last_free_kick_taker) return false;
  if (was_last_kick_from_free_kick(p)) return false;
  // The first touch after the kick: the check ends here, whoever it was.
  check_free_kick_taker = false;
  indirect_kick = false;
  const Agent* kicker = last_toucher(p);
  const Agent* taker = p.find(*last_free_kick_taker);
  if (kicker == nullptr || taker == nullptr) {
    p.log("referee: the kick taker or the last toucher has left");
    return false;
  }
  if (kicker->unum != taker->unum || kicker->team != taker->team) return false;
  // The taker touched it again first: indirect free kick for the other team.
  award_free_kick(p, opponent(taker->team), true);
  return true;
}

void Referee::Impl::punish_indirect_kick_goal(Pitch& p, const Agent& agent, Team scored_on) {
  indirect_kick = false;
  if (agent.team == scored_on)
    award_corner_kick(p, opponent(agent.team));  // own goal from the kick
  else
    award_goal_kick(p, scored_on);
}

}  // namespace rc3d::sim::referee
