// The simserver-lite EXECUTABLE against the stock rcssserver3d 0.7.3. Every recording of
// tests/data/rcssserver3d-0.7.3/ (see its README.md) is replayed over TCP: simserver-lite
// runs as the stock server ran (--sync, 2 decimals, --ground-truth-in-see, --first-see 2
// for record.py's staller start-up, 1 for a direct connection), except that its vision
// noise is off; a client sends the recorded first frame (scene), then line k of
// NAME.sent.txt after message k; a trainer sends the frames of NAME.mon.txt on the
// monitor port after message k. Every message is checked four ways:
//  1. Text (stock_compare.hpp): equal to the recording's byte for byte once the value of
//     `(time (now T))` is masked and See is cut down to its mypos, myorien and ballpos.
//     That is every GS, hear, GYR, ACC, HJ and FRP predicate with its labels, numbers and
//     signs of zero, the predicates' order, where See is, and the ground truth in it.
//  2. Quantities (stock_compare.hpp): the same numbers parsed, to print which quantity
//     differs, where and by how much, and what the text cannot show: the time step
//     (0.02 s) and ODE's auto-disable freezes.
//  3. See contents (stock_vision.hpp). The recordings were made with vision noise on and
//     simserver-lite draws its noise from its own generator, so these cannot be equal.
//     The items seen by both are printed in the same order; an item seen by one server
//     only is at the edge of the view (where the stock server's calibration offset
//     decides) or a cut line the stock server drops; every polar number of an item seen
//     by both is within 5 σ of the noise beyond what the calibration offset and the
//     print explain, with an rms of at most 1 σ. A camera turned or tilted by 0.3°, or
//     with distances 0.5 % long, fails this (asserted).
//  4. See whole (stock_see_exact.hpp): every item, as text, against the stock server's
//     own See with its vision noise off for the same commands (noise_off/NAME.see.txt).
// The recordings made with the stock server's vision noise off (vision_*) get checks 1,
// 2 and 4 against the recording itself.
#include <gtest/gtest.h>

#include "process_harness.hpp"
#include "server_harness.hpp"
#include "stock_compare.hpp"
#include "stock_see_exact.hpp"
#include "stock_vision.hpp"

#include <linux/sockios.h>
#include <sys/ioctl.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace rc3d::sim::server::test {
namespace {

using namespace std::chrono_literals;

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
  std::vector<std::string> text;
  std::vector<parser::Perception> real;
  std::vector<std::vector<std::string>> see_keys;  ///< of each message (stock_vision.hpp)
};

Recording load(const std::string& name) {
  const std::string base = std::string(RC3D_STOCK_DATA_DIR) + "/" + name;
  Recording r;
  r.name = name;
  const auto first = read_lines(base + ".first.txt");
  if (!first.empty()) r.first = first.front();
  r.sent = read_lines(base + ".sent.txt");
  r.monitor = read_lines(base + ".mon.txt");
  r.text = read_lines(base + ".txt");
  for (const auto& m : r.text) {
    r.real.push_back(parse(m));
    r.see_keys.push_back(see_keys(m));
  }
  return r;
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

/// The trainer on the monitor port: it reads whatever the server sends (the server
/// drops a monitor that does not read) and sends trainer frames.
class TrainerPort {
 public:
  explicit TrainerPort(std::uint16_t port) : socket_(io_) {
    boost::system::error_code ec;
    socket_.connect({boost::asio::ip::make_address("127.0.0.1"), port}, ec);
    connected_ = !ec;
    if (connected_) socket_.set_option(boost::asio::ip::tcp::no_delay(true), ec);
  }
  bool connected() const { return connected_; }

  /// Reads every byte already there.
  void drain() {
    std::vector<char> buffer(1 << 16);
    boost::system::error_code ec;
    while (!ec && socket_.available(ec) > 0) socket_.read_some(boost::asio::buffer(buffer), ec);
  }

  /// Sends `payload` as one frame and returns once the server's kernel has acknowledged
  /// every byte of it (SIOCOUTQ, the bytes sent but not acknowledged, is 0); false on a
  /// socket error or after `timeout`. An acknowledged byte is in the server's socket
  /// buffer, so the server's event loop reads the frame no later than an agent reply
  /// sent after this returns, and queues its commands before the cycle that reply lets
  /// run (the server posts the cycle from the reply's handler). No sleep decides it.
  bool send_acknowledged(std::string_view payload, std::chrono::milliseconds timeout) {
    const std::string frame = parser::encode_frame(payload);
    boost::system::error_code ec;
    boost::asio::write(socket_, boost::asio::buffer(frame), ec);
    if (ec) return false;
    const auto until = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      int unacknowledged = 0;
      if (::ioctl(socket_.native_handle(), SIOCOUTQ, &unacknowledged) != 0) return false;
      if (unacknowledged == 0) return true;
      if (std::chrono::steady_clock::now() >= until) return false;
      std::this_thread::sleep_for(100us);  // paces the poll; the order does not depend on it
    }
  }

 private:
  boost::asio::io_context io_;
  boost::asio::ip::tcp::socket socket_;
  bool connected_ = false;
};

