// End to end through the simserver-lite EXECUTABLE: start it with --sync --noise off
// --decimals 3 on ephemeral ports, connect a client that sends exactly what the real
// agent sent (tests/data/rcssserver3d/X.sent.txt: `scene` first, then line k after
// message k), parse every message with rc3d::parser and compare it with the real
// server's capture X.txt message by message: the time step; GS unum, team, score,
// play mode and game time; every GYR, ACC, HJ and FRP number; which predicates are
// present (FRP per foot, See, hear). Not compared: what See contains (the captures
// have vision noise on; sim_world_fidelity_test compares it within the noise) and
// what hear says (nobody speaks in them).
//
// Bounds (simserver-lite/FIDELITY.md): standing and unitvel_he1 identical, every
// number printed the same. moving and type4, whose real beam carried the SPL fork's
// beam noise (we beam without it), through their falls within two units of the last
// printed digit (0.002; type4 within one, moving in 297 of 300 messages).
#include <gtest/gtest.h>

#include "process_harness.hpp"
#include "server_harness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

namespace rc3d::sim::server::test {
namespace {

using namespace std::chrono_literals;

/// One unit of the capture's last printed digit (3 decimals), plus what the
/// degree <-> radian round trip of the parser can add.
constexpr double kLastDigit = 0.001 + 1e-6;
/// Two printed numbers are the same number.
constexpr double kSamePrint = 1e-6;
/// moving's worst number after a noisy beam (FIDELITY.md): two last digits.
constexpr double kAfterNoisyBeam = 0.002 + 1e-6;

std::vector<std::string> read_lines(const std::string& name) {
  std::ifstream in(std::string(RC3D_SHARED_DATA_DIR) + "/" + name);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

double deg(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

/// How one of our messages differs from the capture's, numbers in wire units
/// (deg, deg/s, m/s^2, m, N, s).
struct MessageDiff {
  double worst = 0;                     ///< largest |difference| of any compared number
  std::string worst_what;               ///< which number that was
  std::vector<std::string> structural;  ///< predicates present in one message only
  int numbers = 0;                      ///< how many numbers were compared

  void number(const std::string& what, double ours, double real) {
    ++numbers;
    const double d = std::abs(ours - real);
    if (d > worst || !std::isfinite(d)) {
      worst = std::isfinite(d) ? d : 1e300;
      std::ostringstream s;
      s << what << ": ours " << ours << ", capture " << real;
      worst_what = s.str();
    }
  }
  void vec(const std::string& what, const parser::Vec3& ours, const parser::Vec3& real,
           double scale = 1.0) {
    number(what + ".x", ours.x * scale, real.x * scale);
    number(what + ".y", ours.y * scale, real.y * scale);
    number(what + ".z", ours.z * scale, real.z * scale);
  }
};

MessageDiff compare(const parser::Perception& ours, const parser::Perception& real,
                    const parser::Perception* ours_prev, const parser::Perception* real_prev) {
  MessageDiff d;
  auto presence = [&](const std::string& what, bool a, bool b) {
    if (a != b) d.structural.push_back(what + (a ? " only in ours" : " only in the capture"));
    return a && b;
  };
  if (presence("time", ours.time_s.has_value(), real.time_s.has_value()) && ours_prev &&
      real_prev && ours_prev->time_s && real_prev->time_s)
    d.number("time step", *ours.time_s - *ours_prev->time_s, *real.time_s - *real_prev->time_s);
  if (presence("GS", ours.game_state.has_value(), real.game_state.has_value())) {
    const auto& a = *ours.game_state;
    const auto& b = *real.game_state;
    if (presence("GS unum", a.unum.has_value(), b.unum.has_value()) && *a.unum != *b.unum)
      d.structural.push_back("GS unum differs");
    if (presence("GS team", a.team.has_value(), b.team.has_value()) && *a.team != *b.team)
      d.structural.push_back("GS team differs");
    if (a.play_mode != b.play_mode) d.structural.push_back("GS pm differs");
    if (a.score_left != b.score_left || a.score_right != b.score_right)
      d.structural.push_back("GS score differs");
    d.number("GS t", a.game_time_s, b.game_time_s);
  }
  if (presence("GYR", ours.gyro_radps.has_value(), real.gyro_radps.has_value()))
    d.vec("GYR", *ours.gyro_radps, *real.gyro_radps, 180.0 / std::numbers::pi);
  if (presence("ACC", ours.acc_mps2.has_value(), real.acc_mps2.has_value()))
    d.vec("ACC", *ours.acc_mps2, *real.acc_mps2);
  for (const auto& j : nao::kJointNames) {
    const auto a = ours.joint(j.id);
    const auto b = real.joint(j.id);
    if (presence("HJ " + std::string(j.perceptor), a.has_value(), b.has_value()))
      d.number("HJ " + std::string(j.perceptor), deg(*a), deg(*b));
  }
  for (int s = 0; s < parser::kFootSensorCount; ++s) {
    const auto sensor = static_cast<parser::FootSensor>(s);
    const std::string name = "FRP " + std::string(parser::kFootSensorNames[s]);
    const auto& a = ours.frp(sensor);
    const auto& b = real.frp(sensor);
    if (presence(name, a.has_value(), b.has_value())) {
      d.vec(name + " c", a->point_m, b->point_m);
      d.vec(name + " f", a->force_n, b->force_n);
    }
  }
  presence("See", ours.has_vision, real.has_vision);  // contents: vision noise
  presence("hear", !ours.hear.empty(), !real.hear.empty());
  return d;
}

/// Summary of a whole capture.
struct CaptureDiff {
  int messages = 0;
  int messages_within_last_digit = 0;
  int numbers = 0;
  double worst = 0;
  std::string worst_where;
  std::vector<std::string> structural;  ///< "message k: ..."
  std::vector<std::string> off;         ///< messages beyond one last digit: "message k: ..."
};

CaptureDiff compare_stream(const std::vector<parser::Perception>& ours,
                           const std::vector<parser::Perception>& real, std::size_t count) {
  CaptureDiff out;
  for (std::size_t i = 0; i < count && i < ours.size() && i < real.size(); ++i) {
    const auto d =
        compare(ours[i], real[i], i > 0 ? &ours[i - 1] : nullptr, i > 0 ? &real[i - 1] : nullptr);
    const std::string where = "message " + std::to_string(i + 1) + ": ";
    ++out.messages;
    out.numbers += d.numbers;
    for (const auto& s : d.structural) out.structural.push_back(where + s);
    if (d.worst <= kLastDigit) {
      ++out.messages_within_last_digit;
    } else {
      out.off.push_back(where + d.worst_what);
    }
    if (d.worst > out.worst) {
      out.worst = d.worst;
      out.worst_where = where + d.worst_what;
    }
  }
  return out;
}

void print(const std::string& name, const CaptureDiff& d) {
  std::printf(
      "[e2e] %s: %d messages, %d numbers compared; %d of %d messages within one unit of "
      "the 3rd decimal; worst |diff| %.4f (%s); %zu structural differences\n",
      name.c_str(), d.messages, d.numbers, d.messages_within_last_digit, d.messages, d.worst,
      d.worst_where.c_str(), d.structural.size());
  constexpr std::size_t kShown = 5;
  for (std::size_t i = 0; i < d.off.size() && i < kShown; ++i)
    std::printf("[e2e]   %s: %s\n", name.c_str(), d.off[i].c_str());
  if (d.off.size() > kShown)
    std::printf("[e2e]   %s: ... %zu more messages beyond one last digit\n", name.c_str(),
                d.off.size() - kShown);
}

/// A real-server capture with the agent's replies.
struct Capture {
  std::string name;
  std::string scene;  ///< what the real agent sent first (data README's table)
  std::vector<std::string> messages;
  std::vector<std::string> sent;
  std::vector<parser::Perception> real;
};

Capture load(const std::string& name, const std::string& scene) {
  Capture c{name, scene, read_lines(name + ".txt"), read_lines(name + ".sent.txt"), {}};
  for (const auto& m : c.messages) {
    parser::Perception p;
    if (!parser::parse_perception(m, p)) p.clear();
    c.real.push_back(std::move(p));
  }
  return c;
}

/// The executable in sync mode, noise off, printing 3 decimals like the captures.
class ServerProcess {
 public:
  ServerProcess()
      : process_({"--agent-port", "0", "--monitor-port", "0", "--sync", "--noise", "off",
                  "--decimals", "3"}) {
    ports_ = ports_of(process_.line());
  }
  ~ServerProcess() {
    process_.signal(SIGTERM);
    (void)process_.wait(5s);
  }
  bool ok() const { return ports_.has_value(); }
  std::uint16_t agent_port() const { return static_cast<std::uint16_t>(ports_->first); }
  std::uint16_t monitor_port() const { return static_cast<std::uint16_t>(ports_->second); }

  /// Waits until the server's scene graph has `robots` NAOs (a fresh monitor gets
  /// the full state at once), polling; false after `timeout`.
  bool wait_robots(int robots, std::chrono::milliseconds timeout = 20s) const {
    const auto until = std::chrono::steady_clock::now() + timeout;
    do {
      Client monitor(monitor_port());
      if (const auto full = monitor.receive(5s)) {
        int n = 0;
        for (auto at = full->find("models/naobody"); at != std::string::npos;
             at = full->find("models/naobody", at + 1))
          ++n;
        if (n == robots) return true;
      }
      std::this_thread::sleep_for(20ms);
    } while (std::chrono::steady_clock::now() < until);
    return false;
  }

 private:
  Process process_;
  std::optional<std::pair<int, int>> ports_;
};

/// One agent session: `scene` + (syn), then line k of `sent` after message k, for
/// as many messages as the capture has. Our parsed messages, or an error text.
std::vector<parser::Perception> replay(const ServerProcess& server, const Capture& capture,
                                       std::string& error) {
  std::vector<parser::Perception> ours;
  Client client(server.agent_port());
  if (!client.connected() || !client.send(capture.scene + "(syn)")) {
    error = "cannot connect / send scene";
    return ours;
  }
  for (std::size_t k = 1; k <= capture.messages.size(); ++k) {
    // Generous: a loaded 2-core machine, maybe a sanitizer build.
    auto got = receive_perception(client, k, 20s);
    if (auto* why = std::get_if<std::string>(&got)) {
      error = *why;
      return ours;
    }
    ours.push_back(std::move(std::get<parser::Perception>(got)));
    if (!client.send(capture.sent[k - 1])) {
      error = "send failed after message " + std::to_string(k);
      return ours;
    }
  }
  return ours;
}

constexpr std::string_view kNaoScene = "(scene rsg/agent/nao/nao.rsg)";

void check_capture_files(const Capture& c) {
  ASSERT_FALSE(c.messages.empty()) << "missing fixture " << c.name << ".txt";
  ASSERT_EQ(c.sent.size(), c.messages.size()) << "missing/short fixture " << c.name << ".sent.txt";
  for (std::size_t i = 0; i < c.real.size(); ++i)
    ASSERT_TRUE(c.real[i].time_s) << c.name << " message " << i + 1 << " does not parse";
}

/// Every message has the capture's predicates and every number within `bound`.
void expect_matches(const Capture& c, const std::vector<parser::Perception>& ours, double bound) {
  ASSERT_EQ(ours.size(), c.real.size());
  const auto d = compare_stream(ours, c.real, ours.size());
  print(c.name, d);
  EXPECT_TRUE(d.structural.empty()) << c.name << ": " << d.structural.front();
  EXPECT_LE(d.worst, bound) << c.name << ": " << d.worst_where;
}

TEST(CaptureReplay, StandingMatchesTheRealServerMessageByMessage) {
  const auto standing = load("standing", std::string(kNaoScene));
  check_capture_files(standing);
  ServerProcess server;
  ASSERT_TRUE(server.ok()) << "no ports line from simserver-lite";
  std::string error;
  const auto ours = replay(server, standing, error);
  ASSERT_TRUE(error.empty()) << error;
  expect_matches(standing, ours, kSamePrint);
}

/// The four captures are one real server run, one agent after the other (time
/// stamps 6.06, 12.76, 18.96, 25.14 s), so unitvel_he1's init got the 4th default
/// place (y = 5.6). Replay the same session: standing, moving, type4, unitvel_he1.
TEST(CaptureReplay, UnitvelHe1AfterTheSessionsBeforeItMatchesTheRealServer) {
  const auto standing = load("standing", std::string(kNaoScene));
  const auto moving = load("moving", std::string(kNaoScene));
  const auto type4 = load("type4", "(scene rsg/agent/nao/nao_hetero.rsg 4)");
  const auto unitvel = load("unitvel_he1", std::string(kNaoScene));
  for (const auto* c : {&standing, &moving, &type4, &unitvel}) check_capture_files(*c);
  ServerProcess server;
  ASSERT_TRUE(server.ok()) << "no ports line from simserver-lite";
  for (const auto* before : {&standing, &moving, &type4}) {
    std::string error;
    const auto ours = replay(server, *before, error);
    ASSERT_TRUE(error.empty()) << before->name << ": " << error;
    // moving and type4 fall about 3 s after message 1; their real beam was noisy.
    expect_matches(*before, ours, before == &standing ? kSamePrint : kAfterNoisyBeam);
    ASSERT_TRUE(server.wait_robots(0)) << "the robot of " << before->name << " was not removed";
  }
  std::string error;
  const auto ours = replay(server, unitvel, error);
  ASSERT_TRUE(error.empty()) << error;
  expect_matches(unitvel, ours, kSamePrint);
}

}  // namespace
}  // namespace rc3d::sim::server::test
