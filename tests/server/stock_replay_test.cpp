// Issue 10: the simserver-lite EXECUTABLE against the stock rcssserver3d 0.7.3.
// Every recording of tests/data/rcssserver3d-0.7.3/ (see its README.md) is replayed
// over TCP: start simserver-lite as the stock server ran (--sync, 2 decimals,
// --ground-truth-in-see, --first-see 2 as record.py's staller start-up; vision noise
// off: the recordings have noise on, so See is
// compared by presence and by the noise-free mypos/myorien only), connect a monitor,
// send the recorded first frame (scene), then line k of NAME.sent.txt after message
// k, and the trainer frames of NAME.mon.txt on the monitor port after message k.
// Every message is parsed and compared with the recording quantity by quantity;
// the test prints, per quantity, the largest difference (and where) and the first
// message that differs by more than the print resolution, and asserts the bounds
// the replays meet today (simserver-lite/FIDELITY.md tables them). Tight bounds:
// a regression fails them.
#include <gtest/gtest.h>

#include "process_harness.hpp"
#include "server_harness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

namespace rc3d::sim::server::test {
namespace {

using namespace std::chrono_literals;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
/// The stock server prints 2 decimals: one unit of the last digit, plus what the
/// degree <-> radian round trip of the parser adds.
constexpr double kPrintResolution = 0.01 + 1e-6;
/// Two printed numbers are the same number.
constexpr double kSamePrint = 1e-6;

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// A stock recording (data README: line k of NAME.txt is message k, line k of
/// NAME.sent.txt / NAME.mon.txt what the agent / trainer sent after it).
struct Recording {
  std::string name;
  std::string first;
  std::vector<std::string> sent;
  std::vector<std::string> monitor;
  std::vector<parser::Perception> real;
};

Recording load(const std::string& name) {
  const std::string base = std::string(RC3D_STOCK_DATA_DIR) + "/" + name;
  Recording r;
  r.name = name;
  const auto first = read_lines(base + ".first.txt");
  if (!first.empty()) r.first = first.front();
  r.sent = read_lines(base + ".sent.txt");
  r.monitor = read_lines(base + ".mon.txt");
  for (const auto& m : read_lines(base + ".txt")) {
    parser::Perception p;
    if (!parser::parse_perception(m, p)) p.clear();
    r.real.push_back(std::move(p));
  }
  return r;
}

/// One compared quantity over a whole recording, in wire units.
struct Quantity {
  std::string name;
  double max = 0;             ///< largest |difference|
  std::size_t max_at = 0;     ///< message of it (1-based), 0 = none
  std::size_t first_any = 0;  ///< first message with any difference
  std::size_t first_over = 0; ///< first message beyond the print resolution
  int messages_over = 0;      ///< messages beyond the print resolution
  double tolerance = kPrintResolution;

  void add(std::size_t message, double diff) {
    if (!std::isfinite(diff)) diff = 1e9;
    if (diff > kSamePrint && first_any == 0) first_any = message;
    if (diff > tolerance) {
      if (first_over == 0) first_over = message;
      ++messages_over;
    }
    if (diff > max) {
      max = diff;
      max_at = message;
    }
  }
};

/// Messages where one stream has something the other has not, or a label differs.
struct Mismatches {
  std::string name;
  int count = 0;
  std::size_t first = 0;
  void add(std::size_t message, bool differs) {
    if (!differs) return;
    ++count;
    if (first == 0) first = message;
  }
};

/// The ODE auto-disable freeze (data README): GYR exactly 0 and every joint as in
/// the message before.
bool frozen(const parser::Perception& now, const parser::Perception& before) {
  if (!now.gyro_radps || now.gyro_radps->x != 0 || now.gyro_radps->y != 0 ||
      now.gyro_radps->z != 0)
    return false;
  for (std::size_t j = 0; j < now.joint_angle_rad.size(); ++j)
    if (now.joint_angle_rad[j] != before.joint_angle_rad[j]) return false;
  return true;
}

struct Comparison {
  std::size_t messages = 0;
  Quantity time_step{"time step [s]"};
  Quantity gyr{"GYR [deg/s]"};
  Quantity acc{"ACC [m/s^2]"};
  Quantity hj{"HJ [deg]", 0, 0, 0, 0, 0, 0.1};  // done-when bar: 0.1 deg
  Quantity frp_f{"FRP f [% of |f|, |f| >= 5 N]", 0, 0, 0, 0, 0, 2.0};  // bar: 2 %
  Quantity frp_c{"FRP c [m]"};
  Quantity mypos{"mypos [m]"};
  Quantity myorien{"myorien [deg]"};
  Mismatches play_mode{"GS pm"};
  Mismatches game_time{"GS t"};
  Mismatches unum_team{"GS unum/team"};
  Mismatches frp_presence{"FRP presence"};
  Mismatches see_presence{"See presence"};
  Mismatches freeze{"auto-disable freeze"};
  Mismatches gyr_zero_sign{"GYR sign of a printed 0.00"};
  std::vector<std::size_t> real_frozen, ours_frozen;
};

void compare_vec(Quantity& q, std::size_t k, const parser::Vec3& a, const parser::Vec3& b,
                 double scale = 1.0) {
  q.add(k, std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)}) * scale);
}

