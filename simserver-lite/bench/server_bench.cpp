// rc3d-server-bench: the cost of a server cycle in sync mode, simserver-lite or the
// stock rcssserver3d, driven by the same minimal agents (a joint velocity on every
// joint + (syn) each cycle).
//
//   rc3d-server-bench [--agents N[,N...]] [--seconds S] [--repeat R] [--motion zero|sine]
//                     [--server PATH] [--physics-threads T]
//                     [--stock | --compare] [--ref DIR] [--tools DIR]
//
// --motion zero (default): zero velocity on every joint; the robot stands still and
// ODE's auto-disable lets its bodies sleep, so this is the cheap case. --motion
// sine: every joint gets 0.5 sin(2 pi t) rad/s, which keeps all bodies awake (the
// cost of a robot that moves).
//
// Robot types follow the team quota: 0 0 0 0 1 1 1 2 2 3 4 for each 11; agents 12-22
// are a second team. simserver-lite is started as `simserver-lite --sync --agent-port 0
// --monitor-port 0 --noise on --sync-start-agents N`; the stock server (--stock) by the
// refserver scripts' start_server.sh (sync mode, real time off) found in --tools or
// $RC3D_STOCK_TOOLS_DIR, with its build in --ref or $REF. The agents connect (scene,
// init), stand for at least 1 simulated second, then S simulated seconds are timed.
// Measured per run: wall time per cycle, the server process's CPU time per cycle
// (utime + stime from /proc/PID/stat over the timed cycles: on a shared machine the
// stable figure) and simulated seconds per wall second. R runs, a fresh server each;
// every run and the medians are printed. --compare runs both servers for every N
// and prints a side-by-side table.

// Boost 1.74 asio/awaitable.hpp uses std::exchange without <utility>.
#include <utility>

#include <boost/asio.hpp>

#include "rc3d/nao/joints.hpp"
#include "rc3d/parser/framing.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace asio = boost::asio;
namespace parser = rc3d::parser;
using tcp = asio::ip::tcp;

struct Child {
  pid_t pid = -1;
  FILE* out = nullptr;
  ~Child() {
    if (pid > 0) {
      ::kill(pid, SIGTERM);
      int status = 0;
      ::waitpid(pid, &status, 0);
    }
    if (out) std::fclose(out);
  }
};

/// Runs `exe args` with its stdout on a pipe; `env` (NAME=value) is added to the
/// child's environment only.
std::unique_ptr<Child> spawn(const std::string& exe, std::vector<std::string> args,
                             const std::vector<std::string>& env = {}) {
  int fds[2];
  if (::pipe(fds) != 0) return nullptr;
  auto child = std::make_unique<Child>();
  child->pid = ::fork();
  if (child->pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    for (const auto& e : env) {
      const auto eq = e.find('=');
      ::setenv(e.substr(0, eq).c_str(), e.substr(eq + 1).c_str(), 1);
    }
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  child->out = ::fdopen(fds[0], "r");
  return child;
}

/// A minimal agent: blocking socket, one frame in, one frame out.
struct MiniAgent {
  tcp::socket socket;
  parser::FrameDecoder decoder;
  explicit MiniAgent(asio::io_context& io) : socket(io) {}

  bool send(const std::string& framed) {
    boost::system::error_code ec;
    asio::write(socket, asio::buffer(framed), ec);
    return !ec;
  }
};

/// The command line.
struct BenchOptions {
  std::vector<int> agents{1};
  int agents_now = 1;  ///< the N of the run under way (one of `agents`)
  double seconds = 20.0;
  int repeat = 5;
  std::string server = SIMSERVER_LITE_EXE;
  int physics_threads = 1;
  bool sine = false;
  bool stock = false;    ///< drive the stock server instead of simserver-lite
  bool compare = false;  ///< both servers for every N, then a side-by-side table
  std::string ref;       ///< the stock server's build (REF of the refserver scripts)
  std::string tools;     ///< the folder of start_server.sh / stop_server.sh
};

constexpr const char* kUsage =
    "usage: rc3d-server-bench [--agents N[,N...]] [--seconds S] [--repeat R] "
    "[--motion zero|sine] [--server PATH] [--physics-threads T] [--stock | --compare] "
    "[--ref DIR] [--tools DIR]\n";

/// "1,2,4" -> {1, 2, 4}; empty on a bad list.
std::vector<int> parse_counts(const std::string& text) {
  std::vector<int> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const auto comma = std::min(text.find(',', at), text.size());
    try {
      out.push_back(std::stoi(text.substr(at, comma - at)));
    } catch (const std::exception&) {
      return {};
    }
    at = comma + 1;
  }
  return out;
}

