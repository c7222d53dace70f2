// Goals and the ball leaving the field (SoccerRuleAspect::CheckGoal and
// CheckBallLeftField, docs/referee.md §3.8, §3.9), checked in PlayOn and pass mode.
#include "referee_impl.hpp"

#include <cmath>

namespace rc3d::sim::referee {

bool Referee::Impl::check_goal(Pitch& p) {
  Team goal = ball.goal;
  if (goal == Team::kNone) {
    // The sensor boxes can miss a fast ball: the analytic test asks whether the ball,
    // beyond the goal line by more than a radius, crossed the goal mouth on its way.
    const salt::Vec3f b = p.ball_body();
    const float past_line = std::fabs(b.x) - goal_ball_line_x;
    if (past_line < 0) return false;
    salt::Vec3f v = p.ball_velocity();
    // Inside the field one second ago (the step is far below a second).
    if (std::fabs(b.x - v.x) > goal_ball_line_x) return false;
    v = v.normalized();
    const float dist = past_line / v.x;
    const salt::Vec3f cross = b - v * dist;
    if (!(std::fabs(cross.y) < params.goal_width_m / 2.0 && cross.z < params.goal_height_m))
      return false;
    goal = b.x < 0 ? Team::kLeft : Team::kRight;
  }
  // The kick-off team scored before the ball was played on.
  if (!allow_kick_off_team_to_score) {
    const Agent* taker = last_kick_off_taker ? p.find(*last_kick_off_taker) : nullptr;
    if (taker == nullptr) {
      p.log("referee: the kick-off taker has left");
    } else if (goal != taker->team) {
      punish_indirect_kick_goal(p, *taker, goal);
      return true;
    }
  }
  // Straight from an indirect kick, or an own goal straight from a direct one.
  if (was_last_kick_from_free_kick(p)) {
    const Agent* kicker = last_toucher(p);
    if (kicker != nullptr && (indirect_kick || kicker->team == goal) && p.agent_count() > 2) {
      punish_indirect_kick_goal(p, *kicker, goal);
      return true;
    }
  }
  // A team may not score in the 10 s after its pass mode unless it was cleared.
  const Team scorer = opponent(goal);
  if (state.time_s() - state.last_time_in_pass_mode_s(scorer) <
          params.pass_mode_score_wait_time_s &&
      !state.pass_mode_cleared_to_score(scorer)) {
    award_goal_kick(p, goal);
    return true;
  }
  state.score(scorer);
  state.set_play_mode(goal == Team::kLeft ? PlayMode::kGoalRight : PlayMode::kGoalLeft);
  return true;
}

bool Referee::Impl::check_ball_left_field(Pitch& p) {
  if (ball.on_field) {
    free_kick_pos = ball.last_valid;
    free_kick_pos.z = params.ball_radius_m;
    return false;
  }
  // Nobody ever touched it (or the last toucher left): nothing happens.
  const Agent* toucher = last_toucher(p);
  if (toucher == nullptr) return true;
  const salt::Vec3f b = p.ball_body();
  const bool last_touch_left = toucher->team == Team::kLeft;
  const bool ball_left = b.x < 0;
  if (std::fabs(b.x) >= params.field_length_m / 2) {
    if (last_touch_left && !ball_left)
      award_goal_kick(p, Team::kRight);
    else if (!last_touch_left && ball_left)
      award_goal_kick(p, Team::kLeft);
    else if (last_touch_left && ball_left)
      award_corner_kick(p, Team::kRight);
    else
      award_corner_kick(p, Team::kLeft);
  } else if (std::fabs(b.y) >= params.field_width_m / 2) {
    award_kick_in(p, opponent(toucher->team));
  } else {
    // Off by the ball state's test but inside by this one (a teleport): put it back.
    move_ball(p, ball.last_valid);
    return false;
  }
  return true;
}

}  // namespace rc3d::sim::referee
