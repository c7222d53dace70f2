#pragma once
// Shared by the suites of sim_server_protocol_test: scripted agents and monitors
// over real sockets, and the sync-mode options that make their runs deterministic
// on a loaded machine.
#include <gtest/gtest.h>

#include "server_harness.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <regex>
#include <string>
#include <string_view>
#include <vector>

namespace rc3d::sim::server::test {

using namespace std::chrono_literals;

inline constexpr std::string_view kSceneNao = "(scene rsg/agent/nao/nao.rsg)";

/// Longer than any stall of a loaded machine: a scripted agent that answers every
/// percept is never overtaken by its grace wait (server.hpp, "Grace"), so the cycle
/// each reply lands in does not depend on timing.
inline constexpr double kTestGraceWait_s = 30.0;

/// Sync mode for `agents` agents that connect together: the first cycle waits
/// until each has sent its first message (ServerOptions::sync_start_agents).
inline ServerOptions sync_options(bool noise = false, std::uint64_t seed = 1,
                                  std::size_t agents = 0) {
  ServerOptions o;
  o.sync_mode = true;
  o.noise = noise;
  o.seed = seed;
  o.sync_grace_wait_s = kTestGraceWait_s;
  o.sync_start_agents = agents;
  return o;
}

/// Sync mode for several agents with no noise.
inline ServerOptions sync_options_for(std::size_t agents) {
  return sync_options(false, 1, agents);
}

inline double rad2deg(double r) {
  return r * 180.0 / std::numbers::pi;
}

/// An agent that answers every percept (UT Austin Villa style).
struct Agent {
  Client client;
  std::vector<std::string> received;

  explicit Agent(std::uint16_t port) : client(port) {}

  bool start(std::string_view scene = kSceneNao) {
    return client.connected() && client.send(std::string(scene) + "(syn)");
  }
  /// Receives one percept; empty string on timeout.
  std::string next(std::chrono::milliseconds timeout = 10s) {
    auto m = client.receive(timeout);
    if (!m) return {};
    received.push_back(*m);
    return *m;
  }
  void reply(std::string_view commands) { client.send(std::string(commands) + "(syn)"); }
};

/// Runs `agent` for `cycles` percepts answering with syn only; returns the last.
inline parser::Perception run_cycles(Agent& agent, int cycles, std::string_view first_reply = "") {
  parser::Perception last;
  for (int k = 0; k < cycles; ++k) {
    const auto msg = agent.next();
    if (msg.empty()) return {};
    last = parse(msg);
    agent.reply(k == 0 ? first_reply : "");
  }
  return last;
}

/// A monitor that reads messages into a list.
struct Monitor {
  Client client;
  std::vector<std::string> received;
  explicit Monitor(std::uint16_t port) : client(port) {}
  std::string next(std::chrono::milliseconds timeout = 10s) {
    auto m = client.receive(timeout);
    if (!m) return {};
    received.push_back(*m);
    return *m;
  }
  void drain() {
    while (auto m = client.receive(30ms)) received.push_back(*m);
  }
};

/// Sends one trainer message and waits until the server has read it: its commands
/// then run at the first monitor cycle that starts after this returns (in sync mode
/// no cycle starts before the agents' next replies).
inline bool send_trainer(ServerThread& server, Monitor& monitor, std::string_view commands) {
  const auto before = server.stats().monitor_messages_received;
  if (!monitor.client.send(commands)) return false;
  return server.wait_until(
      [&](const ServerStats& s) { return s.monitor_messages_received > before; });
}

struct GtAgent {
  double x = 0, y = 0, z = 0, qw = 1, qx = 0, qy = 0, qz = 0;
};
struct GtMessage {
  double t = -1;
  std::vector<GtAgent> agents;
  double ball[3] = {0, 0, 0};
};

inline std::optional<GtMessage> parse_gt(const std::string& msg) {
  if (msg.rfind("(rc3dGT ", 0) != 0) return std::nullopt;
  GtMessage gt;
  std::smatch m;
  if (std::regex_search(msg, m, std::regex(R"(\(t ([-0-9.]+)\))"))) gt.t = std::stod(m[1]);
  const std::regex torso(
      R"(\(torso ([-0-9.]+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+)\))");
  for (auto it = std::sregex_iterator(msg.begin(), msg.end(), torso); it != std::sregex_iterator();
       ++it) {
    GtAgent a;
    a.x = std::stod((*it)[1]);
    a.y = std::stod((*it)[2]);
    a.z = std::stod((*it)[3]);
    a.qw = std::stod((*it)[4]);
    a.qx = std::stod((*it)[5]);
    a.qy = std::stod((*it)[6]);
    a.qz = std::stod((*it)[7]);
    gt.agents.push_back(a);
  }
  if (std::regex_search(msg, m, std::regex(R"(\(ball ([-0-9.]+) ([-0-9.]+) ([-0-9.]+)\))"))) {
    for (int i = 0; i < 3; ++i) gt.ball[i] = std::stod(m[i + 1]);
  }
  return gt;
}

/// The latest rc3dGT message a monitor has received (draining it first).
inline std::optional<GtMessage> latest_gt(Monitor& monitor) {
  monitor.drain();
  for (auto it = monitor.received.rbegin(); it != monitor.received.rend(); ++it)
    if (auto gt = parse_gt(*it)) return gt;
  return std::nullopt;
}

}  // namespace rc3d::sim::server::test
