#include "rc3d/sim/server/server.hpp"

#include <Eigen/Geometry>

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/server.hpp"
#include "rc3d/sim/server/game_state.hpp"
#include "rc3d/sim/server/hear.hpp"
#include "rc3d/sim/server/monitor.hpp"
#include "rc3d/sim/server/simulation.hpp"
#include "rc3d/sim/world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <type_traits>
#include <variant>

namespace rc3d::sim::server {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {

constexpr auto kCyclePeriod = std::chrono::milliseconds(20);
/// Sync mode: longest wait for an agent in its grace cycles (see server.hpp).
constexpr auto kSyncGraceWait = std::chrono::milliseconds(100);
/// Sync mode: how often the wait loop looks again (logs, timeouts, grace).
constexpr auto kSyncPoll = std::chrono::milliseconds(20);
/// Sync mode: agents count as synced during their first 5 percept cycles.
constexpr std::uint64_t kSyncGraceCycles = 5;
/// A client that does not read: close it once this much output is queued.
constexpr std::size_t kMaxQueuedOutput = 8 * 1024 * 1024;
constexpr std::size_t kReadChunk = 64 * 1024;
/// Per connection: log every reason up to this many lines, then one in 1000.
constexpr std::uint64_t kLogBurst = 50;

std::string endpoint_text(const tcp::socket& socket) {
  boost::system::error_code ec;
  const auto ep = socket.remote_endpoint(ec);
  if (ec) return "?";
  std::ostringstream out;
  out << ep.address().to_string() << ':' << ep.port();
  return out.str();
}

std::string format_seconds(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", t);
  return buffer;
}

}  // namespace

struct Connection {
  std::uint64_t id = 0;
  tcp::socket socket;
  std::string peer;
  parser::FrameDecoder decoder;
  std::vector<char> read_buffer = std::vector<char>(kReadChunk);
  std::deque<std::string> out_queue;
  std::size_t out_bytes = 0;
  bool writing = false;
  bool open = true;
  std::uint64_t log_lines = 0;

  explicit Connection(tcp::socket s) : socket(std::move(s)), peer(endpoint_text(socket)) {}
};

/// An agent connection: the transport and sync-mode state around the Player the
/// Simulation acts on.
struct AgentSession : Connection, Player {
  using Connection::Connection;
  parser::EffectorMessage scratch;
  bool any_frame = false;  ///< has sent at least one complete message
  std::uint64_t frames_received = 0;
  bool synced = false;               ///< (syn) since the last percept was made
  bool frame_since_percept = false;  ///< any message since the last percept was sent
  bool grace_expired = false;
  std::uint64_t percepts_sent = 0;
  std::string next_percept;  ///< framed, made at EndCycle, sent at the next SenseAgent
  std::string last_percept;  ///< framed, the last one sent (repeated after kill)
  Clock::time_point connected_at{};
  /// The first cycle whose StartCycle executes this agent's messages. SimSpark's
  /// StartCycle reads the existing clients first (waiting for them in sync mode) and
  /// accepts new ones after (NetControl::StartCycle), so a connection accepted while a
  /// cycle waits for other agents has its messages read from the cycle after that one
  /// (measured with two agents, fidelity/two_agents.py: the second robot is built in
  /// the stock server's ODE trace one cycle after the first agent's init that arrived
  /// with its scene). The first agent's start-up is calibrated as a whole against the
  /// recordings (percept and monitor phases): 0, no wait.
  std::uint64_t first_cycle = 0;
  Clock::time_point waiting_since{};
  Clock::time_point last_wait_log{};
};

struct MonitorSession : Connection {
  using Connection::Connection;
  std::vector<TrainerCommand> pending;
  MonitorGameSent game_sent;
  MonitorSceneWriter scene;
  bool full_requested = false;
  bool ground_truth = false;
  bool ground_truth_once = false;
};

struct Server::Impl : std::enable_shared_from_this<Server::Impl> {
  Impl(asio::io_context& io_context, const ServerOptions& opt, LogSink sink)
      : io(io_context),
        options(opt),
        log_sink(std::move(sink)),
        agent_acceptor(io_context),
        monitor_acceptor(io_context),
        cycle_timer(io_context),
        wait_timer(io_context),
        sim(opt) {}