void compare_frp(Comparison& c, std::size_t k, const parser::Perception& ours,
                 const parser::Perception& real) {
  for (int s = 0; s < parser::kFootSensorCount; ++s) {
    const auto sensor = static_cast<parser::FootSensor>(s);
    const auto& a = ours.frp(sensor);
    const auto& b = real.frp(sensor);
    c.frp_presence.add(k, a.has_value() != b.has_value());
    if (!a || !b) continue;
    compare_vec(c.frp_c, k, a->point_m, b->point_m);
    const double fx = a->force_n.x - b->force_n.x, fy = a->force_n.y - b->force_n.y,
                 fz = a->force_n.z - b->force_n.z;
    const double norm =
        std::sqrt(b->force_n.x * b->force_n.x + b->force_n.y * b->force_n.y +
                  b->force_n.z * b->force_n.z);
    // Light touches (a foot landing or lifting) are compared against 5 N.
    c.frp_f.add(k, 100.0 * std::sqrt(fx * fx + fy * fy + fz * fz) / std::max(norm, 5.0));
  }
}

void compare_message(Comparison& c, std::size_t k, const parser::Perception& ours,
                     const parser::Perception& real, const parser::Perception* ours_before,
                     const parser::Perception* real_before) {
  ++c.messages;
  if (ours_before && real_before && ours.time_s && real.time_s && ours_before->time_s &&
      real_before->time_s)
    c.time_step.add(k, std::abs((*ours.time_s - *ours_before->time_s) -
                                (*real.time_s - *real_before->time_s)));
  const bool gs = ours.game_state && real.game_state;
  c.play_mode.add(k, !gs || ours.game_state->play_mode_name() != real.game_state->play_mode_name());
  c.game_time.add(k, !gs || std::abs(ours.game_state->game_time_s - real.game_state->game_time_s) >
                                kSamePrint);
  c.unum_team.add(k, !gs || ours.game_state->unum != real.game_state->unum ||
                         ours.game_state->team != real.game_state->team);
  if (ours.gyro_radps && real.gyro_radps) {
    compare_vec(c.gyr, k, *ours.gyro_radps, *real.gyro_radps, kRadToDeg);
    // "-0.00" vs "0.00" (a frozen robot's gyro is exactly +0 in the stock server).
    const auto& a = *ours.gyro_radps;
    const auto& b = *real.gyro_radps;
    auto sign_differs = [](double x, double y) {
      return x == 0 && y == 0 && std::signbit(x) != std::signbit(y);
    };
    c.gyr_zero_sign.add(k, sign_differs(a.x, b.x) || sign_differs(a.y, b.y) ||
                               sign_differs(a.z, b.z));
  }
  if (ours.acc_mps2 && real.acc_mps2) compare_vec(c.acc, k, *ours.acc_mps2, *real.acc_mps2);
  double hj = 0;
  for (std::size_t j = 0; j < ours.joint_angle_rad.size(); ++j) {
    const auto& a = ours.joint_angle_rad[j];
    const auto& b = real.joint_angle_rad[j];
    if (a.has_value() != b.has_value()) hj = 1e9;
    if (a && b) hj = std::max(hj, std::abs(*a - *b) * kRadToDeg);
  }
  c.hj.add(k, hj);
  compare_frp(c, k, ours, real);
  c.see_presence.add(k, ours.has_vision != real.has_vision);
  if (ours.has_vision && real.has_vision && ours.vision.my_pos_m && real.vision.my_pos_m)
    compare_vec(c.mypos, k, *ours.vision.my_pos_m, *real.vision.my_pos_m);
  if (ours.has_vision && real.has_vision && ours.vision.my_orien_rad && real.vision.my_orien_rad)
    c.myorien.add(k, std::abs(std::remainder(*ours.vision.my_orien_rad - *real.vision.my_orien_rad,
                                             2 * std::numbers::pi)) *
                         kRadToDeg);
  if (ours_before && real_before) {
    const bool a = frozen(ours, *ours_before), b = frozen(real, *real_before);
    if (a) c.ours_frozen.push_back(k);
    if (b) c.real_frozen.push_back(k);
    c.freeze.add(k, a != b);
  }
}

