#pragma once
// simserver-lite's server: the agent port and the monitor port (Boost.Asio, one
// thread), agent sessions and the connection sequence of protocol.md §3, the cycle
// of §2.2 in real-time or sync mode, the referee of game_state.hpp, trainer
// commands and the rc3dGT ground-truth stream (monitor.hpp).
//
// Cycle k (protocol.md §2.2):
//   1. StartCycle: every command received since the previous StartCycle is
//      executed in arrival order (scene, init, beam, hinge, say; trainer commands
//      on monitor cycles, i.e. every 2nd cycle).
//   2. SenseAgent: each agent gets the percept made at the end of cycle k-1.
//   3. Physics: World::step() (one dWorldStep of 0.02 s).
//   4. Game control (clock, play mode, ball on the centre spot before kick-off).
//   5. EndCycle: the percepts of cycle k are made (sent in step 2 of cycle k+1);
//      monitor messages (every 2nd cycle), rc3dGT (every cycle), the --log row,
//      the --record line (every 10th cycle, game_log.hpp).
// So a command sent after percept k first shows in percept k+2, as upstream.
//
// Sync mode (--sync): cycle k+1 starts once every agent has sent (syn) after the
// percept made at the end of cycle k-1 (i.e. in reply to the last percept it
// received), with no 20 ms padding. Policies where upstream is silent or unsafe:
//  - An agent's first percept is never waited for (it has not received anything).
//  - Grace (upstream: an agent counts as synced during its first 5 percept
//    cycles): during those cycles the server waits for *any* message (not only
//    (syn)) in reply to the previous percept, at most the grace wait
//    (ServerOptions::sync_grace_wait_s, 100 ms), then goes on. Upstream does not
//    wait at all, which makes the cycle in which e.g. `init` lands depend on
//    timing; this keeps sync mode deterministic for agents that answer every
//    percept within the grace wait (and send `scene` right after connecting), and
//    agents that do not still run.
//  - A connection that has not sent its first message yet is waited for, at most
//    the grace wait after it connected (so the cycle in which `scene` runs does not
//    depend on timing, while a silent port probe cannot stop the simulation).
//  - Start hold (ServerOptions::sync_start_agents N, off by default): no first
//    cycle before N agent connections have each sent a message, so that agents that
//    connect together start in the same cycles whatever the timing (the first
//    connection's scene runs in cycle 1, the others' in cycle 2: see
//    AgentSession::first_cycle).
//  - An agent killed by the trainer keeps getting its last percept and is waited
//    for like any agent.
//  - A silent agent: the server keeps waiting (as upstream) and logs once a second;
//    with --sync-timeout S it closes that agent's connection after S seconds.
//  - No agent connected (or none with a body / a pending scene), or the start
//    held: the simulation is paused; trainer commands are still executed every 20 ms.

// Boost 1.74 asio/awaitable.hpp uses std::exchange without <utility> (C++20, gcc 12).
#include <utility>

#include <boost/asio.hpp>

#include "rc3d/sim/server/options.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace rc3d::sim::server {

/// Receives every log line (without a trailing newline). Default: stderr.
using LogSink = std::function<void(std::string_view)>;

/// Counters for tests and the benchmark.
struct ServerStats {
  std::uint64_t cycles = 0;            ///< cycles run
  std::uint64_t agents_connected = 0;  ///< agent connections accepted so far
  std::uint64_t agents_closed = 0;     ///< agent connections closed so far
  std::size_t agents_open = 0;         ///< agent connections open now
  std::size_t robots = 0;              ///< robots in the world now
  std::size_t monitors_open = 0;
  /// Monitor messages read so far; their commands run at the next monitor cycle.
  std::uint64_t monitor_messages_received = 0;
  std::uint64_t errors_logged = 0;  ///< log lines about bad input or closed connections
};

class Server {
 public:
  /// Binds both ports on `options.bind_address` (port 0 = ephemeral) and opens the
  /// --log file. On failure returns nullptr and sets `error`. Nothing runs until
  /// start(); everything then runs inside `io` (call io.run() in one thread).
  static std::unique_ptr<Server> create(boost::asio::io_context& io, const ServerOptions& options,
                                        LogSink log, std::string& error);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Ports actually bound.
  std::uint16_t agent_port() const;
  std::uint16_t monitor_port() const;

  /// Starts accepting and cycling.
  void start();
  /// Closes every connection and the listeners and cancels the timers, so that
  /// io.run() returns. Thread-safe (posts to the io_context); idempotent.
  void stop();
  /// True once the server has shut down (stop(), --duration reached, killsim).
  bool finished() const;

  /// Counters; call from the io_context's thread (or after io.run() returned).
  ServerStats stats() const;

 private:
  struct Impl;
  explicit Server(std::unique_ptr<Impl> impl);
  std::shared_ptr<Impl> impl_;
};

}  // namespace rc3d::sim::server
