// rc3d-server-bench: simulated seconds per wall second of simserver-lite in sync
// mode, driven by minimal agents (zero velocity on every joint + (syn) each cycle).
//
//   rc3d-server-bench [--agents N] [--seconds S] [--repeat R] [--motion zero|sine]
//                     [--server PATH]
//
// --motion zero (default): zero velocity on every joint, the brief's minimal agent;
// the robot stands still and ODE's auto-disable lets its bodies sleep, so this is
// the cheap case. --motion sine: every joint gets 0.5 sin(2 pi t) rad/s, which keeps
// all bodies awake (the cost of a robot that moves).
//
// Robot types follow the team quota: 0 0 0 0 1 1 1 2 2 3 4 for each 11.
// Starts `simserver-lite --sync --agent-port 0 --monitor-port 0 --noise on
// --sync-start-agents N`, connects N agents (scene, init), lets them stand for 1
// simulated second, then times S simulated seconds; repeats R times (a fresh server
// each time) and prints every run and the median.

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

std::unique_ptr<Child> spawn(const std::string& exe, std::vector<std::string> args) {
  int fds[2];
  if (::pipe(fds) != 0) return nullptr;
  auto child = std::make_unique<Child>();
  child->pid = ::fork();
  if (child->pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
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
  int agents = 1;
  double seconds = 20.0;
  int repeat = 5;
  std::string server = SIMSERVER_LITE_EXE;
  bool sine = false;
};

/// Parses argv; nullopt with the exit code in `exit_code` when the bench must not run.
std::optional<BenchOptions> parse_options(int argc, char** argv, int& exit_code) {
  BenchOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--agents") {
      o.agents = std::stoi(value());
    } else if (a == "--seconds") {
      o.seconds = std::stod(value());
    } else if (a == "--repeat") {
      o.repeat = std::stoi(value());
    } else if (a == "--motion") {
      const std::string m = value();
      if (m != "zero" && m != "sine") {
        std::cerr << "rc3d-server-bench: --motion zero|sine\n";
        exit_code = 2;
        return std::nullopt;
      }
      o.sine = m == "sine";
    } else if (a == "--server") {
      o.server = value();
    } else {
      std::cout << "usage: rc3d-server-bench [--agents N] [--seconds S] [--repeat R] "
                   "[--motion zero|sine] [--server PATH]\n";
      exit_code = a == "--help" ? 0 : 2;
      return std::nullopt;
    }
  }
  if (o.agents < 1 || o.agents > 22 || o.seconds <= 0 || o.repeat < 1) {
    std::cerr << "rc3d-server-bench: --agents 1-22, --seconds > 0, --repeat >= 1\n";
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
  Team(const BenchOptions& o, unsigned short port) : options_(o) {
    for (int a = 0; a < o.agents; ++a) {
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
    }
    received_.assign(agents_.size(), 0);
  }
  const std::string& error() const { return error_; }
  int least_received() const { return *std::min_element(received_.begin(), received_.end()); }

  /// Until every agent has received `target` percepts. The sockets are polled, never
  /// read in a fixed order: in sync mode an agent whose body appears a cycle later
  /// would otherwise block the replies of the others (and the server waits).
  bool pump_until(int target) {
    while (least_received() < target) {
      if (::poll(fds_.data(), fds_.size(), 5000) <= 0) {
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

/// One run on a fresh server: the ratio of simulated to wall time, nullopt on failure.
std::optional<double> run_once(const BenchOptions& o, int run) {
  // The server's stderr (connect/disconnect lines) is left alone: it goes to ours.
  // Every agent's scene is in before the first cycle, whatever the connect timing.
  auto child = spawn(o.server, {"--sync", "--agent-port", "0", "--monitor-port", "0", "--noise",
                                "on", "--seed", std::to_string(run + 1), "--sync-start-agents",
                                std::to_string(o.agents)});
  char line[512];
  if (!child || !std::fgets(line, sizeof line, child->out)) {
    std::cerr << "rc3d-server-bench: cannot start " << o.server << '\n';
    return std::nullopt;
  }
  std::cmatch m;
  if (!std::regex_search(line, m, std::regex(R"(agent port (\d+))"))) {
    std::cerr << "rc3d-server-bench: unexpected first line: " << line;
    return std::nullopt;
  }
  Team team(o, static_cast<unsigned short>(std::stoi(m[1])));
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
  const auto start = std::chrono::steady_clock::now();
  if (!team.pump_until(start_count + cycles)) {
    std::cerr << "rc3d-server-bench: lost the server\n";
    return std::nullopt;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double ratio = cycles * 0.02 / wall;
  std::printf("run %d: %d agent(s), %s, %.1f simulated s in %.3f wall s: %.1fx real time\n",
              run + 1, o.agents, o.sine ? "sine" : "zero", cycles * 0.02, wall, ratio);
  return ratio;
}

}  // namespace

int main(int argc, char** argv) {
  int exit_code = 0;
  const auto options = parse_options(argc, argv, exit_code);
  if (!options) return exit_code;
  std::vector<double> ratios;
  for (int run = 0; run < options->repeat; ++run) {
    const auto ratio = run_once(*options, run);
    if (!ratio) return 1;
    ratios.push_back(*ratio);
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf("median: %.1fx real time (%d agent(s), %d runs)\n", ratios[ratios.size() / 2],
              options->agents, options->repeat);
  return 0;
}