Comparison compare_streams(const std::vector<parser::Perception>& ours,
                           const std::vector<parser::Perception>& real, std::size_t from,
                           std::size_t to) {
  Comparison c;
  for (std::size_t i = from - 1; i < to && i < ours.size() && i < real.size(); ++i)
    compare_message(c, i + 1, ours[i], real[i], i > 0 ? &ours[i - 1] : nullptr,
                    i > 0 ? &real[i - 1] : nullptr);
  return c;
}

std::string list(const std::vector<std::size_t>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < 20; ++i) s += (i ? "," : "") + std::to_string(v[i]);
  if (v.size() > 20) s += ",...(" + std::to_string(v.size()) + ")";
  return s.empty() ? "none" : s;
}

void print(const std::string& what, const Comparison& c) {
  std::printf("[stock] %s: %zu messages\n", what.c_str(), c.messages);
  for (const Quantity* q : {&c.time_step, &c.gyr, &c.acc, &c.hj, &c.frp_f, &c.frp_c, &c.mypos,
                            &c.myorien})
    std::printf(
        "[stock]   %-30s max %9.4f (message %zu); first difference in message %zu; first beyond "
        "%.2f in message %zu (%d messages beyond)\n",
        q->name.c_str(), q->max, q->max_at, q->first_any, q->tolerance, q->first_over,
        q->messages_over);
  for (const Mismatches* m : {&c.play_mode, &c.game_time, &c.unum_team, &c.frp_presence,
                              &c.see_presence, &c.freeze, &c.gyr_zero_sign})
    std::printf("[stock]   %-30s %d messages differ, the first is message %zu\n", m->name.c_str(),
                m->count, m->first);
  std::printf("[stock]   frozen messages: stock %s; ours %s\n", list(c.real_frozen).c_str(),
              list(c.ours_frozen).c_str());
}

/// simserver-lite run as the stock server was for the recordings: the staller
/// start-up of record.py (data README) put the first See in message 2, an agent
/// connecting directly gets it in message 1.
class StockLikeServer {
 public:
  explicit StockLikeServer(int first_see)
      : process_({"--agent-port", "0", "--monitor-port", "0", "--sync", "--noise", "off",
                  "--ground-truth-in-see", "--first-see", std::to_string(first_see)}) {
    ports_ = ports_of(process_.line());
  }
  ~StockLikeServer() {
    process_.signal(SIGTERM);
    (void)process_.wait(5s);
  }
  bool ok() const { return ports_.has_value(); }
  std::uint16_t agent_port() const { return static_cast<std::uint16_t>(ports_->first); }
  std::uint16_t monitor_port() const { return static_cast<std::uint16_t>(ports_->second); }

 private:
  Process process_;
  std::optional<std::pair<int, int>> ports_;
};

/// Reads every monitor frame already there (the server drops a monitor that does
/// not read).
void drain(Client& monitor) {
  while (monitor.receive(1ms)) {
  }
}

