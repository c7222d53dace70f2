#include "rc3d/optimize/episode.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <variant>
#include <vector>

#include "rc3d/agent/agent_cycle.hpp"
#include "rc3d/nao/world.hpp"
#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/server.hpp"
#include "rc3d/sim/server/monitor.hpp"
#include "rc3d/sim/server/trainer.hpp"
#include "rc3d/sim/server/simulation.hpp"

namespace rc3d::optimize {
namespace {

namespace server = sim::server;
using Clock = std::chrono::steady_clock;

/// The scenario's pushes due by `t_s` since PlayOn, each once, as the runner sends
/// them over the monitor port: (rc3dPush (team T)(unum N)(impulse x y 0)), an
/// impulse on the torso; a robot-frame direction turns with the torso's heading at
/// that moment.
std::vector<server::TrainerCommand> due_pushes(const scenario::Scenario& s, double t_s,
                                               std::size_t& next, const sim::World& world,
                                               const server::Player& player) {
  std::vector<server::TrainerCommand> commands;
  while (next < s.pushes.size() && s.pushes[next].t_s <= t_s + 1e-9) {
    const scenario::Push& p = s.pushes[next++];
    if (!player.robot) continue;
    const double heading = p.robot_frame ? world.ground_truth(*player.robot).yaw_rad : 0.0;
    const double a = heading + p.dir_rad;
    server::trainer::Push push;
    push.player.team = player.team;
    push.player.unum = player.unum;
    push.impulse_world_ns = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0) * p.impulse_ns;
    commands.emplace_back(push);
  }
  return commands;
}

using scenario::KickoffRule;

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
  a.kick_params_path = o.kick_params;
  a.get_up_params_path = o.get_up_params;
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

server::ServerOptions simulation_options(const EpisodeOptions& o) {
  server::ServerOptions sopts;
  sopts.sync_mode = true;
  sopts.noise = o.noise;
  sopts.seed = o.seed;
  sopts.percept_decimals = o.percept_decimals;
  return sopts;
}

/// The server's side of an episode: the Simulation with the one agent's Player and
/// the trainer the scenario runner would be (kick-off, pushes), cycle by cycle.
class ServerSide {
 public:
  ServerSide(const EpisodeOptions& o, const scenario::Scenario& scenario, std::ostream& err)
      : sim_(simulation_options(o)),
        scenario_(scenario),
        err_(err),
        kickoff_due_(o.kickoff_cycle),
        complain_agent_([&err](std::string_view reason) {
          err << "rc3d-episode: agent: " << reason << "\n";
        }),
        complain_trainer_([&err](std::string_view reason) {
          err << "rc3d-episode: trainer: " << reason << "\n";
        }) {}

  /// The agent's bytes, as the server reads them (see take_reply).
  void receive(std::string_view framed) { take_reply(framed, player_, scratch_, err_); }

  /// Steps 1-2 of cycle `cycle` (server.hpp): StartCycle (the agent's commands, then
  /// the trainer's on monitor cycles) and SenseAgent: returns the percept made at the
  /// end of the previous cycle, empty if none.
  std::string start_cycle(std::uint64_t cycle) {
    sim_.execute_commands(player_, complain_agent_);
    if (cycle % 2 == 0) trainer(cycle);
    sim_.deliver_says(players_);
    std::string percept = std::move(next_percept_);
    next_percept_.clear();
    return percept;
  }

  /// Steps 3-5: physics and referee, then EndCycle: the next percept, the ground
  /// truth of the cycle, and the runner's kick-off rule.
  void end_cycle(std::uint64_t cycle, EpisodeFiles& files) {
    sim_.physics_and_referee(players_);
    next_percept_ = sim_.make_percept(player_);
    if (!player_.robot) return;
    const std::vector<server::GroundTruthEntry> entries{
        {player_.team, player_.unum, sim_.world.ground_truth(*player_.robot)}};
    if (files.ground_truth.is_open()) {
      files.ground_truth << server::ground_truth_message(sim_.world.time_s(), entries,
                                                         sim_.world.ball().p_world_m)
                         << '\n';
      files.server_log << server::ground_truth_log_rows(cycle, sim_.world.time_s(),
                                                        sim_.game().game_time_s(),
                                                        sim_.game().play_mode(), entries,
                                                        sim_.world.ball().p_world_m);
    }
    if (!kickoff_due_) settle_rule(cycle, entries.front().truth.torso.p_world_m);
    if (kickoff_cycle_) track(entries.front().truth.torso.p_world_m.z(), cycle);
  }

  /// What the kick episodes score, in EpisodeResult terms.
  void fill(EpisodeResult& r) const {
    r.min_torso_z_m = min_torso_z_m_;
    if (scenario_.ball && kickoff_cycle_) r.ball = ball_;
  }

  std::optional<std::uint64_t> kickoff_cycle() const { return kickoff_cycle_; }
  double time_s() const { return sim_.world.time_s(); }

