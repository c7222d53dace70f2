// The Referee: the order of one update (SoccerRuleAspect::Update and
// AutomaticSimpleReferee, docs/referee.md §2.3, §4.10), the trainer's commands and the
// velocity history.
#include "referee_impl.hpp"

#include <algorithm>

namespace rc3d::sim::referee {

Referee::Impl::Impl(RefereeParams p)
    : params(p), state(p.coin_toss_for_kick_off) {
  for (auto& row : players)
    for (auto& record : row) record.joint_frozen_at_s.fill(-1000.0f);
  // UpdateCachedInternal: the halves reach 10 m past the lines (nobody sneaks up from
  // behind), the penalty areas are exact; double expressions stored in float.
  const float fl = params.field_length_m;
  const float fw = params.field_width_m;
  const float pl = params.penalty_length_m;
  const float pw = params.penalty_width_m;
  const float gw = params.goal_width_m;
  using salt::Vec2f;
  right_half = salt::Box2f::spanning(
      Vec2f{0, static_cast<float>(-fw / 2.0 - 10.0)},
      Vec2f{static_cast<float>(fl / 2.0 + 10), static_cast<float>(fw / 2.0 + 10.0)});
  left_half = salt::Box2f::spanning(
      Vec2f{0, static_cast<float>(-fw / 2.0 - 10.0)},
      Vec2f{static_cast<float>(-fl / 2.0 - 10), static_cast<float>(fw / 2.0 + 10.0)});
  right_area = salt::Box2f::spanning(
      Vec2f{static_cast<float>(fl / 2.0 - pl), static_cast<float>(-(pw + gw) / 2.0)},
      Vec2f{static_cast<float>(fl / 2.0), static_cast<float>((pw + gw) / 2.0)});
  left_area = salt::Box2f::spanning(
      Vec2f{static_cast<float>(-fl / 2.0 + pl), static_cast<float>(-(pw + gw) / 2.0)},
      Vec2f{static_cast<float>(-fl / 2.0), static_cast<float>((pw + gw) / 2.0)});
  goal_ball_line_x = static_cast<float>(fl / 2.0 + params.ball_radius_m);
  free_kick_pos = {0.0f, 0.0f, params.ball_radius_m};
  reset_foul_counters(Team::kLeft);
  reset_foul_counters(Team::kRight);
  reset_kick_checks();
}

RobotRecord& Referee::Impl::robot(RobotId id) {
  auto [it, inserted] = robots.try_emplace(id);
  if (inserted) {
    // AgentState's constructor: two fresh, empty groups (a robot is not in its own
    // group before the first ResetTouchGroups).
    it->second.group = std::make_shared<TouchGroup>(TouchGroup{next_group_serial++, {}});
    it->second.old_group = std::make_shared<TouchGroup>(TouchGroup{next_group_serial++, {}});
  }
  return it->second;
}

void Referee::Impl::forget_gone_robots(const Pitch& p) {
  for (auto it = robots.begin(); it != robots.end();) {
    if (p.find(it->first) == nullptr) {
      for (auto& [id, record] : robots) record.group->members.erase(it->first);
      it = robots.erase(it);
    } else {
      ++it;
    }
  }
}

void Referee::Impl::update(Pitch& p, const RefereeInput& in, float dt_s, RefereeOutput& out) {
  forget_gone_robots(p);
  // The collision pass of the step called the AgentCollisionHandlers.
  record_robot_contacts(p);
  // GameControlServer::Update: GameStateAspect, BallStateAspect, SoccerRuleAspect.
  state.update_time(dt_s);
  update_ball_state(p, in);
  check_time(p);
  if (!allow_kick_off_team_to_score) update_kick_off_scoring_ban(p);
  update_mode(p);
  record_velocities(p);
  automatic_referee(p, out);
}

void Referee::Impl::record_velocities(Pitch& p) {
  for (const Agent& a : p.all()) {
    auto& v = player(a).velocities;
    for (int i = kVelocityHistory - 1; i > 0; --i)
      v[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i - 1)];
    v[0] = p.torso_velocity(a);
  }
}