  asio::io_context& io;
  ServerOptions options;
  LogSink log_sink;
  tcp::acceptor agent_acceptor;
  tcp::acceptor monitor_acceptor;
  asio::steady_timer cycle_timer;
  asio::steady_timer wait_timer;
  Simulation sim;
  World& world = sim.world;
  std::mt19937_64& rng = sim.rng;
  TeamRegistry& teams = sim.teams;
  GameControl& game = sim.game;
  std::map<std::uint64_t, std::shared_ptr<AgentSession>> agents;
  std::map<std::uint64_t, std::shared_ptr<MonitorSession>> monitors;
  std::uint64_t next_connection_id = 1;
  std::ofstream log_file;
  ServerStats counters;
  bool finished = false;
  bool cycle_posted = false;
  bool waiting = false;
  Clock::time_point next_deadline{};
  std::optional<std::pair<Team, int>> selected;

  // ------------------------------------------------------------------ logging

  void log(std::string_view text) {
    if (log_sink) {
      log_sink(text);
    } else {
      std::cerr << text << '\n';
    }
  }

  /// As the stock server's PrintSelfCollisions line, once per freeze.
  void log_freeze(const SelfCollisionFreeze& f) {
    static const nao::RobotModel names = nao::make_robot_model(nao::RobotType::kType0);
    std::ostringstream line;
    line << "simserver-lite: self-collision at game time " << f.game_time_s << ": player "
         << f.player->unum << (f.player->team == Team::kRight ? " (right)" : " (left)") << ", "
         << names.body(f.a).name << " and " << names.body(f.b).name
         << ": their joints frozen for 1 s";
    log(line.str());
  }

  void log_client(Connection& c, std::string_view kind, std::string_view reason) {
    ++counters.errors_logged;
    ++c.log_lines;
    if (c.log_lines > kLogBurst && c.log_lines % 1000 != 0) return;
    std::string line = "simserver-lite: ";
    line += kind;
    line += ' ';
    line += c.peer;
    line += " (#" + std::to_string(c.id) + "): ";
    line += reason;
    if (c.log_lines == kLogBurst) line += " [further messages of this client: 1 in 1000]";
    log(line);
  }

  // ------------------------------------------------------------------ setup

  bool bind(tcp::acceptor& acceptor, std::uint16_t port, std::string& error) {
    boost::system::error_code ec;
    const auto address = asio::ip::make_address(options.bind_address, ec);
    if (ec) {
      error = "bad --bind address '" + options.bind_address + "': " + ec.message();
      return false;
    }
    const tcp::endpoint endpoint(address, port);
    acceptor.open(endpoint.protocol(), ec);
    if (!ec) acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
    if (!ec) acceptor.bind(endpoint, ec);
    if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
    if (ec) {
      error = "cannot listen on " + options.bind_address + ":" + std::to_string(port) + ": " +
              ec.message();
      return false;
    }
    return true;
  }

  void start() {
    accept_agent();
    accept_monitor();
    if (options.sync_mode) {
      schedule_sync_cycle();
    } else {
      next_deadline = Clock::now() + kCyclePeriod;
      arm_cycle_timer();
    }
  }

  void shutdown() {
    if (finished) return;
    finished = true;
    boost::system::error_code ec;
    agent_acceptor.close(ec);
    monitor_acceptor.close(ec);
    cycle_timer.cancel();
    wait_timer.cancel();
    for (auto& [id, agent] : agents) close_socket(*agent);
    for (auto& [id, monitor] : monitors) close_socket(*monitor);
    for (auto& [id, agent] : agents)
      if (agent->robot) world.remove_robot(*agent->robot);
    counters.agents_closed += agents.size();
    agents.clear();
    monitors.clear();
    if (log_file.is_open()) log_file.flush();
  }

  static void close_socket(Connection& c) {
    c.open = false;
    boost::system::error_code ec;
    c.socket.shutdown(tcp::socket::shutdown_both, ec);
    c.socket.close(ec);
  }