/// Replays `r` into `server`: our parsed messages, or `error`.
std::vector<parser::Perception> replay(const StockLikeServer& server, const Recording& r,
                                       std::string& error) {
  std::vector<parser::Perception> ours;
  // RC3D_STOCK_DUMP_DIR=dir: our messages go to dir/NAME.txt (to diff by hand).
  std::ofstream dump;
  if (const char* dir = std::getenv("RC3D_STOCK_DUMP_DIR"))
    dump.open(std::string(dir) + "/" + r.name + ".txt");
  Client monitor(server.monitor_port());
  Client agent(server.agent_port());
  if (!monitor.connected() || !agent.connected() || !agent.send(r.first)) {
    error = "cannot connect / send the first frame";
    return ours;
  }
  for (std::size_t k = 1; k <= r.real.size(); ++k) {
    std::string text;
    auto got = receive_perception(agent, k, 20s, &text);  // generous: a loaded 2-core machine
    if (auto* why = std::get_if<std::string>(&got)) {
      error = *why;
      return ours;
    }
    ours.push_back(std::move(std::get<parser::Perception>(got)));
    if (dump) dump << text << '\n';
    drain(monitor);
    if (k <= r.monitor.size() && !r.monitor[k - 1].empty()) {
      if (!monitor.send(r.monitor[k - 1])) {
        error = "monitor send failed after message " + std::to_string(k);
        return ours;
      }
      // The trainer frame must be read before the agent's reply lets the cycle run.
      std::this_thread::sleep_for(50ms);
    }
    if (!agent.send(r.sent[k - 1])) {
      error = "send failed after message " + std::to_string(k);
      return ours;
    }
  }
  return ours;
}

/// What a replay must meet (measured; FIDELITY.md). A quantity's bound is on its
/// largest difference; `from`/`to` select the messages (1-based, inclusive).
struct Bounds {
  std::size_t from = 1, to = 0;  ///< 0 = up to the end
  double gyr = 0, acc = 0, hj = 0, frp_f = 0, frp_c = 0, mypos = 0, myorien = 0;
  int play_mode = 0, frp_presence = 0, see_presence = 0, freeze = 0;
  /// Messages with a GYR number printed "-0.00" in one stream, "0.00" in the other:
  /// mostly the sign of a number below 0.005 (noise), so only bounded where tight.
  int gyr_zero_sign = 1000;
};

void expect_within(const std::string& what, const Comparison& c, const Bounds& b) {
  EXPECT_LE(c.time_step.max, kSamePrint) << what;
  EXPECT_LE(c.gyr.max, b.gyr) << what << ": GYR, message " << c.gyr.max_at;
  EXPECT_LE(c.acc.max, b.acc) << what << ": ACC, message " << c.acc.max_at;
  EXPECT_LE(c.hj.max, b.hj) << what << ": HJ, message " << c.hj.max_at;
  EXPECT_LE(c.frp_f.max, b.frp_f) << what << ": FRP f, message " << c.frp_f.max_at;
  EXPECT_LE(c.frp_c.max, b.frp_c) << what << ": FRP c, message " << c.frp_c.max_at;
  EXPECT_LE(c.mypos.max, b.mypos) << what << ": mypos, message " << c.mypos.max_at;
  EXPECT_LE(c.myorien.max, b.myorien) << what << ": myorien, message " << c.myorien.max_at;
  EXPECT_LE(c.play_mode.count, b.play_mode) << what << ": pm, first " << c.play_mode.first;
  EXPECT_EQ(c.unum_team.count, 0) << what << ": unum/team, first " << c.unum_team.first;
  EXPECT_LE(c.frp_presence.count, b.frp_presence)
      << what << ": FRP, first " << c.frp_presence.first;
  EXPECT_LE(c.see_presence.count, b.see_presence)
      << what << ": See, first " << c.see_presence.first;
  EXPECT_LE(c.freeze.count, b.freeze) << what << ": freeze, first " << c.freeze.first;
  EXPECT_LE(c.gyr_zero_sign.count, b.gyr_zero_sign)
      << what << ": GYR -0.00 / 0.00, first " << c.gyr_zero_sign.first;
}

void run(const std::string& name, const std::vector<Bounds>& bounds, int first_see = 2) {
  const Recording r = load(name);
  ASSERT_FALSE(r.real.empty()) << "missing recording " << name;
  ASSERT_FALSE(r.first.empty()) << name << ".first.txt";
  ASSERT_EQ(r.sent.size(), r.real.size()) << name << ".sent.txt";
  for (std::size_t i = 0; i < r.real.size(); ++i)
    ASSERT_TRUE(r.real[i].time_s) << name << " message " << i + 1 << " does not parse";
  StockLikeServer server(first_see);
  ASSERT_TRUE(server.ok()) << "no ports line from simserver-lite";
  std::string error;
  const auto ours = replay(server, r, error);
  ASSERT_TRUE(error.empty()) << name << ": " << error;
  ASSERT_EQ(ours.size(), r.real.size());
  for (const Bounds& b : bounds) {
    const std::size_t to = b.to == 0 ? r.real.size() : b.to;
    const std::string what =
        name + " (messages " + std::to_string(b.from) + "-" + std::to_string(to) + ")";
    const auto c = compare_streams(ours, r.real, b.from, to);
    print(what, c);
    expect_within(what, c, b);
  }
}