/// Our side of a replay: every message as received and parsed.
struct Replayed {
  std::vector<std::string> text;
  std::vector<parser::Perception> parsed;
  std::vector<std::vector<std::string>> see_keys;  ///< of each message (stock_vision.hpp)
  std::string error;                               ///< empty when every message came
};

/// Replays `r` into `server`.
Replayed replay(const StockLikeServer& server, const Recording& r) {
  Replayed ours;
  // RC3D_STOCK_DUMP_DIR=dir: our messages go to dir/NAME.txt (to diff by hand).
  std::ofstream dump;
  if (const char* dir = std::getenv("RC3D_STOCK_DUMP_DIR"))
    dump.open(std::string(dir) + "/" + r.name + ".txt");
  TrainerPort trainer(server.monitor_port());
  Client agent(server.agent_port());
  if (!trainer.connected() || !agent.connected() || !agent.send(r.first)) {
    ours.error = "cannot connect / send the first frame";
    return ours;
  }
  for (std::size_t k = 1; k <= r.real.size(); ++k) {
    std::string text;
    auto got = receive_perception(agent, k, 20s, &text);  // generous: a loaded 2-core machine
    if (auto* why = std::get_if<std::string>(&got)) {
      ours.error = *why;
      return ours;
    }
    ours.parsed.push_back(std::move(std::get<parser::Perception>(got)));
    if (dump) dump << text << '\n';
    ours.see_keys.push_back(see_keys(text));
    ours.text.push_back(std::move(text));
    trainer.drain();
    if (k <= r.monitor.size() && !r.monitor[k - 1].empty() &&
        !trainer.send_acknowledged(r.monitor[k - 1], 10s)) {
      ours.error = "trainer frame after message " + std::to_string(k) + " not acknowledged";
      return ours;
    }
    if (!agent.send(r.sent[k - 1])) {
      ours.error = "send failed after message " + std::to_string(k);
      return ours;
    }
  }
  return ours;
}

/// Checks 1 and 2: the texts outside See's vision are equal and so is every quantity.
void expect_identical(const Recording& r, const Replayed& ours) {
  TextDiff text;
  Comparison c;
  for (std::size_t i = 0; i < r.real.size(); ++i) {
    text.add(i + 1, text_outside_vision(ours.text[i]), text_outside_vision(r.text[i]));
    compare_message(c, i + 1, ours.parsed[i], r.real[i], i > 0 ? &ours.parsed[i - 1] : nullptr,
                    i > 0 ? &r.real[i - 1] : nullptr);
  }
  std::printf("[stock] %s: %d of %zu texts differ outside See's vision%s%s\n", r.name.c_str(),
              text.messages, r.real.size(), text.first ? ", the first in message " : "",
              text.first ? (std::to_string(text.first) + ", " + text.first_what).c_str() : "");
  print(r.name, c);
  const std::string& n = r.name;
  EXPECT_EQ(text.messages, 0) << n << ": message " << text.first << ", " << text.first_what;
  EXPECT_LE(c.time_step.max, kSamePrint) << n << ": time step, message " << c.time_step.max_at;
  for (const Quantity* q :
       {&c.gyr, &c.acc, &c.hj, &c.frp_f, &c.frp_c, &c.mypos, &c.myorien, &c.ballpos})
    EXPECT_LE(q->max, kSamePrint) << n << ": " << q->name << ", message " << q->max_at;
  for (const Mismatches* m :
       {&c.presence, &c.play_mode, &c.game_time, &c.identity, &c.frp_presence, &c.see_presence,
        &c.ground_truth_presence, &c.hear, &c.freeze, &c.gyr_zero_sign})
    EXPECT_EQ(m->count, 0) << n << ": " << m->name << ", first in message " << m->first;
}

