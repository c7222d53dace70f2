#include "rc3d/optimize/episode.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <variant>
#include <vector>

#include "rc3d/agent/agent_cycle.hpp"
#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/server.hpp"
#include "rc3d/sim/server/monitor.hpp"
#include "rc3d/sim/server/simulation.hpp"

namespace rc3d::optimize {
namespace {

namespace server = sim::server;
using Clock = std::chrono::steady_clock;

/// The scenario's pushes due by `t_s` since PlayOn, each once, as the runner sends
/// (rc3dPush ...) over the monitor port: an impulse on the torso; a robot-frame
/// direction turns with the torso's heading at that moment.
void apply_due_pushes(const scenario::Scenario& s, double t_s, std::size_t& next,
                      server::Simulation& sim, const server::Player& player) {
  while (next < s.pushes.size() && s.pushes[next].t_s <= t_s + 1e-9) {
    const scenario::Push& p = s.pushes[next++];
    if (!player.robot) continue;
    const double heading = p.robot_frame ? sim.world.ground_truth(*player.robot).yaw_rad : 0.0;
    const double a = heading + p.dir_rad;
    sim.world.push_robot(*player.robot,
                         Eigen::Vector3d(std::cos(a), std::sin(a), 0.0) * p.impulse_ns);
  }
}

/// The runner's kick-off rule (scenarios/runner/rc3d_runner.py): once the torso has
/// been within this distance of the start point for this long, kick off.
constexpr double kAtStartRadius_m = 0.3;
constexpr double kSettleAfterBeam_s = 1.0;

/// The files of EpisodeOptions::out_dir, named as the scenario runner names them.
struct EpisodeFiles {
  std::ofstream ground_truth;  ///< one rc3dGT message per line, as the monitor port sends
  std::ofstream server_log;    ///< simserver-lite --log
  bool open(const std::string& dir, std::string& error) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    ground_truth.open(dir + "/ground_truth.txt");
    server_log.open(dir + "/server_log.csv");
    if (!ground_truth || !server_log) {
      error = "cannot write into " + dir;
      return false;
    }
    server_log << server::ground_truth_log_header();
    return true;
  }
};

/// The agent's replies, as the server reads them: every command but (syn) waits
/// for the next StartCycle; a malformed command is dropped with a complaint.
void take_reply(std::string_view framed, server::Player& player, parser::EffectorMessage& scratch,
                std::ostream& err) {
  parser::FrameDecoder decoder;
  decoder.feed(framed);
  while (auto frame = decoder.next()) {
    parser::parse_effector_message(*frame, scratch);
    for (const auto& e : scratch.errors)
      err << "rc3d-episode: command dropped: " << e.reason << " (byte " << e.offset << ")\n";
    for (auto& command : scratch.commands)
      if (!std::holds_alternative<parser::command::Syn>(command))
        player.pending.push_back(std::move(command));
  }
}

agent::Options agent_options(const EpisodeOptions& o) {
  agent::Options a;
  a.team = "rc3d";
  a.unum = 1;
  a.robot_type = o.robot_type;
  a.scenario = o.scenario;
  a.sync = true;
  a.walk_params_path = o.walk_params;
  a.quiet = o.quiet;
  a.pose_source = o.pose_source;
  a.head_scan = o.head_scan;
  if (!o.out_dir.empty()) {
    a.log_path = o.out_dir + "/agent.csv";
    a.summary_path = o.out_dir + "/agent_summary.json";
    a.preview_gains_path = o.out_dir + "/preview_gains.csv";
  }
  return a;
}

}  // namespace