/// Checks what the options need; "" when they are fine.
std::string check_options(BenchOptions& o) {
  for (int n : o.agents)
    if (n < 1 || n > 22) return "--agents 1-22 each";
  if (o.agents.empty() || o.seconds <= 0 || o.repeat < 1 || o.physics_threads < 1)
    return "--agents 1-22, --seconds > 0, --repeat >= 1, --physics-threads >= 1";
  if (!o.stock && !o.compare) return "";
  if (o.ref.empty() && std::getenv("REF") != nullptr) o.ref = std::getenv("REF");
  if (o.tools.empty() && std::getenv("RC3D_STOCK_TOOLS_DIR") != nullptr)
    o.tools = std::getenv("RC3D_STOCK_TOOLS_DIR");
  if (o.ref.empty() || o.tools.empty())
    return "the stock server needs its build (--ref DIR or $REF) and the refserver scripts "
           "(--tools DIR or $RC3D_STOCK_TOOLS_DIR)";
  for (const char* script : {"/start_server.sh", "/stop_server.sh"})
    if (::access((o.tools + script).c_str(), X_OK) != 0) return "no " + o.tools + script;
  return "";
}

/// Parses argv; nullopt with the exit code in `exit_code` when the bench must not run.
std::optional<BenchOptions> parse_options(int argc, char** argv, int& exit_code) {
  BenchOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    try {
      if (a == "--agents") {
        o.agents = parse_counts(value());
      } else if (a == "--seconds") {
        o.seconds = std::stod(value());
      } else if (a == "--repeat") {
        o.repeat = std::stoi(value());
      } else if (a == "--physics-threads") {
        o.physics_threads = std::stoi(value());
      } else if (a == "--motion") {
        const std::string m = value();
        if (m != "zero" && m != "sine") throw std::invalid_argument("--motion zero|sine");
        o.sine = m == "sine";
      } else if (a == "--server") {
        o.server = value();
      } else if (a == "--stock" || a == "--compare") {
        (a == "--stock" ? o.stock : o.compare) = true;
      } else if (a == "--ref" || a == "--tools") {
        (a == "--ref" ? o.ref : o.tools) = value();
      } else {
        std::cout << kUsage;
        exit_code = a == "--help" ? 0 : 2;
        return std::nullopt;
      }
    } catch (const std::exception&) {
      std::cerr << "rc3d-server-bench: bad value for " << a << "\n" << kUsage;
      exit_code = 2;
      return std::nullopt;
    }
  }
  if (const std::string error = check_options(o); !error.empty()) {
    std::cerr << "rc3d-server-bench: " << error << '\n';
    exit_code = 2;
    return std::nullopt;
  }
  return o;
}

/// Every joint of type 0 (no toes) with `velocity` (a "%.4f" text), then (syn).
std::string joint_reply(const char* velocity) {
  std::string reply;
  for (int j = 0; j < rc3d::nao::kJointCountNoToes; ++j) {
    reply += '(';
    reply += rc3d::nao::kJointNames[static_cast<std::size_t>(j)].effector;
    reply += ' ';
    reply += velocity;
    reply += ')';
  }
  return reply + "(syn)";
}