/// Check 3 over the messages both streams have a See in.
VisionNoise compare_vision(const Recording& r, const Replayed& ours) {
  VisionNoise v;
  for (std::size_t i = 0; i < r.real.size(); ++i)
    if (ours.parsed[i].has_vision && r.real[i].has_vision)
      compare_see(v, i + 1, ours.see_keys[i], ours.parsed[i].vision, r.see_keys[i],
                  r.real[i].vision);
  return v;
}

bool within_noise(const VisionNoise& v) {
  bool ok = v.sees > 0 && v.unexplained == 0 &&
            v.lines_ours_only <= vision_model::kMaxUncutShare * v.lines_cut &&
            v.lines_stock_uncut <= vision_model::kMaxUncutShare * v.lines_cut;
  for (const NoiseFit* f : {&v.object, &v.line_end, &v.line_border})
    ok = ok && f->max_z <= vision_model::kMaxSigmas && f->rms() <= 1.0;
  return ok;
}

void expect_within_noise(const std::string& name, const VisionNoise& v) {
  print(name, v);
  EXPECT_GT(v.sees, 0) << name;
  EXPECT_EQ(v.unexplained, 0) << name << ": " << v.first_unexplained;
  EXPECT_LE(v.lines_ours_only, vision_model::kMaxUncutShare * v.lines_cut)
      << name << ": cut lines missing from the stock server's See";
  EXPECT_LE(v.lines_stock_uncut, vision_model::kMaxUncutShare * v.lines_cut)
      << name << ": cut lines missing from our See";
  // Under the noise model no z exceeds kMaxSigmas and their rms is at most 1 (each z is
  // at most |noise| / σ).
  for (const NoiseFit* f : {&v.object, &v.line_end, &v.line_border}) {
    EXPECT_LE(f->max_z, vision_model::kMaxSigmas)
        << name << ": " << f->name << ", message " << f->max_at;
    EXPECT_LE(f->rms(), 1.0) << name << ": " << f->name;
  }
}

/// Our replay's See numbers as a camera turned by `theta_deg` and `phi_deg`, with its
/// distances scaled by `scale`, would print them.
Replayed with_camera_error(Replayed ours, double theta_deg, double phi_deg, double scale) {
  auto shift = [&](parser::Polar& p) {
    p.theta_rad += theta_deg / kRadToDeg;
    p.phi_rad += phi_deg / kRadToDeg;
    p.distance_m *= scale;
  };
  for (auto& m : ours.parsed) {
    for (auto& l : m.vision.landmarks)
      if (l) shift(*l);
    for (auto& player : m.vision.players)
      for (auto& part : player.parts)
        if (part) shift(*part);
    for (auto& line : m.vision.lines) {
      shift(line.begin);
      shift(line.end);
    }
  }
  return ours;
}