  // ------------------------------------------------------------------ accept

  void accept_agent() {
    agent_acceptor.async_accept(
        [self = shared_from_this()](boost::system::error_code ec, tcp::socket socket) {
          if (self->finished) return;
          if (!ec) {
            socket.set_option(tcp::no_delay(true), ec);
            auto agent = std::make_shared<AgentSession>(std::move(socket));
            agent->id = self->next_connection_id++;
            agent->connected_at = Clock::now();
            if (!self->agents.empty()) agent->first_cycle = self->counters.cycles + 2;
            agent->waiting_since = agent->connected_at;
            agent->last_wait_log = agent->waiting_since;
            self->agents.emplace(agent->id, agent);
            ++self->counters.agents_connected;
            self->log("simserver-lite: agent " + agent->peer + " (#" + std::to_string(agent->id) +
                      ") connected");
            self->read_agent(agent);
          } else if (ec != asio::error::operation_aborted) {
            self->log("simserver-lite: agent accept failed: " + ec.message());
          }
          self->accept_agent();
          if (self->options.sync_mode) self->schedule_sync_cycle();
        });
  }

  void accept_monitor() {
    monitor_acceptor.async_accept(
        [self = shared_from_this()](boost::system::error_code ec, tcp::socket socket) {
          if (self->finished) return;
          if (!ec) {
            socket.set_option(tcp::no_delay(true), ec);
            auto monitor = std::make_shared<MonitorSession>(std::move(socket));
            monitor->id = self->next_connection_id++;
            self->monitors.emplace(monitor->id, monitor);
            self->log("simserver-lite: monitor " + monitor->peer + " (#" +
                      std::to_string(monitor->id) + ") connected");
            // §10.1: a full state right away.
            self->send(*monitor, self->monitor_message(*monitor, true));
            self->read_monitor(monitor);
          } else if (ec != asio::error::operation_aborted) {
            self->log("simserver-lite: monitor accept failed: " + ec.message());
          }
          self->accept_monitor();
        });
  }

  // ------------------------------------------------------------------ I/O

  template <typename Session>
  void send(Session& c, std::string framed) {
    if (!c.open) return;
    c.out_bytes += framed.size();
    c.out_queue.push_back(std::move(framed));
    if (c.out_bytes > kMaxQueuedOutput) {
      // Closed later: send() runs inside loops over the sessions.
      c.open = false;
      asio::post(io, [self = shared_from_this(), id = c.id,
                      reason = "does not read its messages (" + std::to_string(c.out_bytes) +
                               " bytes queued): connection closed"] {
        if constexpr (std::is_same_v<Session, AgentSession>) {
          if (self->agents.count(id)) self->close_agent(id, reason);
        } else {
          if (self->monitors.count(id)) self->close_monitor(id, reason);
        }
      });
      return;
    }
    if (!c.writing) write_next(c);
  }

  template <typename Session>
  void write_next(Session& c) {
    if (!c.open || c.out_queue.empty()) {
      c.writing = false;
      return;
    }
    c.writing = true;
    auto keep = shared_of(c);
    asio::async_write(c.socket, asio::buffer(c.out_queue.front()),
                      [self = shared_from_this(), keep](boost::system::error_code ec, std::size_t) {
                        auto& session = *keep;
                        if (!session.open) return;
                        session.out_bytes -= session.out_queue.front().size();
                        session.out_queue.pop_front();
                        if (ec) {
                          self->log_client(session, "client",
                                           "write failed (" + ec.message() + "): closed");
                          self->drop(session);
                          return;
                        }
                        self->write_next(session);
                      });
  }

  std::shared_ptr<AgentSession> shared_of(AgentSession& a) { return agents.at(a.id); }
  std::shared_ptr<MonitorSession> shared_of(MonitorSession& m) { return monitors.at(m.id); }

  void drop(AgentSession& a) { close_agent(a.id, ""); }
  void drop(MonitorSession& m) { close_monitor(m.id, ""); }

