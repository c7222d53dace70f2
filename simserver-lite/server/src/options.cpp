#include "rc3d/sim/server/options.hpp"

#include <algorithm>
#include <charconv>
#include <iterator>
#include <cmath>
#include <sstream>

namespace rc3d::sim::server {
namespace {

/// --sync-start-agents: two full teams at most.
constexpr std::uint64_t kMaxStartAgents = 22;

bool parse_port(std::string_view text, std::uint16_t& out) {
  unsigned value = 0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc{} || ptr != end || value > 65535) return false;
  out = static_cast<std::uint16_t>(value);
  return true;
}

bool parse_u64(std::string_view text, std::uint64_t& out) {
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc{} && ptr == end && !text.empty();
}

bool parse_nonneg_double(std::string_view text, double& out) {
  // std::from_chars for double exists in GCC 12; keep locale out of it.
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc{} && ptr == end && std::isfinite(out) && out >= 0.0;
}

/// Applies one flag that takes a value; returns why the value is bad, or "".
std::string set_option(std::string_view flag, std::string_view value, ServerOptions& opt) {
  const std::string bad = "bad value '" + std::string(value) + "' for " + std::string(flag);
  if (flag == "--agent-port") {
    if (!parse_port(value, opt.agent_port)) return bad + " (0-65535)";
  } else if (flag == "--monitor-port") {
    if (!parse_port(value, opt.monitor_port)) return bad + " (0-65535)";
  } else if (flag == "--bind") {
    if (value.empty()) return bad;
    opt.bind_address = std::string(value);
  } else if (flag == "--noise") {
    if (value != "on" && value != "off") return bad + " (on|off)";
    opt.noise = value == "on";
  } else if (flag == "--seed") {
    if (!parse_u64(value, opt.seed)) return bad + " (unsigned integer)";
  } else if (flag == "--duration") {
    double d = 0;
    if (!parse_nonneg_double(value, d) || d <= 0.0) return bad + " (seconds > 0)";
    opt.duration_s = d;
  } else if (flag == "--log") {
    if (value.empty()) return bad;
    opt.log_path = std::string(value);
  } else if (flag == "--record") {
    if (value.empty()) return bad;
    opt.record_path = std::string(value);
  } else if (flag == "--decimals") {
    if (value != "2" && value != "3") return bad + " (2|3)";
    opt.percept_decimals = value == "2" ? 2 : 3;
  } else if (flag == "--first-see") {
    if (value != "1" && value != "2" && value != "3") return bad + " (1|2|3)";
    opt.first_see_message = value[0] - '0';
  } else if (flag == "--sync-timeout") {
    if (!parse_nonneg_double(value, opt.sync_timeout_s)) return bad + " (seconds >= 0)";
  } else if (flag == "--sync-grace-wait") {
    if (!parse_nonneg_double(value, opt.sync_grace_wait_s)) return bad + " (seconds >= 0)";
  } else if (flag == "--sync-start-agents") {
    std::uint64_t n = 0;
    if (!parse_u64(value, n) || n > kMaxStartAgents) return bad + " (0-22)";
    opt.sync_start_agents = static_cast<std::size_t>(n);
  }
  return {};
}

/// The flags that set_option() takes, each with a value.
constexpr std::string_view kValueFlags[] = {
    "--agent-port", "--monitor-port", "--bind",         "--noise",
    "--seed",       "--duration",     "--log",          "--record",
    "--decimals",   "--first-see",    "--sync-timeout", "--sync-grace-wait",
    "--sync-start-agents"};

}  // namespace

ParsedOptions parse_command_line(const std::vector<std::string_view>& args) {
  ServerOptions opt;
  auto fail = [](std::string reason) { return ParsedOptions{std::nullopt, std::move(reason)}; };
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view flag = args[i];
    std::optional<std::string_view> inline_value;
    if (const auto eq = flag.find('='); flag.starts_with("--") && eq != std::string_view::npos) {
      inline_value = flag.substr(eq + 1);
      flag = flag.substr(0, eq);
    }
    const bool switch_flag =
        flag == "--help" || flag == "-h" || flag == "--sync" || flag == "--ground-truth-in-see";
    if (switch_flag) {
      if (inline_value) return fail(std::string(flag) + " takes no value");
      opt.help = opt.help || flag == "--help" || flag == "-h";
      opt.sync_mode = opt.sync_mode || flag == "--sync";
      opt.ground_truth_in_see = opt.ground_truth_in_see || flag == "--ground-truth-in-see";
      continue;
    }
    if (std::find(std::begin(kValueFlags), std::end(kValueFlags), flag) == std::end(kValueFlags))
      return fail("unknown option '" + std::string(args[i]) + "' (see --help)");
    std::string_view value;
    if (inline_value) {
      value = *inline_value;
    } else if (i + 1 < args.size()) {
      value = args[++i];
    } else {
      return fail(std::string(flag) + " needs a value (see --help)");
    }
    if (auto error = set_option(flag, value, opt); !error.empty()) return fail(error);
  }
  return ParsedOptions{opt, {}};
}

std::string usage() {
  return R"(usage: simserver-lite [options]

A stand-in for rcssserver3d 0.7.3 (RoboCup 3D Soccer Simulation, NAO robots).

  --agent-port N          TCP port for agents (default 3100; 0 = any free port)
  --monitor-port N        TCP port for monitors and trainers (default 3200; 0 = any)
  --bind ADDRESS          address to listen on (default 127.0.0.1)
  --sync                  agent sync mode: each cycle waits for (syn) from every agent,
                          then runs as fast as the CPU allows (no 20 ms padding).
                          Without it: real-time mode, one cycle per 20 ms of wall time
  --sync-timeout SECONDS  sync mode: disconnect an agent that sent no (syn) for this long
                          (default 0 = wait forever like the real server, logging each second)
  --sync-grace-wait SECONDS
                          sync mode: longest wait for a reply in an agent's first 5
                          percept cycles and for a new connection's first message
                          (default 0.1; then the cycle goes on without it)
  --sync-start-agents N   sync mode: no first cycle before N agents have each sent a
                          message, so that agents started together start in the same
                          cycles (default 0 = start with the first agent)
  --noise on|off          vision and beam noise (default on)
  --seed N                seed of all random draws (default 0)
  --duration SECONDS      stop after this many simulated seconds
  --log FILE              write the ground truth of every cycle to FILE (CSV)
  --record FILE           write the game log to FILE in the stock sparkmonitor.log
                          format (a monitor message per line every 0.2 s, a full
                          state every 3 s), which rcssmonitor3d --logfile, RoboViz
                          --logMode and ./run render replay
  --ground-truth-in-see   add (mypos)(myorien)(ballpos) to See, as the real server can
  --decimals 2|3          decimals of the numbers in agent percepts (default 2 as the
                          release server; 3 as the build of the reference captures)
  --first-see 1|2|3       message of an agent's first See, then every 3rd (default 1 as
                          the stock server for an agent that connects normally; 2 as
                          the staller start-up of the tests/data/rcssserver3d-0.7.3 recordings)
  --help                  this text

Once both ports are bound it prints one line on stdout:
  simserver-lite: agent port <n> monitor port <m>
SIGINT or SIGTERM stop it cleanly. Errors are logged on stderr.
)";
}

std::string ports_line(std::uint16_t agent_port, std::uint16_t monitor_port) {
  std::ostringstream out;
  out << "simserver-lite: agent port " << agent_port << " monitor port " << monitor_port;
  return out.str();
}

}  // namespace rc3d::sim::server