/// N connected agents that answer each percept they get.
class Team {
 public:
  /// `one_at_a_time`: each agent connects once the one before it has its first
  /// percept. The stock server in sync mode sends nothing, to any agent, when a few
  /// connect in the same cycle (seen with 4); its own team scripts start one agent a
  /// second. simserver-lite holds its first cycle for all (--sync-start-agents).
  Team(const BenchOptions& o, unsigned short port, bool one_at_a_time) : options_(o) {
    for (int a = 0; a < o.agents_now; ++a) {
      auto agent = std::make_unique<MiniAgent>(io_);
      boost::system::error_code ec;
      agent->socket.connect({asio::ip::make_address("127.0.0.1"), port}, ec);
      if (ec) {
        error_ = "connect: " + ec.message();
        return;
      }
      agent->socket.set_option(tcp::no_delay(true));
      // Robot types that satisfy the team quota (at most 7 of a type, 9 in the two
      // most used, at least 3 types): 0 0 0 0 1 1 1 2 2 3 4 per team.
      static constexpr int kTypes[11] = {0, 0, 0, 0, 1, 1, 1, 2, 2, 3, 4};
      const int type = kTypes[a % 11];
      agent->send(parser::encode_frame(type == 0 ? std::string("(scene rsg/agent/nao/nao.rsg)(syn)")
                                                 : "(scene rsg/agent/nao/nao_hetero.rsg " +
                                                       std::to_string(type) + ")(syn)"));
      fds_.push_back(pollfd{agent->socket.native_handle(), POLLIN, 0});
      agents_.push_back(std::move(agent));
      received_.push_back(0);
      if (one_at_a_time && !pump_until(1)) {
        error_ = "agent " + std::to_string(a + 1) + " got no percept";
        return;
      }
    }
  }
  const std::string& error() const { return error_; }
  int least_received() const { return *std::min_element(received_.begin(), received_.end()); }

  /// Until every agent has received `target` percepts. The sockets are polled, never
  /// read in a fixed order: in sync mode an agent whose body appears a cycle later
  /// would otherwise block the replies of the others (and the server waits).
  bool pump_until(int target) {
    while (least_received() < target) {
      // The stock server builds a robot's scene in the cycle of its (scene): under
      // load 22 of them take seconds, hence the long wait before giving up.
      if (::poll(fds_.data(), fds_.size(), 60000) <= 0) {
        for (std::size_t a = 0; a < agents_.size(); ++a)
          std::cerr << "agent " << a << ": " << received_[a] << " percepts, "
                    << agents_[a]->decoder.buffered_bytes() << " bytes buffered\n";
        return false;
      }
      for (std::size_t a = 0; a < agents_.size(); ++a) {
        if (!(fds_[a].revents & POLLIN)) continue;
        char chunk[65536];
        boost::system::error_code ec;
        const auto n = agents_[a]->socket.read_some(asio::buffer(chunk), ec);
        if (ec) return false;
        agents_[a]->decoder.feed(std::string_view(chunk, n));
        while (agents_[a]->decoder.next())
          if (!answer(a)) return false;
      }
    }
    return true;
  }

 private:
  bool answer(std::size_t a) {
    const int k = received_[a]++;
    if (k == 0)
      return agents_[a]->send(parser::encode_frame(
          "(init (unum 0)(teamname " + std::string(a < 11 ? "Bench" : "Bench2") + "))(syn)"));
    if (!options_.sine) return agents_[a]->send(standing_);
    char velocity[32];
    std::snprintf(velocity, sizeof velocity, "%.4f", 0.5 * std::sin(2 * 3.14159265 * k * 0.02));
    return agents_[a]->send(parser::encode_frame(joint_reply(velocity)));
  }

  const BenchOptions& options_;
  asio::io_context io_;
  std::vector<std::unique_ptr<MiniAgent>> agents_;
  std::vector<pollfd> fds_;
  std::vector<int> received_;
  std::string error_;
  /// Zero velocity on every joint, then syn: what a standing agent sends.
  const std::string standing_ = parser::encode_frame(joint_reply("0.0000"));
};