  void read_agent(const std::shared_ptr<AgentSession>& agent) {
    agent->socket.async_read_some(
        asio::buffer(agent->read_buffer),
        [self = shared_from_this(), agent](boost::system::error_code ec, std::size_t n) {
          if (!agent->open || self->finished) return;
          if (ec) {
            std::string reason =
                ec == asio::error::eof ? "disconnected" : "connection lost (" + ec.message() + ")";
            if (const auto partial = agent->decoder.buffered_bytes(); partial > 0)
              reason +=
                  "; " + std::to_string(partial) + " bytes of an incomplete message discarded";
            self->close_agent(agent->id, reason);
            return;
          }
          agent->decoder.feed(std::string_view(agent->read_buffer.data(), n));
          while (auto frame = agent->decoder.next()) self->on_agent_frame(*agent, *frame);
          if (agent->decoder.failed()) {
            // The real server would wait forever for the announced bytes; a stuck
            // connection helps nobody, so it is closed with the reason.
            self->close_agent(agent->id, "bad frame: " + agent->decoder.error()->reason +
                                             " (at stream byte " +
                                             std::to_string(agent->decoder.error()->offset) +
                                             "): connection closed");
            return;
          }
          self->read_agent(agent);
          if (self->options.sync_mode) self->schedule_sync_cycle();
        });
  }

  void read_monitor(const std::shared_ptr<MonitorSession>& monitor) {
    monitor->socket.async_read_some(
        asio::buffer(monitor->read_buffer),
        [self = shared_from_this(), monitor](boost::system::error_code ec, std::size_t n) {
          if (!monitor->open || self->finished) return;
          if (ec) {
            self->close_monitor(monitor->id, ec == asio::error::eof
                                                 ? "disconnected"
                                                 : "connection lost (" + ec.message() + ")");
            return;
          }
          monitor->decoder.feed(std::string_view(monitor->read_buffer.data(), n));
          while (auto frame = monitor->decoder.next()) {
            auto message = parse_trainer_message(*frame);
            for (const auto& error : message.errors) self->log_client(*monitor, "monitor", error);
            for (auto& command : message.commands) monitor->pending.push_back(std::move(command));
          }
          if (monitor->decoder.failed()) {
            self->close_monitor(monitor->id, "bad frame: " + monitor->decoder.error()->reason +
                                                 ": connection closed");
            return;
          }
          self->read_monitor(monitor);
        });
  }

  void close_agent(std::uint64_t id, const std::string& reason) {
    const auto it = agents.find(id);
    if (it == agents.end()) return;
    auto agent = it->second;
    if (!reason.empty()) log_client(*agent, "agent", reason);
    close_socket(*agent);
    if (agent->robot) log("simserver-lite: agent #" + std::to_string(id) + ": robot removed");
    sim.remove_player(*agent);
    agents.erase(it);
    ++counters.agents_closed;
    if (options.sync_mode && !finished) schedule_sync_cycle();
  }

  void close_monitor(std::uint64_t id, const std::string& reason) {
    const auto it = monitors.find(id);
    if (it == monitors.end()) return;
    if (!reason.empty()) log_client(*it->second, "monitor", reason);
    close_socket(*it->second);
    monitors.erase(it);
  }

  // ------------------------------------------------------------------ agent input

  void on_agent_frame(AgentSession& agent, std::string_view frame) {
    agent.any_frame = true;
    ++agent.frames_received;
    agent.frame_since_percept = true;
    parser::parse_effector_message(frame, agent.scratch);
    for (const auto& error : agent.scratch.errors)
      log_client(agent, "agent",
                 "command dropped: " + error.reason + " (byte " + std::to_string(error.offset) +
                     " of a " + std::to_string(frame.size()) + "-byte message)");
    for (auto& command : agent.scratch.commands) {
      if (std::holds_alternative<parser::command::Syn>(command)) {
        agent.synced = true;
      } else {
        agent.pending.push_back(std::move(command));
      }
    }
  }

  /// StartCycle for one agent: execute its commands in arrival order.
  void execute_agent_commands(AgentSession& agent) {
    sim.execute_commands(agent, [&](std::string_view reason) { log_client(agent, "agent", reason); });
  }