EpisodeResult run_episode(const EpisodeOptions& o, std::ostream& err) {
  EpisodeResult result;
  if (o.kickoff_cycle && *o.kickoff_cycle % 2 != 0) {
    result.agent_exit_code = agent::kExitUsage;
    result.error = "kick-off cycle " + std::to_string(*o.kickoff_cycle) +
                   " is odd: trainer commands run on monitor (even) cycles";
    return result;
  }
  EpisodeFiles files;
  if (!o.out_dir.empty() && !files.open(o.out_dir, result.error)) {
    result.agent_exit_code = agent::kExitUsage;
    return result;
  }
  const agent::Options agent_opts = agent_options(o);
  agent::AgentCycle agent(agent_opts, err);
  if (agent.finished()) {
    const auto s = agent.summary();
    result.agent_exit_code = s.exit_code;
    result.error = s.error;
    return result;
  }
  const auto& start = agent.scenario().start;

  server::ServerOptions sopts;
  sopts.sync_mode = true;
  sopts.noise = o.noise;
  sopts.seed = o.seed;
  sopts.percept_decimals = o.percept_decimals;
  server::Simulation sim(sopts);
  server::Player player;
  const std::vector<server::Player*> players{&player};
  parser::EffectorMessage scratch;
  const server::Complaint complain = [&](std::string_view reason) {
    err << "rc3d-episode: agent: " << reason << "\n";
  };

  take_reply(agent.start(), player, scratch, err);
  std::string next_percept;
  std::optional<std::uint64_t> kickoff_due = o.kickoff_cycle;
  std::optional<double> at_start_since_s;
  const auto wall0 = Clock::now();
  std::uint64_t cycle = 0;
  std::size_t next_push = 0;
  while (!agent.finished() && cycle < o.max_cycles) {
    ++cycle;
    // 1. StartCycle: the agent's commands, then the trainer's on monitor cycles.
    sim.execute_commands(player, complain);
    if (cycle % 2 == 0 && kickoff_due && cycle >= *kickoff_due && !result.kickoff_cycle) {
      sim.kick_off(server::Team::kLeft);
      sim.game.set_play_mode(parser::PlayMode::kPlayOn);
      result.kickoff_cycle = cycle;
    }
    if (cycle % 2 == 0 && result.kickoff_cycle)
      apply_due_pushes(agent.scenario(), 0.02 * static_cast<double>(cycle - *result.kickoff_cycle),
                       next_push, sim, player);
    sim.deliver_says(players);
    // 2. SenseAgent: the percept made at the end of the previous cycle; the reply
    //    runs at the next StartCycle.
    if (!next_percept.empty()) {
      take_reply(agent.on_bytes(next_percept), player, scratch, err);
      next_percept.clear();
    }
    // 3-4. Physics and referee.
    sim.physics_and_referee(players);
    // 5. EndCycle.
    next_percept = sim.make_percept(player);
    if (!player.robot) continue;
    const std::vector<server::GroundTruthEntry> entries{
        {player.team, player.unum, sim.world.ground_truth(*player.robot)}};
    if (files.ground_truth.is_open()) {
      files.ground_truth << server::ground_truth_message(sim.world.time_s(), entries,
                                                         sim.world.ball().p_world_m)
                         << '\n';
      files.server_log << server::ground_truth_log_rows(cycle, sim.world.time_s(),
                                                        sim.game.game_time_s(),
                                                        sim.game.play_mode(), entries,
                                                        sim.world.ball().p_world_m);
    }
    if (!kickoff_due) {
      const auto& p = entries.front().truth.torso.p_world_m;
      const double now_s = sim.world.time_s();
      if (std::hypot(p.x() - start.x_m, p.y() - start.y_m) < kAtStartRadius_m) {
        if (!at_start_since_s) at_start_since_s = now_s;
        if (now_s - *at_start_since_s >= kSettleAfterBeam_s - 1e-9) kickoff_due = cycle + 1;
      }
    }
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  result.cycles = cycle;
  result.simulated_s = sim.world.time_s();
  const auto s = agent.summary();
  result.agent_exit_code = s.exit_code;
  result.completed = s.completed;
  result.error = s.error;
  if (!agent.finished() && result.error.empty())
    result.error = "stopped after " + std::to_string(o.max_cycles) + " cycles (--max-cycles)";
  if (!agent_opts.summary_path.empty()) {
    std::ofstream out(agent_opts.summary_path);
    out << agent::to_json(s, agent_opts) << "\n";
  }
  return result;
}

}  // namespace rc3d::optimize
