#pragma once
// Private to rc3d_sim_server: the sessions and the Server's implementation, whose
// member functions live in one file per concern:
//   connections.cpp      listeners, accept, reads, write queues, closing
//   agent_sessions.cpp   an agent's messages in, its percepts out
//   monitor_sessions.cpp trainer commands in, monitor messages and rc3dGT out
//   server_log.cpp       log lines, the --log CSV and the --record game log
//   sync_schedule.cpp    when the next cycle runs (real-time timer, sync readiness)
//   cycle.cpp            one cycle in the order of server.hpp
//   server.cpp           the public Server
#include "rc3d/sim/server/server.hpp"

#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/server.hpp"
#include "rc3d/sim/server/game_log.hpp"
#include "rc3d/sim/server/monitor.hpp"
#include "rc3d/sim/server/simulation.hpp"

#include <chrono>
#include <cstdint>
#include <deque>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rc3d::sim::server {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

constexpr auto kCyclePeriod = std::chrono::milliseconds(20);
/// Sync mode: how often the wait loop looks again (logs, timeouts, grace).
constexpr auto kSyncPoll = std::chrono::milliseconds(20);
/// Sync mode: agents count as synced during their first 5 percept cycles.
constexpr std::uint64_t kSyncGraceCycles = 5;
/// A client that does not read: close it once this much output is queued.
constexpr std::size_t kMaxQueuedOutput = 8 * 1024 * 1024;
constexpr std::size_t kReadChunk = 64 * 1024;
/// Per connection: log every reason up to this many lines, then one in 1000.
constexpr std::uint64_t kLogBurst = 50;

/// "12.34": simulated or wall seconds in log lines.
std::string format_seconds(double t);

/// One TCP connection: its socket, the frames read and the bytes waiting to go out.
struct Connection {
  enum class Kind { kAgent, kMonitor };
  Connection(tcp::socket s, Kind k);

  Kind kind;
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
};

/// An agent connection: the transport and sync-mode state around the Player the
/// Simulation acts on.
struct AgentSession : Connection, Player {
  explicit AgentSession(tcp::socket s) : Connection(std::move(s), Kind::kAgent) {}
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
  /// (measured with two agents, python/rc3d/fidelity/two_agents.py: the second robot is built in
  /// the stock server's ODE trace one cycle after the first agent's init that arrived
  /// with its scene). The first agent's start-up is calibrated as a whole against the
  /// recordings (percept and monitor phases): 0, no wait.
  std::uint64_t first_cycle = 0;
  Clock::time_point waiting_since{};
  Clock::time_point last_wait_log{};
};

/// A monitor (or trainer) connection.
struct MonitorSession : Connection {
  explicit MonitorSession(tcp::socket s) : Connection(std::move(s), Kind::kMonitor) {}
  std::vector<TrainerCommand> pending;
  MonitorStream stream;
  bool full_requested = false;
  bool ground_truth = false;
  bool ground_truth_once = false;
};

struct Server::Impl : std::enable_shared_from_this<Server::Impl> {
  Impl(asio::io_context& io_context, const ServerOptions& opt, LogSink sink);

  asio::io_context& io;
  ServerOptions options;
  LogSink log_sink;
  tcp::acceptor agent_acceptor;
  tcp::acceptor monitor_acceptor;
  asio::steady_timer cycle_timer;
  asio::steady_timer wait_timer;
  Simulation sim;
  World& world = sim.world;
  std::map<std::uint64_t, std::shared_ptr<AgentSession>> agents;
  std::map<std::uint64_t, std::shared_ptr<MonitorSession>> monitors;
  std::uint64_t next_connection_id = 1;
  std::ofstream log_file;
  std::ofstream record_file;  ///< --record: the game log, when open
  GameLog game_log;
  ServerStats counters;
  bool finished = false;
  bool cycle_posted = false;
  bool waiting = false;
  Clock::time_point next_deadline{};

  // server_log.cpp
  void log(std::string_view text);
  void log_freeze(const SelfCollisionFreeze& f);
  void log_client(Connection& c, std::string_view kind, std::string_view reason);
  void write_log_row(const std::vector<GroundTruthEntry>& entries);
  void write_record_line(std::uint64_t cycle);

  // connections.cpp
  bool bind(tcp::acceptor& acceptor, std::uint16_t port, std::string& error);
  void shutdown();
  void post_shutdown();
  static void close_socket(Connection& c);
  void accept_agent();
  void accept_monitor();
  void send(Connection& c, std::string framed);
  void write_next(Connection& c);
  std::shared_ptr<Connection> shared_of(const Connection& c);
  void close_connection(const Connection& c, const std::string& reason);
  void read_agent(const std::shared_ptr<AgentSession>& agent);
  void read_monitor(const std::shared_ptr<MonitorSession>& monitor);
  void close_agent(std::uint64_t id, const std::string& reason);
  void close_monitor(std::uint64_t id, const std::string& reason);

  // agent_sessions.cpp
  void on_agent_connected(const std::shared_ptr<AgentSession>& agent);
  void on_agent_frame(AgentSession& agent, std::string_view frame);
  void execute_agent_commands(AgentSession& agent);
  std::vector<Player*> players();
  void sense_agents();
  void make_percept(AgentSession& agent);

  // monitor_sessions.cpp
  void on_monitor_frame(MonitorSession& monitor, std::string_view frame);
  void execute_trainer_commands();
  void apply(MonitorSession& monitor, const TrainerOutcome& outcome);
  MonitorGameInfo game_info() const;
  MonitorScene monitor_scene() const;
  std::string monitor_message(MonitorSession& monitor, bool force_full);
  std::vector<GroundTruthEntry> ground_truth_entries() const;
  void send_monitor_output(bool monitor_cycle, const std::vector<GroundTruthEntry>& entries);

  // sync_schedule.cpp
  enum class Readiness { kReady, kWaiting, kPaused };
  void start();
  void arm_cycle_timer();
  bool start_held() const;
  bool agent_ready(AgentSession& agent, Clock::time_point now, bool& any_active);
  Readiness sync_readiness();
  void schedule_sync_cycle();
  void run_paused_trainer();

  // cycle.cpp
  void run_cycle();
};

}  // namespace rc3d::sim::server