// Every stock capture replays identically (FIDELITY.md): every printed number of
// every message equal, the same predicates, play modes, freezes and signs of zero.
// The ODE state under them is identical too, number for number, which the ODE trace
// shows (simserver-lite/fidelity/ode_trace); a regression in the physics, the
// perceptors' float arithmetic or the cycle's order fails here at its first message.
constexpr double kSame = kSamePrint;

Bounds identical() {
  return Bounds{.gyr = kSame, .acc = kSame, .hj = kSame, .frp_f = kSame, .frp_c = kSame,
                .mypos = kSame, .myorien = kSame, .gyr_zero_sign = 0};
}

// Beams every cycle until message 153: ODE auto-disable freezes the robot in messages
// 3, 12, 22, ..., 152 (gyro exactly 0, joints unchanged); raj1, resting on its 120°
// stop with the motor pushing, overshoots it by 1.15° after the freezes of 132 and 142.
TEST(StockReplay, BeamRepeat) { run("beam_repeat", {identical()}); }
// Our agent's table2-forward, beamed every cycle until message 100, 13 s of walking.
TEST(StockReplay, BeamWalk) { run("beam_walk", {identical()}); }
// A 9 s turn in place, gyro up to 130 °/s and the feet slipping: the chaotic one.
TEST(StockReplay, Turn) { run("turn", {identical()}); }
TEST(StockReplay, LostCommand) {
  // Recorded directly (no staller: See in 1, 4, 7, ...): init after message 1,
  // (he1 1.0) after message 20 only. The command lands in the step in which the
  // idle robot falls asleep and is lost in both servers (hj1 stays 0).
  run("lost_command", {identical()}, 1);
  const Recording r = load("lost_command");
  ASSERT_EQ(r.real.size(), 25u);
  for (std::size_t i = 20; i < r.real.size(); ++i)
    EXPECT_EQ(r.real[i].joint(nao::JointId::kHeadYaw), r.real[19].joint(nao::JointId::kHeadYaw))
        << "the stock server's head moved in message " << i + 1;
}
TEST(StockReplay, Fall) { run("fall", {identical()}); }
// Type 4 (toes): the foot and toe numbers that naolegtoe.rsg derives step by step.
TEST(StockReplay, Type4Walk) { run("type4_walk", {identical()}); }
TEST(StockReplay, Type4Fall) { run("type4_fall", {identical()}); }
// Types 1-3: table2-forward at each type's speed; type 3's wide hips and long limbs
// are the rsg numbers that its 6-digit evaluation changes most (rsg_numbers.cpp).
TEST(StockReplay, Type1Walk) { run("type1_walk", {identical()}); }
TEST(StockReplay, Type2Walk) { run("type2_walk", {identical()}); }
TEST(StockReplay, Type3Walk) { run("type3_walk", {identical()}); }
// The BeforeKickOff rule (probes beaming a robot near the centre line): moved to
// x = -2.5 after the step that follows a beam putting a collider centre over the line,
// left alone when only extents reach over it. In the beam's message the gyro is 0.00
// (the move zeroed the velocities) while vision still sees the beamed position, and
// the robot beamed onto the ball (beam_half, message 13) has no FRP: the ball's
// collider comes first in those pairs.
TEST(StockReplay, BeamHalf) { run("beam_half", {identical()}); }
TEST(StockReplay, BeamHalf2) { run("beam_half2", {identical()}); }
// The UT base agent's kick (its fixedKickAgent): beams beside the ball every cycle, a
// left-leg kick that sends the ball 6 m; the kicking foot on the ball gives no FRP.
TEST(StockReplay, UtKick) { run("ut_kick", {identical()}); }
// Another team's agent (the UT Austin Villa base agent): its own beam in every cycle
// for 2.25 s, then PlayOn and a ball ahead, behind, left and right of it, so it walks
// every way and turns; 800 messages.
TEST(StockReplay, UtBall) { run("ut_ball", {identical()}); }

}  // namespace
}  // namespace rc3d::sim::server::test
