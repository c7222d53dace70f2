// The positional fouls (docs/referee.md §4.4-§4.6): every unpaused update measures
// each robot's distances to the ball and its own goal, whether it is in its own penalty
// area and how long it has not stood, then judges each unum of a team in a shuffled
// order: crowding (off with the stock values), illegal defence, on the ground, not
// standing.
#include "referee_impl.hpp"

#include <cmath>

namespace rc3d::sim::referee {

void Referee::Impl::process_agent_state(salt::Vec3f pos, int unum, Team team) {
  // Below 0.25 m a robot is not standing, below 0.15 m it is on the ground; neither
  // counts outside the field's band (a robot put beside the touch line).
  const float ground_z = 0.15f;
  const float middle_z = 0.25f;
  PlayerRecord& rec = player(unum, team);
  const bool in_band = std::fabs(pos.y) < params.field_width_m / 2 + 0.1;
  if (pos.z < middle_z && in_band) {
    ++rec.not_standing;
    rec.standing = 0;
  }
  if (pos.z < ground_z && in_band) ++rec.ground;
  if (pos.z >= middle_z) {
    ++rec.standing;
    rec.ground = 0;
  }
  // Standing for 0.5 s forgives the time it did not.
  if (rec.standing > 0.5 / 0.02) rec.not_standing = 0;
  ++rec.time_since_ball_touch;
  ++rec.charging_time;
  ++rec.time_since_moved;
}

void Referee::Impl::simple_order(Team team, float PlayerRecord::*dist, int PlayerRecord::*order) {
  // Ranks from 1; of each pair the farther (or, on a tie, the lower unum) gets +1.
  for (int t1 = 1; t1 <= 11; ++t1) {
    if (has_enforceable_foul(t1, team)) {
      player(t1, team).*order = -1;
      continue;
    }
    for (int t2 = t1 + 1; t2 <= 11; ++t2) {
      if (has_enforceable_foul(t2, team)) continue;
      if (player(t1, team).*dist >= player(t2, team).*dist)
        ++(player(t1, team).*order);
      else
        ++(player(t2, team).*order);
    }
  }
}

void Referee::Impl::calculate_distance_arrays(Pitch& p, Team team) {
  if (team == Team::kNone) return;
  const salt::Vec3f ball_pos = p.ball_body();
  const salt::Vec3f own_goal{
      static_cast<float>(team == Team::kLeft ? -params.field_length_m / 2.0
                                             : params.field_length_m / 2.0),
      0.0f, 0.0f};
  TeamRecord& t = teams[slot(team)];
  t.inside_own_area = 0;
  t.repos_inside_own_area = 0;
  t.closest_player = 1;
  t.closest_dist = 1000.0f;
  for (int unum = 1; unum <= 11; ++unum) {
    PlayerRecord& rec = player(unum, team);
    rec.dist_ball = 1000.0f;
    rec.order_ball = 1;
    rec.dist_goal = 1000.0f;
    rec.order_goal = 1;
  }
  for (const Agent& a : p.team(team)) {
    // The scene graph's torso: moves made earlier in this update are not seen.
    const salt::Vec3f pos = p.torso_transform(a);
    PlayerRecord& rec = player(a);
    rec.dist_ball = salt::distance_xy(pos, ball_pos);
    rec.dist_goal = salt::distance_xy(pos, own_goal);
    if (rec.dist_ball < t.closest_dist) {
      t.closest_dist = rec.dist_ball;
      t.closest_player = a.unum;
    }
    rec.prev_inside_own_area = rec.inside_own_area;
    if (own_area(team).contains(pos.xy()) && !has_enforceable_foul(a.unum, team)) {
      ++t.inside_own_area;
      rec.inside_own_area = 1;
      // Ranked by distance to the goal: the goalie first, robots that just entered last
      // (they are pushed out by the rule anyway).
      if (a.unum == 1)
        rec.dist_goal = 0.0f;
      else if (rec.prev_inside_own_area == 0)
        rec.dist_goal = 1000.0f;
    } else {
      rec.inside_own_area = 0;
      rec.dist_goal = 1000.0f;
    }
    process_agent_state(pos, a.unum, team);
  }
  simple_order(team, &PlayerRecord::dist_ball, &PlayerRecord::order_ball);
  simple_order(team, &PlayerRecord::dist_goal, &PlayerRecord::order_goal);
}

void Referee::Impl::update_times_since_ball_touch(Pitch& p) {
  for (const RobotId id : ball.touching)
    if (const Agent* a = p.find(id)) player(*a).time_since_ball_touch = 0;
}

bool Referee::Impl::crowding(Team team, const PlayerRecord& rec, int unum, float max_dist,
                             int rank) const {
  const PlayMode mode = state.play_mode();
  // The kicking team is not checked in its own kick-off.
  const bool check = (mode == PlayMode::kKickOffLeft && team != Team::kLeft) ||
                     (mode == PlayMode::kKickOffRight && team != Team::kRight) ||
                     (mode != PlayMode::kKickOffLeft && mode != PlayMode::kKickOffRight);
  return check && unum != 1 && teams[slot(opponent(team))].closest_dist < params.min_opp_distance_m &&
         rec.dist_ball <= max_dist + 0.01 && rec.order_ball == rank;
}

void Referee::Impl::analyse_fouls(Pitch& p, Team team) {
  std::vector<int> unums(11);
  for (std::size_t i = 0; i < unums.size(); ++i) unums[i] = static_cast<int>(i) + 1;
  random_shuffle(unums, rand);
  const int max_inside = params.max_players_inside_own_area;
  const PlayerRecord& goalie = player(1, team);
  for (const int unum : unums) {
    if (has_enforceable_foul(unum, team)) continue;  // one foul at a time
    PlayerRecord& rec = player(unum, team);
    const bool field_player = unum != 1;
    const bool illegal_defence =
        teams[slot(team)].inside_own_area > max_inside && field_player &&
        rec.inside_own_area == 1 &&
        (rec.prev_inside_own_area == 0 ||
         (goalie.prev_inside_own_area == 0 && goalie.inside_own_area == 1 &&
          max_inside + 1 == rec.order_goal));
    FoulType foul = FoulType::kNone;
    if (crowding(team, rec, unum, params.min_3pl_distance_m, 3) ||
        crowding(team, rec, unum, params.min_2pl_distance_m, 2)) {
      foul = FoulType::kCrowding;
    } else if (illegal_defence) {
      penalise_illegal_defence(p, unum, team);
      continue;
    } else if (field_player && (rec.ground > params.ground_max_time_s / 0.02 ||
                                rec.not_standing > params.not_standing_max_time_s / 0.02)) {
      foul = FoulType::kIncapable;
    } else if (!field_player && (rec.ground > params.goalie_ground_max_time_s / 0.02 ||
                                 rec.not_standing > params.goalie_not_standing_max_time_s / 0.02)) {
      foul = FoulType::kIncapable;
    }
    if (foul == FoulType::kNone) {
      rec.foul_time = 0;
      rec.last_foul = FoulType::kNone;
    } else {
      ++rec.foul_time;
      rec.last_foul = foul;
    }
  }
}

void Referee::Impl::penalise_illegal_defence(Pitch& p, int unum, Team team) {
  PlayerRecord& rec = player(unum, team);
  ++rec.foul_time;
  rec.last_foul = FoulType::kIllegalDefence;
  --teams[slot(team)].inside_own_area;  // later robots of this loop see one fewer
  const Agent* a = p.find(team, unum);
  if (a == nullptr) return;
  // Out over the nearest side of the area, one robot radius beyond it.
  salt::Vec3f pos = p.torso_transform(*a);
  const salt::Vec2f at = pos.xy();
  const salt::Box2f& area = own_area(team);
  const float pad = params.agent_radius_m;
  const float x_target =
      std::abs(area.min.x - at.x) < std::abs(area.max.x - at.x) ? area.min.x - pad : area.max.x + pad;
  const float y_target =
      std::abs(area.min.y - at.y) < std::abs(area.max.y - at.y) ? area.min.y - pad : area.max.y + pad;
  if (std::abs(y_target - at.y) < std::abs(x_target - at.x))
    pos.y = y_target;
  else
    pos.x = x_target;
  // Not inside the goal.
  if (std::abs(pos.x) > params.field_length_m / 2.0 &&
      std::abs(pos.y) < params.goal_width_m / 2.0 + params.agent_radius_m)
    pos.y = static_cast<float>((params.goal_width_m / 2.0 + params.agent_radius_m + 0.001) *
                               (pos.y < 0 ? -1 : 1));
  move_agent(p, *a, pos);
}

}  // namespace rc3d::sim::referee
