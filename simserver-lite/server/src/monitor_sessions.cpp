// Monitor sessions: trainer commands in (queued for the next monitor cycle, then
// handed to Simulation::execute_trainer), monitor messages and rc3dGT out.
#include "server_impl.hpp"

namespace rc3d::sim::server {

void Server::Impl::on_monitor_frame(MonitorSession& monitor, std::string_view frame) {
  auto message = parse_trainer_message(frame);
  for (const auto& error : message.errors) log_client(monitor, "monitor", error);
  for (auto& command : message.commands) monitor.pending.push_back(std::move(command));
  ++counters.monitor_messages_received;
}

void Server::Impl::execute_trainer_commands() {
  for (auto& [id, monitor] : monitors) {
    auto commands = std::move(monitor->pending);
    monitor->pending.clear();
    const std::vector<Player*> list = players();
    const Complaint complain = [&](std::string_view reason) {
      log_client(*monitor, "monitor", reason);
    };
    for (const auto& command : commands)
      apply(*monitor, sim.execute_trainer(command, list, complain));
    if (finished) return;
  }
}

/// The transport's part of a trainer command.
void Server::Impl::apply(MonitorSession& monitor, const TrainerOutcome& outcome) {
  if (outcome.killed) {
    // Every Player of the Server is an AgentSession.
    auto& agent = static_cast<AgentSession&>(*outcome.killed);
    log("simserver-lite: agent #" + std::to_string(agent.id) + " killed by the trainer");
    agent.next_percept.clear();
  }
  if (outcome.full_state_requested) monitor.full_requested = true;
  if (outcome.ground_truth) {
    monitor.ground_truth = *outcome.ground_truth == trainer::GroundTruthStream::Mode::kOn;
    monitor.ground_truth_once = *outcome.ground_truth == trainer::GroundTruthStream::Mode::kOnce;
  }
  if (outcome.kill_simulation) {
    log("simserver-lite: killsim from monitor " + monitor.peer);
    post_shutdown();
  }
}

MonitorGameInfo Server::Impl::game_info() const {
  MonitorGameInfo info;
  info.game_time_s = sim.game.game_time_s();
  info.team_left = sim.teams.name(Team::kLeft);
  info.team_right = sim.teams.name(Team::kRight);
  info.half = sim.game.half();
  info.score_left = sim.game.score_left();
  info.score_right = sim.game.score_right();
  info.play_mode = sim.game.play_mode();
  return info;
}

MonitorScene Server::Impl::monitor_scene() const {
  MonitorScene scene;
  scene.ball_world_m = world.ball().p_world_m;
  for (const auto& [id, agent] : agents) {
    if (!agent->robot) continue;
    MonitorRobot robot;
    robot.team = agent->team;
    robot.unum = agent->unum;
    robot.type = agent->type;
    const auto& model = world.robot_model(*agent->robot);
    for (int b = 0; b < model.body_count; ++b)
      robot.bodies.push_back(world.body_pose(*agent->robot, static_cast<nao::BodyId>(b)));
    scene.robots.push_back(std::move(robot));
  }
  return scene;
}

std::string Server::Impl::monitor_message(MonitorSession& monitor, bool force_full) {
  const bool full = force_full || monitor.full_requested;
  monitor.full_requested = false;
  return parser::encode_frame(monitor.stream.message(game_info(), monitor_scene(), full).text);
}

std::vector<GroundTruthEntry> Server::Impl::ground_truth_entries() const {
  std::vector<GroundTruthEntry> entries;
  for (const auto& [id, agent] : agents) {
    if (!agent->robot) continue;
    entries.push_back(
        GroundTruthEntry{agent->team, agent->unum, world.ground_truth(*agent->robot)});
  }
  return entries;
}

void Server::Impl::send_monitor_output(bool monitor_cycle,
                                       const std::vector<GroundTruthEntry>& entries) {
  if (monitor_cycle) {
    for (auto& [id, monitor] : monitors) send(*monitor, monitor_message(*monitor, false));
  }
  std::string gt;
  for (auto& [id, monitor] : monitors) {
    if (!monitor->ground_truth && !monitor->ground_truth_once) continue;
    if (gt.empty())
      gt = parser::encode_frame(
          ground_truth_message(world.time_s(), entries, world.ball().p_world_m));
    monitor->ground_truth_once = false;
    send(*monitor, gt);
  }
}

}  // namespace rc3d::sim::server