/// The See check resolves small errors of the camera: each of these fails it.
void expect_camera_errors_fail(const Recording& r, const Replayed& ours) {
  struct Error {
    const char* what;
    double theta_deg, phi_deg, scale;
  };
  for (const Error& e :
       {Error{"turned 0.3 deg left", 0.3, 0, 1}, Error{"tilted 0.3 deg up", 0, 0.3, 1},
        Error{"with distances 0.5 % long", 0, 0, 1.005}})
    EXPECT_FALSE(
        within_noise(compare_vision(r, with_camera_error(ours, e.theta_deg, e.phi_deg, e.scale))))
        << r.name << ": a camera " << e.what << " passes the See check";
}

/// A recording replayed into simserver-lite, checked before anything is compared.
struct Replay {
  Recording recording;
  Replayed ours;
};

Replay replay_recording(const std::string& name, int first_see) {
  Replay out{.recording = load(name), .ours = {}};
  const Recording& r = out.recording;
  EXPECT_FALSE(r.real.empty()) << "missing recording " << name;
  EXPECT_FALSE(r.first.empty()) << name << ".first.txt";
  EXPECT_EQ(r.sent.size(), r.real.size()) << name << ".sent.txt";
  for (std::size_t i = 0; i < r.real.size(); ++i)
    EXPECT_TRUE(r.real[i].time_s) << name << " message " << i + 1 << " does not parse";
  if (r.real.empty() || r.first.empty() || r.sent.size() != r.real.size()) {
    out.ours.error = "recording incomplete";
    return out;
  }
  StockLikeServer server(first_see);
  if (!server.ok()) {
    out.ours.error = "no ports line from simserver-lite";
    return out;
  }
  out.ours = replay(server, r);
  if (out.ours.error.empty() && out.ours.parsed.size() != r.real.size())
    out.ours.error = "message count";
  return out;
}

/// Check 4: every See against the stock server's own with its vision noise off
/// (noise_off/NAME.see.txt: the recording's commands replayed into
/// simserver-lite/fidelity/stock_noise_off.sh; line k is message k's See, empty when it
/// has none), item by item and whole (stock_see_exact.hpp).
void expect_see_as_noise_off_stock(const Recording& r, const Replayed& ours) {
  const auto stock =
      read_lines(std::string(RC3D_STOCK_DATA_DIR) + "/noise_off/" + r.name + ".see.txt");
  ASSERT_EQ(stock.size(), r.text.size()) << "noise_off/" << r.name << ".see.txt";
  SeeExact see;
  for (std::size_t i = 0; i < stock.size(); ++i) see.add(i + 1, ours.text[i], stock[i]);
  see.print(r.name + " (noise-off stock See)");
  EXPECT_GT(see.sees, 0) << r.name;
  EXPECT_EQ(see.differences(), 0) << r.name << ": " << see.first;
}

/// A recording made with vision noise on: checks 1, 2, 3 and 4.
void run(const std::string& name, int first_see = 2) {
  const Replay p = replay_recording(name, first_see);
  ASSERT_TRUE(p.ours.error.empty()) << name << ": " << p.ours.error;
  expect_identical(p.recording, p.ours);
  expect_within_noise(name, compare_vision(p.recording, p.ours));
  expect_camera_errors_fail(p.recording, p.ours);
  expect_see_as_noise_off_stock(p.recording, p.ours);
}

/// A recording made with vision noise off (simserver-lite/fidelity/stock_noise_off.sh):
/// checks 1 and 2, and every See compared whole, item by item (stock_see_exact.hpp):
/// each flag, goal post, ball, body part and line with its numbers to the printed
/// precision, and the same items in view in the same order. Returns the comparison.
SeeExact run_noise_off(const std::string& name) {
  const Replay p = replay_recording(name, 2);
  SeeExact see;
  EXPECT_TRUE(p.ours.error.empty()) << name << ": " << p.ours.error;
  if (!p.ours.error.empty()) return see;
  expect_identical(p.recording, p.ours);
  for (std::size_t i = 0; i < p.recording.text.size(); ++i)
    see.add(i + 1, p.ours.text[i], p.recording.text[i]);
  see.print(name);
  EXPECT_GT(see.sees, 0) << name;
  EXPECT_EQ(see.differences(), 0) << name << ": " << see.first;
  return see;
}