  /// Connected agents, in connection order (the Simulation's view of them).
  std::vector<Player*> players() {
    std::vector<Player*> list;
    list.reserve(agents.size());
    for (auto& [id, agent] : agents) list.push_back(agent.get());
    return list;
  }

  // ------------------------------------------------------------------ trainer

  AgentSession* find_player(Team team, int unum) {
    for (auto& [id, agent] : agents)
      if (agent->robot && agent->team == team && agent->unum == unum) return agent.get();
    return nullptr;
  }

  /// The player a PlayerRef names, or the selected one when it is incomplete.
  AgentSession* resolve(const trainer::PlayerRef& ref) {
    if (ref.complete()) return find_player(*ref.team, *ref.unum);
    if (selected) return find_player(selected->first, selected->second);
    return nullptr;
  }

  void execute_trainer(MonitorSession& monitor, TrainerCommand& command) {
    std::visit(
        [&](auto& c) {
          using T = std::decay_t<decltype(c)>;
          if constexpr (std::is_same_v<T, trainer::SetPlayMode>) {
            game.set_play_mode(c.mode);
          } else if constexpr (std::is_same_v<T, trainer::KickOff>) {
            sim.kick_off(c.team);
          } else if constexpr (std::is_same_v<T, trainer::DropBall>) {
            // Simplified: the ball is put on the ground inside the field at rest and
            // play goes on; players are not cleared and penalty areas not avoided.
            auto ball = world.ball().p_world_m;
            ball.x() = std::clamp(ball.x(), -nao::Field::kHalfLength_m, nao::Field::kHalfLength_m);
            ball.y() = std::clamp(ball.y(), -nao::Field::kHalfWidth_m, nao::Field::kHalfWidth_m);
            ball.z() = nao::Ball::kRadius_m;
            world.place_ball(ball);
            game.set_play_mode(PlayMode::kPlayOn);
          } else if constexpr (std::is_same_v<T, trainer::Ball>) {
            const auto now = world.ball();
            world.place_ball(
                c.p_world_m.value_or(now.p_world_m),
                c.v_world_mps.value_or(c.p_world_m ? Eigen::Vector3d::Zero() : now.v_world_mps));
          } else if constexpr (std::is_same_v<T, trainer::Agent>) {
            if (!c.player.complete()) {
              selected.reset();  // upstream: agent without both only clears the selection
              return;
            }
            AgentSession* agent = find_player(*c.player.team, *c.player.unum);
            if (!agent) {
              log_client(monitor, "monitor", "agent: no such player");
              return;
            }
            if (c.move) {
              const auto& m = *c.move;
              world.place_robot(*agent->robot, m[0], m[1], m[2], world_yaw_from_trainer_move(m[3]));
            } else if (c.p_world_m) {
              world.translate_robot(*agent->robot, c.p_world_m->x(), c.p_world_m->y(),
                                    c.p_world_m->z());
            }
          } else if constexpr (std::is_same_v<T, trainer::Select>) {
            if (c.player.unum && *c.player.unum == -1) {
              selected.reset();
            } else if (c.player.complete()) {
              selected = std::make_pair(*c.player.team, *c.player.unum);
            } else {
              select_next();
            }
          } else if constexpr (std::is_same_v<T, trainer::Kill>) {
            AgentSession* agent = resolve(c.player);
            if (!agent) {
              log_client(monitor, "monitor", "kill: no such player");
              return;
            }
            kill(*agent);
          } else if constexpr (std::is_same_v<T, trainer::Repos>) {
            AgentSession* agent = resolve(c.player);
            if (!agent) {
              log_client(monitor, "monitor", "repos: no such player");
              return;
            }
            // A safe place outside the field near the ball: beside the touch line on
            // the robot's side of the field, level with the ball.
            const auto ball = world.ball().p_world_m;
            const auto truth = world.ground_truth(*agent->robot);
            const double y =
                (truth.torso.p_world_m.y() >= 0 ? 1.0 : -1.0) * (nao::Field::kHalfWidth_m + 0.5);
            world.place_robot(*agent->robot, ball.x(), y, nao::Placement::kAgentRadius_m,
                              truth.yaw_rad);
          } else if constexpr (std::is_same_v<T, trainer::Time>) {
            game.set_time(c.game_time_s);
          } else if constexpr (std::is_same_v<T, trainer::Score>) {
            game.set_score(c.left, c.right);
          } else if constexpr (std::is_same_v<T, trainer::ReqFullState>) {
            monitor.full_requested = true;
          } else if constexpr (std::is_same_v<T, trainer::KillSim>) {
            log("simserver-lite: killsim from monitor " + monitor.peer);
            post_shutdown();
          } else if constexpr (std::is_same_v<T, trainer::Push>) {
            AgentSession* agent = find_player(*c.player.team, *c.player.unum);
            if (!agent) {
              log_client(monitor, "monitor", "rc3dPush: no such player");
              return;
            }
            world.push_robot(*agent->robot, c.impulse_world_ns);
          } else if constexpr (std::is_same_v<T, trainer::GroundTruthStream>) {
            monitor.ground_truth = c.mode == trainer::GroundTruthStream::Mode::kOn;
            monitor.ground_truth_once = c.mode == trainer::GroundTruthStream::Mode::kOnce;
          } else {
            // GetAck, Ignored: no effect (as upstream with the default monitor system).
          }
        },
        command);
  }

