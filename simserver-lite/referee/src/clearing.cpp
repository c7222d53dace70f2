// Keeping robots away from the ball (docs/referee.md §3.2): the circle and box
// clearings (ClearPlayers), the kick-off clearing, repelling the kick takers, the drop
// ball and the trainer's clearing of selected robots. Every list is shuffled with the
// stock's rand() first, which decides who is moved first.
#include "referee_impl.hpp"

#include <algorithm>

namespace rc3d::sim::referee {

void Referee::Impl::clear_circle(Pitch& p, salt::Vec3f pos, float radius, float min_dist,
                                 Team team) {
  if (team == Team::kNone) return;
  std::vector<Agent> list = p.team(team);
  random_shuffle(list, rand);
  const float field_length = params.field_length_m;
  for (const Agent& a : list) {
    if (!salt::sphere_intersects(pos, radius, p.bounding_box(a))) continue;
    // min_dist towards the own goal from `pos` (not from the robot); sideways when
    // that would be behind the goal line.
    salt::Vec3f target = p.torso_body(a);
    if (team == Team::kLeft) {
      if (pos.x - min_dist < -field_length / 2.0)
        target.y = pos.y < 0 ? pos.y + min_dist : pos.y - min_dist;
      else
        target.x = pos.x - min_dist;
    } else {
      if (pos.x + min_dist > field_length / 2.0)
        target.y = pos.y < 0 ? pos.y + min_dist : pos.y - min_dist;
      else
        target.x = pos.x + min_dist;
    }
    move_agent(p, a, target);
  }
}

void Referee::Impl::clear_box(Pitch& p, const salt::Box2f& box, float min_dist, Team team) {
  if (team == Team::kNone) return;
  std::vector<Agent> list = p.team(team);
  random_shuffle(list, rand);
  for (const Agent& a : list) {
    if (!box.intersects(p.collider_rect(a))) continue;
    salt::Vec3f target = p.torso_body(a);
    target.x = team == Team::kLeft ? box.min.x - min_dist : box.max.x + min_dist;
    move_agent(p, a, target);
  }
}

void Referee::Impl::clear_before_kick_off(Pitch& p, Team kicking) {
  if (params.start_any_field_position || kicking == Team::kNone) return;
  // The defenders: out of the kick-off team's half, then out of the centre circle.
  const Team defending = opponent(kicking);
  clear_box(p, defending == Team::kRight ? left_half : right_half, params.free_kick_move_dist_m,
            defending);
  clear_circle(p, {0, 0, 0}, params.free_kick_distance_m, params.free_kick_move_dist_m, defending);
  // The kick-off team: back into its own half, unless wholly inside the centre circle.
  std::vector<Agent> list = p.team(kicking);
  random_shuffle(list, rand);
  const salt::Box2f& box = kicking == Team::kRight ? left_half : right_half;
  const float circle_sq = params.free_kick_distance_m * params.free_kick_distance_m;
  for (const Agent& a : list) {
    const salt::Box2f rect = p.collider_rect(a);
    if (!box.intersects(rect)) continue;
    if (rect.min.square_length() < circle_sq && rect.max.square_length() < circle_sq &&
        salt::Vec2f{rect.min.x, rect.max.y}.square_length() < circle_sq &&
        salt::Vec2f{rect.max.x, rect.min.y}.square_length() < circle_sq)
      continue;
    salt::Vec3f target = p.torso_body(a);
    target.x = kicking == Team::kLeft ? box.min.x - params.free_kick_move_dist_m
                                      : box.max.x + params.free_kick_move_dist_m;
    move_agent(p, a, target);
  }
}

void Referee::Impl::repel(Pitch& p, salt::Vec3f pos, float radius, Team team, float pad,
                          bool avoid_ball) {
  if (team == Team::kNone) return;
  std::vector<Agent> list = p.team(team);
  random_shuffle(list, rand);
  for (const Agent& a : list) {
    salt::Vec3f target = p.torso_body(a);
    if (!(salt::distance_xy(target, pos) < radius)) continue;
    // Along the ray from `pos` through the robot, to radius + pad.
    const salt::Vec2f from = pos.xy();
    const salt::Vec2f moved = from + (target.xy() - from).normalized() * (radius + pad);
    target.x = moved.x;
    target.y = moved.y;
    move_agent(p, a, target, true, avoid_ball);
  }
}

void Referee::Impl::repel_for_kick(Pitch& p, Team team) {
  if (!repel_players_for_kick) return;
  // The kick takers step back from the ball once, when it is first placed.
  repel(p, free_kick_pos, params.kick_repel_dist_m, team, 0.0f, false);
  repel_players_for_kick = false;
}

void Referee::Impl::move_out_of_penalty_areas(salt::Vec3f& pos) const {
  // To the area's front corner on the ball's side.
  const salt::Vec2f at = pos.xy();
  if (left_area.contains(at)) {
    pos.x = left_area.max.x;
    pos.y = pos.y < 0 ? left_area.min.y : left_area.max.y;
  } else if (right_area.contains(at)) {
    pos.x = right_area.min.x;
    pos.y = pos.y < 0 ? right_area.min.y : right_area.max.y;
  }
}

void Referee::Impl::drop_ball(Pitch& p, salt::Vec3f pos) {
  // Never inside a penalty area, never off the touch lines (x is not clamped).
  move_out_of_penalty_areas(pos);
  if (pos.y <= -params.field_width_m / 2)
    pos.y = -params.field_width_m / 2 + params.ball_radius_m;
  else if (pos.y >= params.field_width_m / 2)
    pos.y = params.field_width_m / 2 - params.ball_radius_m;
  move_ball(p, pos);
  const bool left_first = rand.next() % 2 == 0;
  for (const Team team : {left_first ? Team::kLeft : Team::kRight,
                          left_first ? Team::kRight : Team::kLeft})
    clear_circle(p, pos, params.free_kick_distance_m, params.free_kick_move_dist_m, team);
  // After a drop ball anyone may touch it.
  reset_kick_checks();
  state.set_play_mode(PlayMode::kPlayOn);
}

void Referee::Impl::clear_selected(Pitch& p, const std::vector<RobotId>& selected) {
  const float min_dist = params.free_kick_move_dist_m;
  std::vector<Agent> list = p.all();
  random_shuffle(list, rand);
  for (const Agent& a : list) {
    if (std::find(selected.begin(), selected.end(), a.robot) == selected.end()) continue;
    // 2.5 m from its own place towards its own goal (team-less robots: +x).
    salt::Vec3f target = p.torso_transform(a);
    if (a.team == Team::kLeft) {
      if (target.x - min_dist < -params.field_length_m / 2.0)
        target.y = target.y < 0 ? target.y + min_dist : target.y - min_dist;
      else
        target.x = target.x - min_dist;
    } else {
      if (target.x + min_dist > params.field_length_m / 2.0)
        target.y = target.y < 0 ? target.y + min_dist : target.y - min_dist;
      else
        target.x = target.x + min_dist;
    }
    move_agent(p, a, target);
  }
}

}  // namespace rc3d::sim::referee
