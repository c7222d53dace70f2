// Simulation::execute_trainer: the trainer commands of protocol.md §10.4 and ours
// (rc3dPush, rc3dGroundTruth), whoever hands them over (a monitor connection of the
// Server, or rc3d-episode in process).
#include "rc3d/sim/server/simulation.hpp"

#include "rc3d/nao/world.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

namespace rc3d::sim::server {

TrainerOutcome Simulation::execute_trainer(const TrainerCommand& command,
                                           const std::vector<Player*>& players,
                                           const Complaint& complain) {
  TrainerCall call{players, complain, {}};
  std::visit([&](const auto& c) { trainer_command(c, call); }, command);
  return call.outcome;
}

Player* Simulation::find_player(const std::vector<Player*>& players, Team team, int unum) {
  for (Player* p : players)
    if (p->robot && p->team == team && p->unum == unum) return p;
  return nullptr;
}

Player* Simulation::resolve(const std::vector<Player*>& players,
                            const trainer::PlayerRef& ref) const {
  if (ref.complete()) return find_player(players, *ref.team, *ref.unum);
  if (selected_) return find_player(players, selected_->first, selected_->second);
  return nullptr;
}

/// (select): the next player after the selected one in (team, unum) order, wrapping.
void Simulation::select_next(const std::vector<Player*>& players) {
  std::vector<std::pair<Team, int>> named;
  for (const Player* p : players)
    if (p->robot && p->team != Team::kNone) named.emplace_back(p->team, p->unum);
  if (named.empty()) {
    selected_.reset();
    return;
  }
  std::sort(named.begin(), named.end());
  auto it = selected_ ? std::upper_bound(named.begin(), named.end(), *selected_) : named.begin();
  selected_ = it == named.end() ? named.front() : *it;
}

void Simulation::trainer_command(const trainer::SetPlayMode& c, TrainerCall&) {
  referee.set_play_mode(c.mode);
}

void Simulation::trainer_command(const trainer::KickOff& c, TrainerCall&) {
  kick_off(c.team);
}

void Simulation::trainer_command(const trainer::DropBall&, TrainerCall& call) {
  // DropBall at the ball's place: out of the penalty areas, onto the field, both teams
  // cleared 2 m around it, PlayOn (docs/referee.md §3.2).
  referee.drop_ball(world, referee_agents(call.players));
}

void Simulation::trainer_command(const trainer::Ball& c, TrainerCall&) {
  const auto now = world.ball();
  world.place_ball(c.p_world_m.value_or(now.p_world_m),
                   c.v_world_mps.value_or(c.p_world_m ? Eigen::Vector3d::Zero() : now.v_world_mps));
}

void Simulation::trainer_command(const trainer::Agent& c, TrainerCall& call) {
  if (!c.player.complete()) {
    // Without team and unum: the selected robot is moved 2.5 m towards its own side
    // (ClearSelectedPlayers).
    std::vector<RobotId> selected;
    if (selected_)
      if (const Player* p = find_player(call.players, selected_->first, selected_->second))
        selected.push_back(*p->robot);
    referee.clear_selected(world, referee_agents(call.players), selected);
    return;
  }
  Player* p = find_player(call.players, *c.player.team, *c.player.unum);
  if (!p) return call.complain("agent: no such player");
  const auto outside = [&](double x, double y) {
    if (std::abs(x) > nao::Field::kHalfLength_m || std::abs(y) > nao::Field::kHalfWidth_m)
      call.complain("agent: robot placed outside the field at (" + std::to_string(x) + ", " +
                    std::to_string(y) + "), as asked");
  };
  // TrainerCommandParser: `pos` (SoccerBase::MoveAgent), then `move`
  // (MoveAndRotateAgent). Neither enables the bodies: a robot ODE put to sleep stays
  // asleep where it was put, floating, until something wakes it.
  if (c.p_world_m) {
    outside(c.p_world_m->x(), c.p_world_m->y());
    world.translate_robot(*p->robot, c.p_world_m->x(), c.p_world_m->y(), c.p_world_m->z(),
                          BodyWake::kKeep);
  }
  if (c.move) {
    const auto& m = *c.move;
    outside(m[0], m[1]);
    world.place_robot(*p->robot, m[0], m[1], m[2], world_yaw_from_trainer_move(m[3]),
                      PlacementTiming::kBeforeAccelerometerSample, BodyWake::kKeep);
  }
}

void Simulation::trainer_command(const trainer::Select& c, TrainerCall& call) {
  if (c.player.unum && *c.player.unum == -1) {
    selected_.reset();
  } else if (c.player.complete()) {
    selected_ = std::make_pair(*c.player.team, *c.player.unum);
  } else {
    select_next(call.players);
  }
}

void Simulation::trainer_command(const trainer::Kill& c, TrainerCall& call) {
  Player* p = resolve(call.players, c.player);
  if (!p) return call.complain("kill: no such player");
  remove_player(*p);
  p->killed = true;
  call.outcome.killed = p;
}

void Simulation::trainer_command(const trainer::Repos& c, TrainerCall& call) {
  Player* p = resolve(call.players, c.player);
  if (!p) return call.complain("repos: no such player");
  // RepositionOutsidePos at 1 m height: beside the touch line away from the ball.
  referee.reposition_outside(world, {p->robot, p->team, p->unum, p->type});
}

void Simulation::trainer_command(const trainer::Time& c, TrainerCall&) {
  referee.set_time(static_cast<float>(c.game_time_s));
}

void Simulation::trainer_command(const trainer::Score& c, TrainerCall&) {
  referee.set_score(c.left, c.right);
}

void Simulation::trainer_command(const trainer::ReqFullState&, TrainerCall& call) {
  call.outcome.full_state_requested = true;
}

void Simulation::trainer_command(const trainer::KillSim&, TrainerCall& call) {
  call.outcome.kill_simulation = true;
}

void Simulation::trainer_command(const trainer::GetAck&, TrainerCall&) {
  // No effect, as upstream with the default monitor system.
}

void Simulation::trainer_command(const trainer::GroundTruthStream& c, TrainerCall& call) {
  call.outcome.ground_truth = c.mode;
}

void Simulation::trainer_command(const trainer::Push& c, TrainerCall& call) {
  Player* p = c.player.complete() ? find_player(call.players, *c.player.team, *c.player.unum)
                                  : nullptr;
  if (!p) return call.complain("rc3dPush: no such player");
  world.push_robot(*p->robot, c.impulse_world_ns);
}

void Simulation::trainer_command(const trainer::Ignored&, TrainerCall&) {
  // RoboViz's (init): known, deliberately without effect.
}

}  // namespace rc3d::sim::server