  void select_next() {
    std::vector<std::pair<Team, int>> players;
    for (auto& [id, agent] : agents)
      if (agent->robot && agent->team != Team::kNone)
        players.emplace_back(agent->team, agent->unum);
    if (players.empty()) {
      selected.reset();
      return;
    }
    std::sort(players.begin(), players.end());
    auto it =
        selected ? std::upper_bound(players.begin(), players.end(), *selected) : players.begin();
    selected = it == players.end() ? players.front() : *it;
  }

  void kill(AgentSession& agent) {
    log("simserver-lite: agent #" + std::to_string(agent.id) + " killed by the trainer");
    sim.remove_player(agent);
    agent.killed = true;
    agent.next_percept.clear();
  }

  void execute_trainer_commands() {
    for (auto& [id, monitor] : monitors) {
      auto commands = std::move(monitor->pending);
      monitor->pending.clear();
      for (auto& command : commands) execute_trainer(*monitor, command);
      if (finished) return;
    }
  }

  void post_shutdown() {
    asio::post(io, [self = shared_from_this()] { self->shutdown(); });
  }

  // ------------------------------------------------------------------ monitor output

  MonitorGameInfo game_info() const {
    MonitorGameInfo info;
    info.game_time_s = game.game_time_s();
    info.team_left = teams.name(Team::kLeft);
    info.team_right = teams.name(Team::kRight);
    info.half = game.half();
    info.score_left = game.score_left();
    info.score_right = game.score_right();
    info.play_mode = game.play_mode();
    return info;
  }

