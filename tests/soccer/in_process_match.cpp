#include "in_process_match.hpp"

#include <iostream>
#include <sstream>
#include <variant>

#include "rc3d/parser/framing.hpp"

namespace rc3d::soccer::test {

namespace server = sim::server;

namespace {
server::ServerOptions options(std::uint64_t seed, bool noise) {
  server::ServerOptions o;
  o.sync_mode = true;
  o.noise = noise;
  o.seed = seed;
  return o;
}

/// The agent's framed reply as the server reads it: everything but (syn) waits
/// for the next StartCycle.
void take_reply(std::string_view framed, server::Player& player, parser::EffectorMessage& scratch) {
  parser::FrameDecoder decoder;
  decoder.feed(framed);
  while (auto frame = decoder.next()) {
    parser::parse_effector_message(*frame, scratch);
    for (auto& command : scratch.commands)
      if (!std::holds_alternative<parser::command::Syn>(command))
        player.pending.push_back(std::move(command));
  }
}
}  // namespace

InProcessMatch::InProcessMatch(std::uint64_t seed, bool noise)
    : sim_(options(seed, noise)), complain_([](std::string_view) {}) {}

InProcessMatch::Seat& InProcessMatch::add_player(const std::string& team, int unum, int robot_type,
                                                 SoccerBehaviour::Params params) {
  agent::Options o;
  o.team = team;
  o.unum = unum;
  o.robot_type = robot_type;
  o.sync = true;
  o.quiet = true;
  o.soccer = true;
  auto behaviour = std::make_unique<SoccerBehaviour>(team, unum, params);
  Seat& seat = seats_.emplace_back();
  seat.team = team;
  seat.unum = unum;
  seat.behaviour = behaviour.get();
  seat.agent = std::make_unique<agent::AgentCycle>(o, std::move(behaviour), agent_log_);
  players_.push_back(&seat.player);
  next_percepts_.emplace_back();
  take_reply(seat.agent->start(), seat.player, scratch_);
  return seat;
}

void InProcessMatch::step() {
  ++cycle_;
  for (auto* p : players_) sim_.execute_commands(*p, complain_);
  if (cycle_ % 2 == 0) {
    for (const auto& c : trainer_queue_) sim_.execute_trainer(c, players_, complain_);
    trainer_queue_.clear();
  }
  sim_.deliver_says(players_);
  for (std::size_t i = 0; i < seats_.size(); ++i) {
    std::string percept = std::move(next_percepts_[i]);
    next_percepts_[i].clear();
    if (!percept.empty() && !seats_[i].agent->finished())
      take_reply(seats_[i].agent->on_bytes(percept), seats_[i].player, scratch_);
  }
  sim_.physics_and_referee(players_);
  for (std::size_t i = 0; i < seats_.size(); ++i)
    next_percepts_[i] = sim_.make_percept(seats_[i].player);
}

Pose2 InProcessMatch::truth(const Seat& seat) const {
  if (!seat.player.robot) return {};
  const auto gt = sim_.world.ground_truth(*seat.player.robot);
  return {gt.torso.p_world_m.x(), gt.torso.p_world_m.y(), gt.yaw_rad};
}

}  // namespace rc3d::soccer::test
