// The play modes' rules (SoccerRuleAspect::Update<Mode>, CheckTime and the Award
// functions; docs/referee.md §2.5, §3.5-§3.14): every mode's update in the stock's
// order, with the stock's float time comparisons.
#include "referee_impl.hpp"

namespace rc3d::sim::referee {

void Referee::Impl::check_time(Pitch&) {
  const float now = state.time_s();
  if (state.half() == 1 && now >= params.half_time_s) {
    if (params.single_half_time) {
      state.set_play_mode(PlayMode::kGameOver);
    } else {
      // Sides stay: ChangeSidesInSecondHalf is off in the stock configuration.
      state.set_play_mode(PlayMode::kBeforeKickOff);
      state.set_half(2);
    }
  } else if (state.half() == 2 && now >= 2 * params.half_time_s) {
    state.set_play_mode(PlayMode::kGameOver);
  }
}

void Referee::Impl::update_mode(Pitch& p) {
  switch (state.play_mode()) {
    case PlayMode::kBeforeKickOff:
      return update_before_kick_off(p);
    case PlayMode::kPlayOn:
      return update_play_on(p);
    case PlayMode::kKickOffLeft:
      return update_kick_off(p, Team::kLeft);
    case PlayMode::kKickOffRight:
      return update_kick_off(p, Team::kRight);
    case PlayMode::kFreeKickLeft:
      return update_free_kick(p, Team::kLeft, true);
    case PlayMode::kFreeKickRight:
      return update_free_kick(p, Team::kRight, true);
    case PlayMode::kDirectFreeKickLeft:
      return update_free_kick(p, Team::kLeft, false);
    case PlayMode::kDirectFreeKickRight:
      return update_free_kick(p, Team::kRight, false);
    case PlayMode::kKickInLeft:
      return update_kick_in(p, Team::kLeft);
    case PlayMode::kKickInRight:
      return update_kick_in(p, Team::kRight);
    case PlayMode::kGoalKickLeft:
      return update_goal_kick(p, Team::kLeft);
    case PlayMode::kGoalKickRight:
      return update_goal_kick(p, Team::kRight);
    case PlayMode::kCornerKickLeft:
      return update_corner_kick(p, Team::kLeft);
    case PlayMode::kCornerKickRight:
      return update_corner_kick(p, Team::kRight);
    case PlayMode::kPassLeft:
      return update_pass_mode(p, Team::kLeft);
    case PlayMode::kPassRight:
      return update_pass_mode(p, Team::kRight);
    case PlayMode::kGoalLeft:
      clear_before_kick_off(p, Team::kRight);
      return update_goal(p);
    case PlayMode::kGoalRight:
      clear_before_kick_off(p, Team::kLeft);
      return update_goal(p);
    case PlayMode::kGameOver:
      return update_game_over();
    default:
      // offside_left/right: the stock's UpdateOffside does nothing.
      return;
  }
}

void Referee::Impl::update_before_kick_off(Pitch& p) {
  // Nothing happens before an agent is connected (a body is not needed).
  if (p.agent_count() == 0) return;
  move_ball(p, {0.0f, 0.0f, params.ball_radius_m});
  state.set_paused(true);
  if (params.start_any_field_position) return;
  if (rand.next() % 2 == 0) {
    clear_box(p, right_half, params.free_kick_move_dist_m, Team::kLeft);
    clear_box(p, left_half, params.free_kick_move_dist_m, Team::kRight);
  } else {
    clear_box(p, left_half, params.free_kick_move_dist_m, Team::kRight);
    clear_box(p, right_half, params.free_kick_move_dist_m, Team::kLeft);
  }
}

void Referee::Impl::update_kick_off(Pitch& p, Team team) {
  state.set_paused(false);
  reset_kick_checks();
  allow_kick_off_team_to_score = true;
  clear_before_kick_off(p, team);
  // Nobody touched the ball for RuleDropBallTime: dropped where it is.
  if (drop_ball_due()) {
    drop_ball(p, p.ball_body());
    return;
  }
  // The first touch after the kick-off, by anyone, starts play; with more than two
  // agents that touch is the indirect kick-off whose team may not score at once.
  if (!ball.last_toucher || !(ball.last_touch_time_s > state.last_mode_change_s())) return;
  if (p.agent_count() > 2) {
    set_kick_taken(ball.last_touch_time_s, *ball.last_toucher, true);
    last_kick_off_taker = ball.last_toucher;
    allow_kick_off_team_to_score = false;
  }
  state.set_play_mode(PlayMode::kPlayOn);
}

bool Referee::Impl::in_kick_pause() {
  state.set_paused(false);
  // During the pause nothing is placed and nobody is cleared.
  if (!(state.mode_time_s() < params.kick_in_pause_time_s)) return false;
  repel_players_for_kick = true;
  return true;
}

bool Referee::Impl::drop_ball_due() const {
  return params.drop_ball_time_s > 0 && state.mode_time_s() > params.drop_ball_time_s;
}

bool Referee::Impl::kick_taken() const {
  return ball.last_toucher &&
         ball.last_touch_time_s >
             state.last_mode_change_s() + params.kick_in_pause_time_s + 0.03 &&
         !repel_players_for_kick;
}

void Referee::Impl::take_or_hold_kick(Pitch& p, Team team, bool indirect, bool wait_for_toucher) {
  clear_circle(p, free_kick_pos, params.free_kick_distance_m, params.free_kick_move_dist_m,
               opponent(team));
  if (drop_ball_due()) {
    drop_ball(p, free_kick_pos);
    return;
  }
  if (wait_for_toucher && !ball.last_toucher) return;
  // A touch later than the pause (+ 0.03 s), by anyone, takes the kick; until then the
  // takers are repelled once and the ball is held on the spot.
  if (kick_taken()) {
    set_kick_taken(ball.last_touch_time_s, *ball.last_toucher, indirect);
    state.set_play_mode(PlayMode::kPlayOn);
  } else {
    repel_for_kick(p, team);
    move_ball(p, free_kick_pos);
  }
}

void Referee::Impl::update_kick_in(Pitch& p, Team team) {
  if (in_kick_pause()) return;
  reset_kick_checks();
  take_or_hold_kick(p, team, true, false);
}

void Referee::Impl::update_free_kick(Pitch& p, Team team, bool indirect) {
  if (in_kick_pause()) return;
  reset_kick_checks();
  // A free kick inside a penalty area is taken from the area's corner.
  move_out_of_penalty_areas(free_kick_pos);
  take_or_hold_kick(p, team, indirect, false);
}

void Referee::Impl::update_goal_kick(Pitch& p, Team team) {
  if (in_kick_pause()) return;
  reset_kick_checks();
  clear_box(p, own_area(team), params.free_kick_move_dist_m, opponent(team));
  if (drop_ball_due()) {
    drop_ball(p, free_kick_pos);
    return;
  }
  if (!ball.last_toucher) return;
  if (!kick_taken()) {
    // Not touched yet: the ball waits on the spot.
    repel_for_kick(p, team);
    move_ball(p, free_kick_pos);
    return;
  }
  // Touched: play goes on once the ball has left the area (strictly beyond its lines,
  // or off the field); until then the ball rolls free inside it.
  const salt::Vec2f b = p.ball_body().xy();
  const salt::Box2f& area = own_area(team);
  if (area.contains(b)) return;
  const bool beyond = team == Team::kRight
                          ? (b.x < area.min.x || b.y < area.min.y || b.y > area.max.y)
                          : (b.x > area.max.x || b.y < area.min.y || b.y > area.max.y);
  if (!ball.on_field || beyond) {
    set_kick_taken(ball.last_touch_time_s, *ball.last_toucher, false);
    state.set_play_mode(PlayMode::kPlayOn);
  }
}

void Referee::Impl::update_corner_kick(Pitch& p, Team team) {
  if (in_kick_pause()) return;
  reset_kick_checks();
  take_or_hold_kick(p, team, false, true);
}

void Referee::Impl::update_goal(Pitch& p) {
  state.set_paused(true);
  if (state.mode_time_s() < params.goal_pause_time_s) return;
  move_ball(p, {0.0f, 0.0f, params.ball_radius_m});
  // The team that conceded kicks off (an explicit kick-off: no coin).
  state.kick_off(state.play_mode() == PlayMode::kGoalLeft ? Team::kRight : Team::kLeft,
                 Team::kNone);
}

void Referee::Impl::update_game_over() {
  // GameOver is unpaused: the fouls go on while the clock stands (AutomaticQuit off).
  state.set_paused(false);
}

void Referee::Impl::update_play_on(Pitch& p) {
  state.set_paused(false);
  update_pass_mode_scoring(p);
  if (check_free_kick_taker_foul(p)) return;
  if (check_goal(p)) return;
  check_ball_left_field(p);
}

// ------------------------------------------------------------------ awards

void Referee::Impl::award_goal_kick(Pitch& p, Team team) {
  if (team == Team::kNone) {
    p.log("referee: invalid team index for awarding goal kick");
    return;
  }
  const float x = team == Team::kLeft ? -params.field_length_m / 2 + params.goal_kick_dist_m
                                      : params.field_length_m / 2 - params.goal_kick_dist_m;
  free_kick_pos = {x, 0.0f, params.ball_radius_m};
  repel_players_for_kick = true;
  state.set_play_mode(team == Team::kLeft ? PlayMode::kGoalKickLeft : PlayMode::kGoalKickRight);
}

void Referee::Impl::award_corner_kick(Pitch& p, Team team) {
  if (team == Team::kNone) {
    p.log("referee: invalid team index for awarding corner kick");
    return;
  }
  // The y the stock calls a "temp value for RoboCup 2012" (not the corner itself);
  // its sign is the ball's side now.
  const float corner_y =
      static_cast<float>((params.field_width_m + params.goal_width_m) / 4.0 - params.ball_radius_m);
  const float ball_y = p.ball_body().y;
  const float x = team == Team::kLeft ? params.field_length_m / 2 - params.ball_radius_m
                                      : -params.field_length_m / 2 + params.ball_radius_m;
  free_kick_pos = {x, ball_y > 0 ? corner_y : -corner_y, params.ball_radius_m};
  repel_players_for_kick = true;
  state.set_play_mode(team == Team::kLeft ? PlayMode::kCornerKickLeft
                                          : PlayMode::kCornerKickRight);
}

void Referee::Impl::award_kick_in(Pitch& p, Team team) {
  if (team == Team::kNone) {
    p.log("referee: invalid team index for awarding kick in");
    return;
  }
  // Where the ball last was on the field, on the touch line of that side.
  free_kick_pos = ball.last_valid;
  free_kick_pos.y = free_kick_pos.y > 0 ? params.field_width_m / 2 - params.ball_radius_m
                                        : -params.field_width_m / 2 + params.ball_radius_m;
  free_kick_pos.z = params.ball_radius_m;
  repel_players_for_kick = true;
  state.set_play_mode(team == Team::kLeft ? PlayMode::kKickInLeft : PlayMode::kKickInRight);
}

void Referee::Impl::award_free_kick(Pitch& p, Team team, bool indirect) {
  if (team == Team::kNone) {
    p.log("referee: invalid team index for awarding free kick");
    return;
  }
  repel_players_for_kick = true;
  if (team == Team::kLeft)
    state.set_play_mode(indirect ? PlayMode::kFreeKickLeft : PlayMode::kDirectFreeKickLeft);
  else
    state.set_play_mode(indirect ? PlayMode::kFreeKickRight : PlayMode::kDirectFreeKickRight);
}

}  // namespace rc3d::sim::referee