  MonitorScene monitor_scene() const {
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

  std::string monitor_message(MonitorSession& monitor, bool force_full) {
    const auto scene = monitor_scene();
    const auto info = game_info();
    const bool full = force_full || monitor.full_requested || !monitor.scene.same_structure(scene);
    monitor.full_requested = false;
    std::string payload;
    if (full) {
      payload = monitor_game_full(info, monitor.game_sent);
      payload += "(RSG 0 1)";
      payload += monitor.scene.full(scene);
    } else {
      payload = monitor_game_update(info, monitor.game_sent);
      payload += "(RDS 0 1)";
      payload += monitor.scene.update(scene);
    }
    return parser::encode_frame(payload);
  }

  std::vector<GroundTruthEntry> ground_truth_entries() const {
    std::vector<GroundTruthEntry> entries;
    for (const auto& [id, agent] : agents) {
      if (!agent->robot) continue;
      entries.push_back(
          GroundTruthEntry{agent->team, agent->unum, world.ground_truth(*agent->robot)});
    }
    return entries;
  }

  void write_log_row(const std::vector<GroundTruthEntry>& entries) {
    if (!log_file.is_open()) return;
    log_file << ground_truth_log_rows(counters.cycles, world.time_s(), game.game_time_s(),
                                      game.play_mode(), entries, world.ball().p_world_m);
  }

  // ------------------------------------------------------------------ the cycle

  void run_cycle() {
    cycle_posted = false;
    if (finished) return;
    const std::uint64_t cycle = ++counters.cycles;
    const bool monitor_cycle = cycle % 2 == 0;

    // 1. StartCycle.
    for (auto& [id, agent] : agents)
      if (cycle >= agent->first_cycle) execute_agent_commands(*agent);
    if (monitor_cycle) execute_trainer_commands();
    if (finished) return;
    const std::vector<Player*> cycle_players = players();
    sim.deliver_says(cycle_players);

    // 2. SenseAgent.
    for (auto& [id, agent] : agents) {
      if (agent->killed) {
        // Upstream keeps re-sending the last percept verbatim after a kill.
        if (!agent->last_percept.empty()) {
          send(*agent, agent->last_percept);
          ++agent->percepts_sent;
          agent->synced = false;
        }
        continue;
      }
      if (agent->next_percept.empty()) continue;
      agent->last_percept = std::move(agent->next_percept);
      agent->next_percept.clear();
      agent->frame_since_percept = false;
      agent->grace_expired = false;
      ++agent->percepts_sent;
      send(*agent, agent->last_percept);
    }
    // send() may have dropped a client that does not read.

    // 3. Physics, 4. game control.
    // (A client dropped by send() is closed later, from the io_context: the list holds.)
    for (const auto& f : sim.physics_and_referee(cycle_players)) log_freeze(f);

    // 5. EndCycle.
    for (auto& [id, agent] : agents) make_percept(*agent);
    const auto entries = ground_truth_entries();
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
    write_log_row(entries);

    if (options.duration_s && world.time_s() >= *options.duration_s - 1e-9) {
      log("simserver-lite: --duration " + format_seconds(*options.duration_s) +
          " s reached after " + std::to_string(cycle) + " cycles");
      // Let the last percepts and monitor messages go out first.
      post_shutdown();
      return;
    }
    if (options.sync_mode) schedule_sync_cycle();
  }

  void make_percept(AgentSession& agent) {
    std::string framed = sim.make_percept(agent);
    if (framed.empty()) return;
    agent.next_percept = std::move(framed);
    agent.synced = false;
  }

  // ------------------------------------------------------------------ scheduling

  void arm_cycle_timer() {
    cycle_timer.expires_at(next_deadline);
    cycle_timer.async_wait([self = shared_from_this()](boost::system::error_code ec) {
      if (ec || self->finished) return;
      self->run_cycle();
      // No catch-up after a slow cycle: surplus real time is discarded (§2.1).
      self->next_deadline = std::max(self->next_deadline + kCyclePeriod, Clock::now());
      if (!self->finished) self->arm_cycle_timer();
    });
  }

  enum class Readiness { kReady, kWaiting, kPaused };

  /// Sync mode: may the next cycle start? Handles grace, logs and timeouts.
  Readiness sync_readiness() {
    const auto now = Clock::now();
    bool any_active = false;
    bool all_ready = true;
    std::vector<std::uint64_t> timed_out;
    for (auto& [id, agent] : agents) {
      bool ready = true;
      if (agent->killed) {
        // Its client still gets the last percept each cycle; wait for its (syn) as
        // for any agent (it is not in the grace period any more).
        ready = agent->synced || agent->percepts_sent == 0;
        any_active = true;
      } else if (!agent->robot) {
        const bool scene_pending = !agent->pending.empty();
        if (!agent->any_frame) {
          // A new connection: wait (briefly) for its first message so that the
          // cycle of its scene does not depend on timing; a client that connects
          // and stays silent (a port probe) must not stop the simulation.
          ready = now - agent->connected_at >= kSyncGraceWait;
          any_active = !ready;
        } else if (scene_pending) {
          any_active = true;
        }
      } else {
        any_active = true;
        if (agent->percepts_sent == 0 || agent->synced) {
          ready = true;
        } else if (agent->percepts_made <= kSyncGraceCycles) {
          ready = agent->frame_since_percept || agent->grace_expired ||
                  now - agent->waiting_since >= kSyncGraceWait;
          if (ready && !agent->frame_since_percept) agent->grace_expired = true;
        } else {
          ready = false;
        }
      }
      if (ready) {
        agent->waiting_since = now;
        agent->last_wait_log = now;
        continue;
      }
      all_ready = false;
      const auto waited = std::chrono::duration<double>(now - agent->waiting_since).count();
      if (options.sync_timeout_s > 0 && waited >= options.sync_timeout_s) {
        timed_out.push_back(id);
      } else if (now - agent->last_wait_log >= std::chrono::seconds(1)) {
        agent->last_wait_log = now;
        log_client(*agent, "agent",
                   "sync mode: waiting for (syn) for " + format_seconds(waited) + " s (" +
                       std::to_string(agent->percepts_sent) + " percepts sent, " +
                       std::to_string(agent->frames_received) + " messages received)");
      }
    }
    for (const auto id : timed_out)
      close_agent(id, "sync mode: no (syn) for " + format_seconds(options.sync_timeout_s) +
                          " s (--sync-timeout): connection closed");
    if (!timed_out.empty()) return sync_readiness();
    if (!any_active) return Readiness::kPaused;
    return all_ready ? Readiness::kReady : Readiness::kWaiting;
  }

  void schedule_sync_cycle() {
    if (finished || cycle_posted) return;
    switch (sync_readiness()) {
      case Readiness::kReady:
        cycle_posted = true;
        asio::post(io, [self = shared_from_this()] { self->run_cycle(); });
        return;
      case Readiness::kPaused:
      case Readiness::kWaiting:
        if (!waiting) {
          waiting = true;
          wait_timer.expires_after(kSyncPoll);
          wait_timer.async_wait([self = shared_from_this()](boost::system::error_code ec) {
            self->waiting = false;
            if (ec || self->finished) return;
            // Paused (no active agent): trainer commands still work.
            if (self->sync_readiness() == Readiness::kPaused) self->run_paused_trainer();
            self->schedule_sync_cycle();
          });
        }
        return;
    }
  }

  void run_paused_trainer() {
    bool any = false;
    for (auto& [id, monitor] : monitors) any = any || !monitor->pending.empty();
    if (!any) return;
    execute_trainer_commands();
    if (finished) return;
    for (auto& [id, monitor] : monitors) send(*monitor, monitor_message(*monitor, false));
  }
};

// ------------------------------------------------------------------ Server

Server::Server(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Server::~Server() {
  if (impl_) impl_->shutdown();
}

std::unique_ptr<Server> Server::create(asio::io_context& io, const ServerOptions& options,
                                       LogSink log, std::string& error) {
  auto impl = std::make_unique<Impl>(io, options, std::move(log));
  if (!impl->bind(impl->agent_acceptor, options.agent_port, error)) return nullptr;
  if (!impl->bind(impl->monitor_acceptor, options.monitor_port, error)) return nullptr;
  if (!options.log_path.empty()) {
    impl->log_file.open(options.log_path, std::ios::out | std::ios::trunc);
    if (!impl->log_file) {
      error = "cannot write --log file '" + options.log_path + "'";
      return nullptr;
    }
    impl->log_file << ground_truth_log_header();
  }
  return std::unique_ptr<Server>(new Server(std::move(impl)));
}

std::uint16_t Server::agent_port() const {
  boost::system::error_code ec;
  return impl_->agent_acceptor.local_endpoint(ec).port();
}

std::uint16_t Server::monitor_port() const {
  boost::system::error_code ec;
  return impl_->monitor_acceptor.local_endpoint(ec).port();
}

void Server::start() {
  impl_->start();
}

void Server::stop() {
  asio::post(impl_->io, [impl = impl_] { impl->shutdown(); });
}

bool Server::finished() const {
  return impl_->finished;
}

ServerStats Server::stats() const {
  ServerStats s = impl_->counters;
  s.agents_open = impl_->agents.size();
  s.monitors_open = impl_->monitors.size();
  s.robots = impl_->world.robots().size();
  return s;
}

}  // namespace rc3d::sim::server