// Beams every cycle until message 153: ODE auto-disable freezes the robot in messages
// 3, 12, 22, ..., 152 (gyro exactly 0, joints unchanged); raj1, resting on its 120°
// stop with the motor pushing, overshoots it by 1.15° after the freezes of 132 and 142.
TEST(StockReplay, BeamRepeat) {
  run("beam_repeat");
}
// Our agent's table2-forward, beamed every cycle until message 100, 13 s of walking.
TEST(StockReplay, BeamWalk) {
  run("beam_walk");
}
// A 9 s turn in place, gyro up to 130 °/s and the feet slipping: the chaotic one.
TEST(StockReplay, Turn) {
  run("turn");
}
TEST(StockReplay, LostCommand) {
  // Recorded directly (no staller: See in 1, 4, 7, ...): init after message 1,
  // (he1 1.0) after message 20 only. The command lands in the step in which the
  // idle robot falls asleep and is lost in both servers (hj1 stays 0).
  run("lost_command", 1);
  const Recording r = load("lost_command");
  ASSERT_EQ(r.real.size(), 25u);
  for (std::size_t i = 20; i < r.real.size(); ++i)
    EXPECT_EQ(r.real[i].joint(nao::JointId::kHeadYaw), r.real[19].joint(nao::JointId::kHeadYaw))
        << "the stock server's head moved in message " << i + 1;
}
TEST(StockReplay, Fall) {
  run("fall");
}
// Type 4 (toes): the foot and toe numbers that naolegtoe.rsg derives step by step.
TEST(StockReplay, Type4Walk) {
  run("type4_walk");
}
TEST(StockReplay, Type4Fall) {
  run("type4_fall");
}
// Types 1-3: table2-forward at each type's speed; type 3's wide hips and long limbs
// are the rsg numbers that its 6-digit evaluation changes most (rsg_numbers.cpp).
TEST(StockReplay, Type1Walk) {
  run("type1_walk");
}
TEST(StockReplay, Type2Walk) {
  run("type2_walk");
}
TEST(StockReplay, Type3Walk) {
  run("type3_walk");
}
// The BeforeKickOff rule (probes beaming a robot near the centre line): moved to
// x = -2.5 after the step that follows a beam putting a collider centre over the line,
// left alone when only extents reach over it. In the beam's message the gyro is 0.00
// (the move zeroed the velocities) while vision still sees the beamed position, and
// the robot beamed onto the ball (beam_half, message 13) has no FRP: the ball's
// collider comes first in those pairs.
TEST(StockReplay, BeamHalf) {
  run("beam_half");
}
TEST(StockReplay, BeamHalf2) {
  run("beam_half2");
}
// The UT base agent's kick (its fixedKickAgent): beams beside the ball every cycle, a
// left-leg kick that sends the ball 6 m; the kicking foot on the ball gives no FRP.
// Its agent says something every few cycles: hear (self) in 31 messages.
TEST(StockReplay, UtKick) {
  run("ut_kick");
}
// Another team's agent (the UT Austin Villa base agent): its own beam in every cycle
// for 2.25 s, then PlayOn and a ball ahead, behind, left and right of it, so it walks
// every way and turns; 800 messages, hear (self) in 36.
TEST(StockReplay, UtBall) {
  run("ut_ball");
}

// Vision noise off (every See value compared): the UT base agent walks and turns after
// a ball put ahead of it and twice rolled through its view; it sees flags, goal posts,
// lines cut at every border of the view, the ball come and go, and its own arms and
// feet.
TEST(StockReplayNoiseOff, VisionUtBall) {
  const SeeExact see = run_noise_off("vision_ut_ball");
  using K = SeeKind;
  for (const K kind : {K::kFlag, K::kGoalPost, K::kBall, K::kPlayer, K::kLine})
    EXPECT_GT(see.items[static_cast<std::size_t>(kind)], 50)
        << "the recording shows few " << kSeeKindNames[static_cast<std::size_t>(kind)];
}

}  // namespace
}  // namespace rc3d::sim::server::test
