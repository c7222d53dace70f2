#pragma once
// Command line of simserver-lite. Pure: parsing returns the
// options or an error text; main() decides what to print and how to exit.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rc3d::sim::server {

/// Everything the executable can be told on its command line.
struct ServerOptions {
  std::uint16_t agent_port = 3100;    ///< TCP port for agents; 0 = ephemeral
  std::uint16_t monitor_port = 3200;  ///< TCP port for monitors/trainers; 0 = ephemeral
  std::string bind_address = "127.0.0.1";
  /// Agent sync mode (protocol §2.3): a cycle waits for (syn) from every agent and
  /// is not padded to 20 ms. Otherwise real-time mode: one cycle per 20 ms.
  bool sync_mode = false;
  bool noise = true;                 ///< vision noise and beam noise (protocol §5.8.5, §6.2)
  std::uint64_t seed = 0;            ///< seed of every random draw of the server and world
  std::optional<double> duration_s;  ///< stop after this many simulated seconds
  std::string log_path;              ///< ground truth per cycle as CSV; empty = none
  std::string record_path;           ///< the game log (stock sparkmonitor.log); empty = none
  bool ground_truth_in_see = false;  ///< (mypos)(myorien)(ballpos) in See (protocol §5.8)
  /// Decimals of every number in the agent percepts: 2 as the release rcssserver3d,
  /// 3 as the build that made tests/data/rcssserver3d's captures.
  int percept_decimals = 2;
  /// The message (1-based) of an agent's first See; then every 3rd. The stock
  /// rcssserver3d 0.7.3 counts perceptor cycles from the cycle that reads the scene
  /// (AgentAspect::QueryPerceptors; the vision perceptor has interval 3): an agent
  /// that connects to it normally gets See in messages 1, 4, 7, ... (measured, and so
  /// the captures of tests/data/rcssserver3d); the recordings of
  /// tests/data/rcssserver3d-0.7.3 were made with record.py's "staller" start-up,
  /// which puts one more empty percept cycle before message 1: See in 2, 5, 8, ...
  int first_see_message = 1;
  /// Sync mode only: disconnect an agent that has not sent (syn) for this many wall
  /// seconds; 0 = wait forever (the real server's behaviour), logging once a second.
  double sync_timeout_s = 0.0;
  /// Sync mode only: the longest wait for an agent's reply in its first 5 percept
  /// cycles, and for a new connection's first message (server.hpp, "Grace"), wall
  /// seconds. Tests on a loaded machine raise it so that no reply is ever late.
  double sync_grace_wait_s = 0.1;
  /// Sync mode only: hold the first cycle until this many agent connections have
  /// each sent a message; 0 = start with the first agent's message.
  std::size_t sync_start_agents = 0;
  bool help = false;  ///< --help was given: print usage() and exit 0
};

/// Result of parse_command_line: options, or a one-line reason.
struct ParsedOptions {
  std::optional<ServerOptions> options;
  std::string error;
};

/// Parses argv[1..] (program name excluded). Accepts "--flag value" and "--flag=value".
ParsedOptions parse_command_line(const std::vector<std::string_view>& args);

/// The --help text.
std::string usage();

/// The line printed on stdout once both ports are bound, for scripts to parse:
/// "simserver-lite: agent port <n> monitor port <m>".
std::string ports_line(std::uint16_t agent_port, std::uint16_t monitor_port);

}  // namespace rc3d::sim::server