/// The CPU time (user + system) the process `pid` has used so far, seconds
/// (/proc/PID/stat fields 14 and 15, in clock ticks); nullopt if it cannot be read.
std::optional<double> process_cpu_s(pid_t pid) {
  FILE* f = std::fopen(("/proc/" + std::to_string(pid) + "/stat").c_str(), "r");
  if (f == nullptr) return std::nullopt;
  char text[2048];
  const std::size_t n = std::fread(text, 1, sizeof text - 1, f);
  std::fclose(f);
  text[n] = '\0';
  // The command name (field 2) is in parentheses and may hold spaces: count the
  // fields from the last ')'; field 3 follows it.
  const char* p = std::strrchr(text, ')');
  if (p == nullptr) return std::nullopt;
  unsigned long long utime = 0, stime = 0;
  if (std::sscanf(p + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %llu %llu", &utime,
                  &stime) != 2)
    return std::nullopt;
  return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

/// A server under test: its process, the agent port, and how to stop it.
struct Server {
  std::unique_ptr<Child> child;  ///< simserver-lite itself, or start_server.sh
  pid_t pid = -1;                ///< the server process (CPU time is read from it)
  unsigned short agent_port = 0;
  std::string stop_script;  ///< the stock server: stop_server.sh, run with `stop_env`
  std::vector<std::string> stop_env;
  ~Server() {
    if (stop_script.empty()) return;
    auto stop = spawn(stop_script, {std::to_string(pid)}, stop_env);
    if (stop) {
      char line[512];
      while (std::fgets(line, sizeof line, stop->out)) {
      }
      int status = 0;
      ::waitpid(stop->pid, &status, 0);
      stop->pid = -1;
    }
  }
};

/// A port nobody listens on now (the kernel's pick for a socket bound to port 0).
unsigned short free_port() {
  asio::io_context io;
  tcp::acceptor acceptor(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  return acceptor.local_endpoint().port();
}

/// simserver-lite on ports it picks itself; null on failure.
std::unique_ptr<Server> start_lite(const BenchOptions& o, int run) {
  auto server = std::make_unique<Server>();
  // The server's stderr (connect/disconnect lines) is left alone: it goes to ours.
  // Every agent's scene is in before the first cycle, whatever the connect timing.
  server->child = spawn(o.server, {"--sync", "--agent-port", "0", "--monitor-port", "0",
                                   "--noise", "on", "--seed", std::to_string(run + 1),
                                   "--sync-start-agents", std::to_string(o.agents_now),
                                   "--physics-threads", std::to_string(o.physics_threads)});
  char line[512];
  if (!server->child || !std::fgets(line, sizeof line, server->child->out)) {
    std::cerr << "rc3d-server-bench: cannot start " << o.server << '\n';
    return nullptr;
  }
  std::cmatch m;
  if (!std::regex_search(line, m, std::regex(R"(agent port (\d+))"))) {
    std::cerr << "rc3d-server-bench: unexpected first line: " << line;
    return nullptr;
  }
  server->pid = server->child->pid;
  server->agent_port = static_cast<unsigned short>(std::stoi(m[1]));
  return server;
}

/// The stock server by start_server.sh (sync mode, real time off, seeded); null on failure.
std::unique_ptr<Server> start_stock(const BenchOptions& o, int run) {
  auto server = std::make_unique<Server>();
  const unsigned short agent_port = free_port();
  unsigned short monitor_port = free_port();
  while (monitor_port == agent_port) monitor_port = free_port();
  const std::vector<std::string> env{"REF=" + o.ref, "REF_SEED=" + std::to_string(run + 1)};
  auto script = spawn(o.tools + "/start_server.sh",
                      {std::to_string(agent_port), std::to_string(monitor_port)}, env);
  char line[512];
  const bool got = script && std::fgets(line, sizeof line, script->out);
  if (script) {
    int status = 0;
    ::waitpid(script->pid, &status, 0);
    script->pid = -1;
  }
  if (!got || std::atoi(line) <= 0) {
    std::cerr << "rc3d-server-bench: the stock server did not start (start_server.sh)\n";
    return nullptr;
  }
  server->pid = std::atoi(line);
  server->agent_port = agent_port;
  server->stop_script = o.tools + "/stop_server.sh";
  server->stop_env = env;
  return server;
}

/// What one run measured.
struct RunResult {
  double wall_per_cycle_s = 0;
  double server_cpu_per_cycle_s = 0;
  double realtime_factor = 0;  ///< simulated seconds per wall second
};

/// One run on a fresh server; nullopt on failure.
std::optional<RunResult> run_once(const BenchOptions& o, bool stock, int run) {
  const auto server = stock ? start_stock(o, run) : start_lite(o, run);
  if (!server) return std::nullopt;
  Team team(o, server->agent_port, stock);
  if (!team.error().empty()) {
    std::cerr << "rc3d-server-bench: " << team.error() << '\n';
    return std::nullopt;
  }
  constexpr int kWarmup = 50;
  const int cycles = static_cast<int>(o.seconds / 0.02 + 0.5);
  if (!team.pump_until(kWarmup)) {
    std::cerr << "rc3d-server-bench: lost the server during warm-up\n";
    return std::nullopt;
  }
  const int start_count = team.least_received();
  const auto cpu_start = process_cpu_s(server->pid);
  const auto start = std::chrono::steady_clock::now();
  if (!team.pump_until(start_count + cycles)) {
    std::cerr << "rc3d-server-bench: lost the server\n";
    return std::nullopt;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto cpu_end = process_cpu_s(server->pid);
  if (!cpu_start || !cpu_end) {
    std::cerr << "rc3d-server-bench: cannot read /proc/" << server->pid << "/stat\n";
    return std::nullopt;
  }
  const RunResult r{wall / cycles, (*cpu_end - *cpu_start) / cycles, cycles * 0.02 / wall};
  std::printf("run %d: %s, %d agent(s), %s, %.1f simulated s in %.3f wall s: %.1fx real time, "
              "wall %.3f ms/cycle, server CPU %.3f ms/cycle\n",
              run + 1, stock ? "stock" : "simserver-lite", o.agents_now, o.sine ? "sine" : "zero",
              cycles * 0.02, wall, r.realtime_factor, 1e3 * r.wall_per_cycle_s,
              1e3 * r.server_cpu_per_cycle_s);
  std::fflush(stdout);
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The medians of `repeat` runs (each field on its own); nullopt when a run failed.
std::optional<RunResult> median_of_runs(const BenchOptions& o, bool stock) {
  std::vector<double> wall, cpu, factor;
  for (int run = 0; run < o.repeat; ++run) {
    const auto r = run_once(o, stock, run);
    if (!r) return std::nullopt;
    wall.push_back(r->wall_per_cycle_s);
    cpu.push_back(r->server_cpu_per_cycle_s);
    factor.push_back(r->realtime_factor);
  }
  const RunResult m{median(wall), median(cpu), median(factor)};
  std::printf("median: %s, %d agent(s), %s, %d runs: %.1fx real time, wall %.3f ms/cycle, "
              "server CPU %.3f ms/cycle\n",
              stock ? "stock" : "simserver-lite", o.agents_now, o.sine ? "sine" : "zero",
              o.repeat, m.realtime_factor, 1e3 * m.wall_per_cycle_s,
              1e3 * m.server_cpu_per_cycle_s);
  std::fflush(stdout);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  int exit_code = 0;
  auto options = parse_options(argc, argv, exit_code);
  if (!options) return exit_code;
  ::signal(SIGPIPE, SIG_IGN);  // a server that dies is reported, not a silent exit
  struct Row {
    int agents;
    std::optional<RunResult> lite, stock;
  };
  std::vector<Row> rows;
  for (int n : options->agents) {
    options->agents_now = n;
    Row row{n, std::nullopt, std::nullopt};
    if (!options->stock || options->compare) {
      row.lite = median_of_runs(*options, false);
      if (!row.lite) return 1;
    }
    if (options->stock || options->compare) {
      row.stock = median_of_runs(*options, true);
      if (!row.stock) return 1;
    }
    rows.push_back(row);
  }
  if (!options->compare) return 0;
  std::printf("\n| robots | server CPU per cycle, stock | simserver-lite | stock / lite | "
              "wall per cycle, stock | simserver-lite | real-time factor, stock | "
              "simserver-lite |\n|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows)
    std::printf("| %d | %.3f ms | %.3f ms | %.2f | %.3f ms | %.3f ms | %.1fx | %.1fx |\n", r.agents,
                1e3 * r.stock->server_cpu_per_cycle_s, 1e3 * r.lite->server_cpu_per_cycle_s,
                r.stock->server_cpu_per_cycle_s / r.lite->server_cpu_per_cycle_s,
                1e3 * r.stock->wall_per_cycle_s, 1e3 * r.lite->wall_per_cycle_s,
                r.stock->realtime_factor, r.lite->realtime_factor);
  return 0;
}