 private:
  /// The trainer's commands of a monitor cycle: (kickOff Left)(playMode PlayOn) once
  /// due, then the scenario's pushes as they fall due.
  void trainer(std::uint64_t cycle) {
    std::vector<server::TrainerCommand> commands;
    if (kickoff_due_ && cycle >= *kickoff_due_ && !kickoff_cycle_) {
      commands.emplace_back(server::trainer::KickOff{server::Team::kLeft});
      commands.emplace_back(server::trainer::SetPlayMode{parser::PlayMode::kPlayOn});
      if (scenario_.ball && player_.robot) commands.emplace_back(placed_ball(*scenario_.ball));
      kickoff_cycle_ = cycle;
    }
    if (kickoff_cycle_) {
      const double since_play_on_s = 0.02 * static_cast<double>(cycle - *kickoff_cycle_);
      for (auto& push : due_pushes(scenario_, since_play_on_s, next_push_, sim_.world, player_))
        commands.push_back(std::move(push));
    }
    for (const auto& command : commands) sim_.execute_trainer(command, players_, complain_trainer_);
  }

  /// The lowest torso, and the ball since it was placed.
  void track(double torso_z_m, std::uint64_t cycle) {
    if (!(torso_z_m >= min_torso_z_m_)) min_torso_z_m_ = torso_z_m;
    if (!scenario_.ball) return;
    const sim::BallTruth b = sim_.world.ball();
    ball_.final_x_m = b.p_world_m.x();
    ball_.final_y_m = b.p_world_m.y();
    ball_.final_speed_mps = b.v_world_mps.head<2>().norm();
    if (std::isnan(ball_.placed_x_m)) {  // the first EndCycle after the placement
      ball_.placed_x_m = ball_.final_x_m;
      ball_.placed_y_m = ball_.final_y_m;
      ball_.robot_yaw_rad = sim_.world.ground_truth(*player_.robot).yaw_rad;
    }
    if (!ball_.moved_s && std::hypot(ball_.final_x_m - ball_.placed_x_m,
                                     ball_.final_y_m - ball_.placed_y_m) > 0.02)
      ball_.moved_s = 0.02 * static_cast<double>(cycle - *kickoff_cycle_);
  }

  /// The scenario's ball placement from the torso's ground truth, at rest on the ground.
  server::trainer::Ball placed_ball(const scenario::BallPlacement& b) const {
    const sim::GroundTruth truth = sim_.world.ground_truth(*player_.robot);
    const double c = std::cos(truth.yaw_rad), s = std::sin(truth.yaw_rad);
    const Eigen::Vector3d& p = truth.torso.p_world_m;
    server::trainer::Ball ball;
    ball.p_world_m = Eigen::Vector3d(p.x() + c * b.forward_m - s * b.left_m,
                                     p.y() + s * b.forward_m + c * b.left_m, nao::Ball::kRadius_m);
    ball.v_world_mps = Eigen::Vector3d::Zero();
    return ball;
  }

  /// The runner's rule: kick off once the torso has been near the start for 1 s.
  void settle_rule(std::uint64_t cycle, const Eigen::Vector3d& p_torso_world_m) {
    const auto& start = scenario_.start;
    const double now_s = sim_.world.time_s();
    if (std::hypot(p_torso_world_m.x() - start.x_m, p_torso_world_m.y() - start.y_m) >=
        KickoffRule::kAtStartRadius_m)
      return;
    if (!at_start_since_s_) at_start_since_s_ = now_s;
    if (now_s - *at_start_since_s_ >= KickoffRule::kSettle_s - 1e-9) kickoff_due_ = cycle + 1;
  }

  server::Simulation sim_;
  server::Player player_;
  const std::vector<server::Player*> players_{&player_};
  const scenario::Scenario& scenario_;
  std::ostream& err_;
  parser::EffectorMessage scratch_;
  std::string next_percept_;
  std::optional<std::uint64_t> kickoff_due_;
  std::optional<std::uint64_t> kickoff_cycle_;
  std::optional<double> at_start_since_s_;
  std::size_t next_push_ = 0;
  EpisodeResult::Ball ball_;
  double min_torso_z_m_ = NAN;
  const server::Complaint complain_agent_;
  const server::Complaint complain_trainer_;
};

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
  ServerSide server_side(o, agent.scenario(), err);
  server_side.receive(agent.start());
  const auto wall0 = Clock::now();
  std::uint64_t cycle = 0;
  while (!agent.finished() && cycle < o.max_cycles) {
    ++cycle;
    // SenseAgent hands the agent its percept; the reply runs at the next StartCycle.
    if (const auto percept = server_side.start_cycle(cycle); !percept.empty())
      server_side.receive(agent.on_bytes(percept));
    server_side.end_cycle(cycle, files);
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  result.cycles = cycle;
  result.simulated_s = server_side.time_s();
  result.kickoff_cycle = server_side.kickoff_cycle();
  server_side.fill(result);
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
