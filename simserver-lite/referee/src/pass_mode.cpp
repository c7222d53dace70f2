// Pass mode (docs/referee.md §3.13, §4.7): a team with the ball at rest at a player's
// feet and no opponent within 1 m may ask for it with `(pass)`. For up to 4 s (until the
// first touch) opponents are kept 1 m from the ball; afterwards the team may not score
// for 10 s unless two of its players touched the ball, one of them after it left the
// 1 m circle around where pass mode began.
#include "referee_impl.hpp"

#include <cmath>

namespace rc3d::sim::referee {

PassResult Referee::Impl::can_activate_pass_mode(Pitch& p, int unum, Team team) {
  const auto refuse = [](std::string reason) { return PassResult{false, std::move(reason)}; };
  if (team == Team::kNone) return refuse("the robot has no team");
  if (state.play_mode() != PlayMode::kPlayOn) return refuse("not in PlayOn");
  if (state.time_s() - state.last_time_in_pass_mode_s(team) < params.pass_mode_retry_wait_time_s)
    return refuse("the team's last pass mode ended less than 3 s ago");
  if (touched_by(team)) return refuse("a teammate touches the ball");
  const salt::Vec3f v = p.ball_velocity();
  const auto ball_speed = static_cast<float>(
      std::sqrt(std::pow(v.x, 2) + std::pow(v.y, 2) + std::pow(v.z, 2)));
  if (ball_speed > params.pass_mode_max_ball_speed_mps) return refuse("the ball is moving");
  // The distances of the last unpaused update and the current ones must both hold.
  if (player(unum, team).dist_ball > params.pass_mode_max_ball_dist_m)
    return refuse("the robot is not at the ball");
  const Agent* self = p.find(team, unum);
  if (self == nullptr) return refuse("no such robot");
  const salt::Vec3f ball_pos = p.ball_body();
  if (salt::distance_xy(p.torso_body(*self), ball_pos) > params.pass_mode_max_ball_dist_m)
    return refuse("the robot is not at the ball");
  const Team other = opponent(team);
  for (int u = 1; u <= 11; ++u)
    if (player(u, other).dist_ball < params.pass_mode_min_opp_ball_dist_m)
      return refuse("an opponent is near the ball");
  for (const Agent& o : p.team(other))
    if (salt::distance_xy(p.torso_body(o), ball_pos) < params.pass_mode_min_opp_ball_dist_m)
      return refuse("an opponent is near the ball");
  return PassResult{true, {}};
}

void Referee::Impl::start_pass_mode(Pitch& p, Team team) {
  teams[slot(team)].pass_mode_ball = p.ball_body();
  state.set_play_mode(team == Team::kLeft ? PlayMode::kPassLeft : PlayMode::kPassRight);
}

void Referee::Impl::update_pass_mode(Pitch& p, Team team) {
  state.set_paused(false);
  TeamRecord& rec = teams[slot(team)];
  state.set_last_time_in_pass_mode_s(team, state.time_s());
  rec.unum_touched_since_pass = -1;
  rec.multiple_touched_since_pass = false;
  rec.ball_left_pass_circle = false;
  state.set_pass_mode_cleared_to_score(team, false);
  // Entering pass mode cancels the other team's.
  state.set_last_time_in_pass_mode_s(opponent(team), -1000.0f);
  // Over after 4 s or at the first touch by anyone (a touch recorded in the update
  // before the request counts too: >=).
  if (state.mode_time_s() >= params.pass_mode_duration_s)
    state.set_play_mode(PlayMode::kPlayOn);
  else if (ball.last_toucher && ball.last_touch_time_s >= state.last_mode_change_s())
    state.set_play_mode(PlayMode::kPlayOn);
  update_play_on(p);
  const PlayMode own_mode = team == Team::kLeft ? PlayMode::kPassLeft : PlayMode::kPassRight;
  if (state.play_mode() != own_mode) return;
  rec.pass_mode_ball = p.ball_body();
  repel(p, p.ball_body(), params.pass_mode_min_opp_ball_dist_m, opponent(team), 0.1f, false);
}

void Referee::Impl::update_pass_mode_scoring(Pitch& p) {
  const auto in_window = [&](Team t) {
    return state.time_s() - state.last_time_in_pass_mode_s(t) < params.pass_mode_score_wait_time_s &&
           !state.pass_mode_cleared_to_score(t);
  };
  const Team team = in_window(Team::kLeft)    ? Team::kLeft
                    : in_window(Team::kRight) ? Team::kRight
                                              : Team::kNone;
  if (team == Team::kNone) return;
  TeamRecord& rec = teams[slot(team)];
  if (!rec.ball_left_pass_circle &&
      salt::distance_xy(p.ball_body(), rec.pass_mode_ball) >= params.pass_mode_min_opp_ball_dist_m)
    rec.ball_left_pass_circle = true;
  // A second teammate's touch (or any after one) clears the team once the ball has left
  // the circle.
  for (const RobotId id : ball.touching) {
    const Agent* a = p.find(id);
    if (a == nullptr || a->team != team) continue;
    if (rec.unum_touched_since_pass > 0 &&
        (rec.unum_touched_since_pass != a->unum || rec.multiple_touched_since_pass)) {
      rec.multiple_touched_since_pass = true;
      if (rec.ball_left_pass_circle) {
        p.log(std::string("pass mode for the ") + (team == Team::kLeft ? "left" : "right") +
              " team cleared to score");
        state.set_pass_mode_cleared_to_score(team, true);
      }
      break;
    }
    rec.unum_touched_since_pass = a->unum;
  }
}

}  // namespace rc3d::sim::referee
