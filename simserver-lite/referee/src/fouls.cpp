// What a foul is and does (docs/referee.md §4.8): the per-player counters and their
// reset, when a foul is enforceable, the foul records and the place outside the field
// a fouled robot is taken to.
#include "referee_impl.hpp"

namespace rc3d::sim::referee {

void Referee::Impl::reset_foul_counter(int unum, Team team) {
  PlayerRecord& rec = player(unum, team);
  rec.ground = 0;
  rec.not_standing = 0;
  rec.standing = static_cast<int>(5 / 0.02);  // as if it had stood for a while
  rec.prev_inside_own_area = 0;
  rec.inside_own_area = 0;
  rec.foul_time = 0;
  rec.time_since_ball_touch = static_cast<int>(params.charging_immunity_time_s / 0.02);
  rec.charging_time = static_cast<int>(params.charging_collision_min_time_s / 0.02);
  rec.last_foul = FoulType::kNone;
  rec.self_collisions = 0;
}

void Referee::Impl::reset_foul_counters(Team team) {
  for (int unum = 1; unum <= 11; ++unum) reset_foul_counter(unum, team);
}

bool Referee::Impl::has_enforceable_foul(int unum, Team team) const {
  const PlayerRecord& rec = players[static_cast<std::size_t>(unum)][slot(team)];
  return rec.last_foul != FoulType::kNone &&
         (rec.foul_time > params.max_foul_time_s / 0.02 || rec.last_foul == FoulType::kCharging ||
          rec.last_foul == FoulType::kTouching || rec.last_foul == FoulType::kSelfCollision);
}

void Referee::Impl::add_foul(FoulType type, const Agent& a) {
  fouls.push_back({static_cast<int>(fouls.size()) + 1, type, a.robot, a.team, a.unum});
}

void Referee::Impl::clear_players_automatic(Pitch& p, Team team) {
  if (team == Team::kNone) return;
  std::vector<Agent> list = p.team(team);
  random_shuffle(list, rand);
  const salt::Vec3f ball_pos = p.ball_body();
  for (const Agent& a : list) {
    if (!has_enforceable_foul(a.unum, team)) continue;
    PlayerRecord& rec = player(a);
    add_foul(rec.last_foul, a);  // every update the foul is enforced
    // Illegal defence and touching moved the robot already: one record, counters reset.
    if (rec.last_foul == FoulType::kIllegalDefence || rec.last_foul == FoulType::kTouching) {
      reset_foul_counter(a.unum, team);
      continue;
    }
    salt::Vec3f pos = p.torso_body(a);
    if (rec.foul_time <= params.foul_hold_time_s / 0.02) {
      // Held in the air for FoulHoldTime, a little higher every update.
      ++rec.foul_time;
      pos.z = static_cast<float>(1.0 + rec.foul_time * 0.01);
      move_agent(p, a, pos, false);
    } else {
      // Then off the field, beside the touch line away from the ball.
      salt::Vec3f outside = reposition_outside_pos(ball_pos, a.unum, team);
      if (params.foul_hold_time_s > 0) outside.z = params.agent_radius_m;
      move_agent(p, a, outside);
      reset_foul_counter(a.unum, team);
    }
  }
}

salt::Vec3f Referee::Impl::reposition_outside_pos(salt::Vec3f ball_pos, int unum,
                                                  Team team) const {
  // Beside the touch line on the far side from the ball, spread along x by number.
  const float x_factor = team == Team::kLeft ? -0.6f : 0.6f;
  const float y_factor = ball_pos.y < 0 ? 1.0f : -1.0f;
  return {x_factor * static_cast<float>(7 - unum),
          static_cast<float>((params.field_width_m / 2 + 0.5) * y_factor), 1.0f};
}

}  // namespace rc3d::sim::referee