void Referee::Impl::automatic_referee(Pitch& p, RefereeOutput& out) {
  // No fouls while the game is paused (robots may beam): counters reset, joints thawed.
  // Touch groups and contact records are kept: they are judged in the next unpaused one.
  if (state.paused()) {
    reset_foul_counters(Team::kLeft);
    reset_foul_counters(Team::kRight);
    update_self_collisions(p, true);
    return;
  }
  calculate_distance_arrays(p, Team::kLeft);
  calculate_distance_arrays(p, Team::kRight);
  update_times_since_ball_touch(p);
  analyse_charging_fouls(p);
  analyse_self_collisions(p, Team::kLeft, out);
  analyse_self_collisions(p, Team::kRight, out);
  analyse_fouls(p, Team::kLeft);
  analyse_fouls(p, Team::kRight);
  const bool left_first_touch = rand.next() % 2 == 0;
  analyse_touch_groups(p, left_first_touch ? Team::kLeft : Team::kRight);
  analyse_touch_groups(p, left_first_touch ? Team::kRight : Team::kLeft);
  const bool left_first_clear = rand.next() % 2 == 0;
  clear_players_automatic(p, left_first_clear ? Team::kLeft : Team::kRight);
  clear_players_automatic(p, left_first_clear ? Team::kRight : Team::kLeft);
  reset_touch_groups(p, Team::kLeft);
  reset_touch_groups(p, Team::kRight);
  update_self_collisions(p, false);
}

void Referee::Impl::move_ball(Pitch& p, salt::Vec3f pos) {
  p.move_ball(pos);
  // The next free kick is taken from where the ball was put, not from an old place.
  free_kick_pos = {pos.x, pos.y, params.ball_radius_m};
}

void Referee::Impl::move_agent(Pitch& p, const Agent& a, salt::Vec3f pos, bool safe,
                               bool avoid_ball) {
  player(a).time_since_moved = 0;
  if (safe) pos = safe_reposition(p, pos, a.unum, a.team, avoid_ball);
  p.move(a, pos);
}

// ------------------------------------------------------------------ Referee

Referee::Referee(RefereeParams params) : impl_(std::make_unique<Impl>(params)) {}
Referee::~Referee() = default;
Referee::Referee(Referee&&) noexcept = default;
Referee& Referee::operator=(Referee&&) noexcept = default;

const RefereeParams& Referee::params() const {
  return impl_->params;
}

RefereeOutput Referee::update(World& world, const RefereeInput& input, float dt_s) {
  RefereeOutput out;
  Pitch p(world, input.agents, out.log);
  impl_->update(p, input, dt_s, out);
  return out;
}

void Referee::set_play_mode(PlayMode mode) {
  impl_->state.set_play_mode(mode);
}

void Referee::kick_off(Team team, Team coin) {
  impl_->state.kick_off(team, coin);
}

void Referee::drop_ball(World& world, const std::vector<AgentEntry>& agents) {
  std::vector<std::string> log;
  Pitch p(world, agents, log);
  impl_->drop_ball(p, p.ball_body());
}

void Referee::set_time(float game_time_s) {
  impl_->state.set_time(game_time_s);
}

void Referee::set_score(int left, int right) {
  impl_->state.set_score(left, right);
}

void Referee::clear_selected(World& world, const std::vector<AgentEntry>& agents,
                             const std::vector<RobotId>& selected) {
  std::vector<std::string> log;
  Pitch p(world, agents, log);
  impl_->clear_selected(p, selected);
}

void Referee::reposition_outside(World& world, const AgentEntry& agent) {
  if (!agent.robot || !world.has_robot(*agent.robot)) return;
  std::vector<std::string> log;
  Pitch p(world, {agent}, log);
  salt::Vec3f pos = impl_->reposition_outside_pos(p.ball_body(), agent.unum, agent.team);
  pos.z = 1.0f;  // the trainer's repos keeps RepositionOutsidePos's height
  p.move(p.all().front(), pos);
}

PassResult Referee::request_pass(World& world, const std::vector<AgentEntry>& agents,
                                 const AgentEntry& agent) {
  std::vector<std::string> log;
  Pitch p(world, agents, log);
  PassResult result = impl_->can_activate_pass_mode(p, agent.unum, agent.team);
  if (result.accepted) impl_->start_pass_mode(p, agent.team);
  return result;
}

const MatchState& Referee::state() const {
  return impl_->state;
}

const std::vector<FoulRecord>& Referee::fouls() const {
  return impl_->fouls;
}

bool Referee::joint_frozen(RobotId robot, nao::JointId joint) const {
  const auto it = impl_->robots.find(robot);
  return it != impl_->robots.end() &&
         it->second.disabled_joints.test(static_cast<std::size_t>(nao::index(joint)));
}

std::uint64_t Referee::rand_calls() const {
  return impl_->rand.calls();
}

}  // namespace rc3d::sim::referee
