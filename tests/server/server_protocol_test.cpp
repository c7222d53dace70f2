// simserver-lite's server through real sockets on 127.0.0.1 (ephemeral ports):
// connection sequence, cycle timing and latency, sync-mode determinism, say/hear,
// the monitor port with trainer commands and rc3dGT, robustness against bad
// clients, and an unmodified replay of a real agent's commands.
#include <gtest/gtest.h>

#include "capture_text.hpp"
#include "server_harness.hpp"

#include "rc3d/parser/sexp.hpp"

#include <Eigen/Geometry>

#include <atomic>
#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <thread>

namespace rc3d::sim::server::test {
namespace {

using namespace std::chrono_literals;
using nao::JointId;

constexpr std::string_view kSceneNao = "(scene rsg/agent/nao/nao.rsg)";

ServerOptions sync_options(bool noise = false, std::uint64_t seed = 1) {
  ServerOptions o;
  o.sync_mode = true;
  o.noise = noise;
  o.seed = seed;
  return o;
}

double rad2deg(double r) {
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
  std::string next(std::chrono::milliseconds timeout = 5s) {
    auto m = client.receive(timeout);
    if (!m) return {};
    received.push_back(*m);
    return *m;
  }
  void reply(std::string_view commands) { client.send(std::string(commands) + "(syn)"); }
};

// ---------------------------------------------------------------- connection sequence

void check_well_behaved(std::string_view scene, int expected_joints, bool expect_toes) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok()) << server.error();
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start(scene));
  constexpr int kCycles = 120;
  int identity_messages = 0;
  int toe_pressure = 0;
  std::optional<double> last_time;
  for (int k = 1; k <= kCycles; ++k) {
    const std::string msg = agent.next();
    ASSERT_FALSE(msg.empty()) << "no percept " << k;
    parser::Perception p;
    ASSERT_TRUE(parser::parse_perception(msg, p)) << msg;
    ASSERT_TRUE(p.time_s && p.game_state);
    if (last_time) {
      EXPECT_NEAR(*p.time_s - *last_time, 0.02, 1e-6) << "message " << k;
    }
    last_time = p.time_s;
    EXPECT_EQ(p.joint_count(), expected_joints) << "message " << k;
    // As the stock 0.7.3 for an agent that connects normally: See in 1, 4, 7, ...
    EXPECT_EQ(p.has_vision, (k - 1) % 3 == 0) << "See every third percept, message " << k;
    if (p.game_state->unum) {
      ++identity_messages;
      EXPECT_EQ(*p.game_state->unum, 1);
      EXPECT_EQ(p.game_state->team, parser::TeamSide::kLeft);
      EXPECT_EQ(k, 3) << "init sent after message 1 shows in message 3";
    }
    EXPECT_EQ(p.game_state->play_mode, parser::PlayMode::kBeforeKickOff);
    EXPECT_EQ(p.game_state->game_time_s, 0.0) << "clock frozen before kick-off";
    if (p.frp(parser::FootSensor::kLeftToe) || p.frp(parser::FootSensor::kRightToe)) ++toe_pressure;
    agent.reply(k == 1 ? "(init (unum 1)(teamname Good))" : "");
  }
  EXPECT_EQ(identity_messages, 1) << "unum/team exactly once";
  if (expect_toes) {
    EXPECT_GT(toe_pressure, 0) << "type 4 toes report FRP lf1/rf1";
  } else {
    EXPECT_EQ(toe_pressure, 0);
  }
  const std::string last = agent.received.back();
  EXPECT_NE(last.find("(HJ (n llj6)"), std::string::npos);
  EXPECT_EQ(last.find("(HJ (n llj7)") != std::string::npos, expected_joints == 24);
}

TEST(ServerProtocol, WellBehavedClientGetsAPerceptEveryCycle) {
  check_well_behaved(kSceneNao, 22, false);
}

TEST(ServerProtocol, Type4HasToesAndTheirPressure) {
  check_well_behaved("(scene rsg/agent/nao/nao_hetero.rsg 4)", 24, true);
}

TEST(ServerProtocol, InitIsPlacedAtTheDefaultPlaceAndSecondTeamPlaysRight) {
  ServerOptions o = sync_options();
  o.ground_truth_in_see = true;
  ServerThread server(o);
  ASSERT_TRUE(server.ok());
  Agent a(server.agent_port());
  Agent b(server.agent_port());
  ASSERT_TRUE(a.start());
  ASSERT_TRUE(b.start());
  std::optional<parser::Vec3> pos_a;
  std::optional<parser::Vec3> pos_b;
  std::optional<parser::TeamSide> side_b;
  for (int k = 1; k <= 12; ++k) {
    const auto ma = a.next();
    ASSERT_FALSE(ma.empty());
    a.reply(k == 1 ? "(init (unum 0)(teamname A))" : "");
    const auto mb = b.next();
    ASSERT_FALSE(mb.empty());
    b.reply(k == 1 ? "(init (unum 0)(teamname B))" : "");
    const auto pa = parse(ma);
    const auto pb = parse(mb);
    if (pb.game_state && pb.game_state->team) side_b = pb.game_state->team;
    if (pa.has_vision && pa.vision.my_pos_m) pos_a = pa.vision.my_pos_m;
    if (pb.has_vision && pb.vision.my_pos_m) pos_b = pb.vision.my_pos_m;
  }
  ASSERT_TRUE(side_b);
  EXPECT_EQ(*side_b, parser::TeamSide::kRight);
  ASSERT_TRUE(pos_a && pos_b);
  // mypos is the camera in the own team frame: left at (-14.2, 9.2), right at world
  // (14.2, 9.2) = own frame (-14.2, -9.2).
  EXPECT_NEAR(pos_a->x, -14.2, 0.1);
  EXPECT_NEAR(pos_a->y, 9.2, 0.1);
  EXPECT_NEAR(pos_b->x, -14.2, 0.1);
  EXPECT_NEAR(pos_b->y, -9.2, 0.1);
}

TEST(ServerProtocol, TakenNumberIsRejectedAndARetryWithZeroWorks) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  Agent a(server.agent_port());
  Agent b(server.agent_port());
  ASSERT_TRUE(a.start());
  ASSERT_TRUE(b.start());
  std::optional<int> unum_b;
  for (int k = 1; k <= 10; ++k) {
    ASSERT_FALSE(a.next().empty());
    a.reply(k == 1 ? "(init (unum 1)(teamname Same))" : "");
    const auto pb = parse(b.next());
    ASSERT_TRUE(pb.game_state);
    if (pb.game_state->unum) unum_b = pb.game_state->unum;
    if (k == 1)
      b.reply("(init (unum 1)(teamname Same))");  // taken (a's init runs first)
    else if (k == 5)
      b.reply("(init (unum 0)(teamname Same))");
    else
      b.reply("");
    if (k == 4) {
      EXPECT_FALSE(unum_b) << "no identity after a rejected init";
    }
  }
  EXPECT_TRUE(server.find_log({"init rejected", "already taken"}));
  ASSERT_TRUE(unum_b);
  EXPECT_EQ(*unum_b, 2);
}

// ---------------------------------------------------------------- latency

/// hj1 (degrees) of messages 1..count when the agent sends init after message 1
/// and `(he1 1.0)` after message `k` only (the motor keeps its velocity).
std::vector<double> head_yaw_after_one_command(int k, int count) {
  ServerThread server(sync_options());
  std::vector<double> hj1;
  if (!server.ok()) return hj1;
  Agent agent(server.agent_port());
  if (!agent.start()) return hj1;
  for (int m = 1; m <= count; ++m) {
    const auto msg = agent.next();
    if (msg.empty()) return hj1;
    const auto p = parse(msg);
    if (!p.joint(JointId::kHeadYaw)) return hj1;
    hj1.push_back(rad2deg(*p.joint(JointId::kHeadYaw)));
    agent.reply(m == 1 ? "(init (unum 1)(teamname L))" : m == k ? "(he1 1.0)" : "");
  }
  return hj1;
}

TEST(ServerProtocol, HingeCommandAfterMessageKShowsInMessageKPlus2) {
  // By message 30 the robot, standing still since its init, is asleep (ODE
  // auto-disable); the command wakes the head's body and so the robot (as
  // SimSpark's HingeEffector: body->Enable() if it is disabled).
  constexpr int kK = 30;
  const auto hj1 = head_yaw_after_one_command(kK, kK + 4);
  ASSERT_EQ(hj1.size(), static_cast<std::size_t>(kK + 4));
  // hj1[i] is message i+1.
  EXPECT_NEAR(hj1[kK], hj1[kK - 1], 0.02) << "message k+1 is not affected yet";
  EXPECT_GT(hj1[kK + 1] - hj1[kK], 0.8) << "message k+2 moved by about 1 rad/s * 0.02 s";
  EXPECT_NEAR(hj1[kK + 2] - hj1[kK + 1], rad2deg(0.02), 0.2);
}

TEST(ServerProtocol, HingeCommandInTheStepTheRobotFallsAsleepIsLost) {
  // The robot's bodies have been idle for 10 steps exactly in the step that the
  // reply to message 20 drives: the head's body is still enabled when the command
  // arrives, so it is not woken (SimSpark's HingeEffector enables only a disabled
  // body), and ODE's dInternalHandleAutoDisabling, at the start of that very
  // dWorldStep, disables every body of the robot: no island is stepped, and the
  // motor velocity set on the joint never acts. Nothing wakes the robot again.
  constexpr int kK = 20;
  const auto hj1 = head_yaw_after_one_command(kK, kK + 10);
  ASSERT_EQ(hj1.size(), static_cast<std::size_t>(kK + 10));
  for (int i = kK; i < kK + 10; ++i) EXPECT_EQ(hj1[i], hj1[kK - 1]) << "message " << i + 1;
}

// ---------------------------------------------------------------- determinism

std::vector<std::string> scripted_run(std::uint64_t seed) {
  ServerThread server(sync_options(true, seed));
  if (!server.ok()) return {};
  Agent agent(server.agent_port());
  if (!agent.start()) return {};
  for (int k = 1; k <= 150; ++k) {
    if (agent.next().empty()) return {};
    std::string cmd;
    if (k == 1) cmd = "(init (unum 1)(teamname Det))";
    if (k == 4) cmd = "(beam -3 1 45)";
    if (k > 5) {
      char buffer[96];
      std::snprintf(buffer, sizeof buffer, "(he1 %.3f)(lle3 %.3f)(rle4 %.3f)", std::sin(0.1 * k),
                    0.5 * std::sin(0.07 * k), -0.5 * std::sin(0.05 * k));
      cmd = buffer;
    }
    agent.reply(cmd);
  }
  return agent.received;
}

TEST(ServerProtocol, SyncModeIsDeterministicForASeed) {
  const auto a = scripted_run(7);
  const auto b = scripted_run(7);
  ASSERT_EQ(a.size(), 150u);
  ASSERT_EQ(b.size(), 150u);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "message " << i + 1;
  const auto c = scripted_run(8);
  ASSERT_EQ(c.size(), 150u);
  EXPECT_NE(a, c) << "the seed must matter (beam and vision noise are on)";
}

// ---------------------------------------------------------------- say / hear

TEST(ServerProtocol, SayIsHeardBySelfTeammatesAndOpponentsWithCapacity) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  std::vector<std::unique_ptr<Agent>> agents;
  const char* inits[] = {"(init (unum 1)(teamname Red))", "(init (unum 2)(teamname Red))",
                         "(init (unum 1)(teamname Blue))"};
  // Connect all three first: in sync mode every connected agent must answer.
  for (int i = 0; i < 3; ++i) {
    agents.push_back(std::make_unique<Agent>(server.agent_port()));
    ASSERT_TRUE(agents.back()->start());
  }
  std::vector<std::vector<parser::Perception>> heard(3);
  for (int k = 0; k < 12; ++k) {
    for (int i = 0; i < 3; ++i) {
      const auto msg = agents[i]->next();
      ASSERT_FALSE(msg.empty());
      heard[i].push_back(parse(msg));
      // Red 1 speaks on two consecutive cycles (k = 6, 7): the second is lost for
      // the listeners (capacity), but the speaker always hears itself.
      std::string reply = k == 0 ? inits[i] : "";
      if (i == 0 && (k == 6 || k == 7)) reply = k == 6 ? "(say msgA)" : "(say msgB)";
      agents[i]->reply(reply);
    }
  }
  auto find = [](const std::vector<parser::Perception>& stream, const std::string& text) {
    std::vector<parser::Hear> out;
    for (const auto& p : stream)
      for (const auto& h : p.hear)
        if (h.message == text) out.push_back(h);
    return out;
  };
  const auto selfA = find(heard[0], "msgA");
  ASSERT_EQ(selfA.size(), 1u);
  EXPECT_TRUE(selfA[0].self);
  EXPECT_EQ(selfA[0].team, "Red");
  EXPECT_EQ(find(heard[0], "msgB").size(), 1u) << "own messages are always heard";
  const auto mateA = find(heard[1], "msgA");
  ASSERT_EQ(mateA.size(), 1u);
  EXPECT_FALSE(mateA[0].self);
  // Red 1 at (-14.2, 9.2), Red 2 at (-14.2, 8.0): the speaker is at +y: 90 deg.
  EXPECT_NEAR(rad2deg(mateA[0].direction_rad), 90.0, 3.0);
  EXPECT_TRUE(find(heard[1], "msgB").empty()) << "teammate capacity: 1 message per 2 cycles";
  const auto oppA = find(heard[2], "msgA");
  ASSERT_EQ(oppA.size(), 1u);
  EXPECT_EQ(oppA[0].team, "Red");
  // Blue 1 at (14.2, 9.2); in the right team's frame the speaker is straight ahead.
  EXPECT_NEAR(rad2deg(oppA[0].direction_rad), 0.0, 3.0);
  EXPECT_TRUE(find(heard[2], "msgB").empty());
}

// ---------------------------------------------------------------- monitor

/// A monitor that reads messages into a list.
struct Monitor {
  Client client;
  std::vector<std::string> received;
  explicit Monitor(std::uint16_t port) : client(port) {}
  std::string next(std::chrono::milliseconds timeout = 3s) {
    auto m = client.receive(timeout);
    if (!m) return {};
    received.push_back(*m);
    return *m;
  }
  void drain() {
    while (auto m = client.receive(30ms)) received.push_back(*m);
  }
};

struct GtAgent {
  double x = 0, y = 0, z = 0, qw = 1, qx = 0, qy = 0, qz = 0;
};
struct GtMessage {
  double t = -1;
  std::vector<GtAgent> agents;
  double ball[3] = {0, 0, 0};
};

std::optional<GtMessage> parse_gt(const std::string& msg) {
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

TEST(ServerMonitor, FullStateHeaderMatchesTheRealServer) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start());
  for (int k = 1; k <= 4; ++k) {
    ASSERT_FALSE(agent.next().empty());
    agent.reply(k == 1 ? "(init (unum 1)(teamname RefTest))" : "");
  }
  Monitor monitor(server.monitor_port());
  const std::string full = monitor.next();
  ASSERT_FALSE(full.empty());
  const std::string real = capture_line("monitor.txt", 1);
  ASSERT_FALSE(real.empty()) << "missing fixture monitor.txt";
  EXPECT_EQ(first_list(full), first_list(real));
  EXPECT_NE(full.find(")(RSG 0 1)("), std::string::npos);
  EXPECT_NE(full.find("models/soccerball.obj"), std::string::npos);
  EXPECT_NE(full.find("models/naobody0.obj"), std::string::npos);
  EXPECT_TRUE(parser::check_sexp(full));
}

TEST(ServerMonitor, UpdatesEverySecondCycleAndGroundTruthEveryCycle) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  Monitor monitor(server.monitor_port());
  ASSERT_FALSE(monitor.next().empty());  // full state on connect
  monitor.client.send("(rc3dGroundTruth on)");
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start());
  for (int k = 1; k <= 60; ++k) {
    ASSERT_FALSE(agent.next().empty());
    agent.reply(k == 1 ? "(init (unum 1)(teamname M))" : "");
  }
  monitor.drain();
  // Sequence after the stream started: GT every cycle, a monitor message every 2nd.
  std::vector<char> kinds;
  for (const auto& m : monitor.received) {
    if (m.rfind("(rc3dGT", 0) == 0) {
      kinds.push_back('g');
    } else if (m.find("(RDS 0 1)") != std::string::npos ||
               m.find("(RSG 0 1)") != std::string::npos) {
      kinds.push_back('m');
    }
  }
  const auto first_gt = std::find(kinds.begin(), kinds.end(), 'g');
  ASSERT_NE(first_gt, kinds.end());
  int gts = 0;
  int between = -1;
  for (auto it = first_gt; it != kinds.end(); ++it) {
    if (*it == 'g') {
      ++gts;
      if (between >= 0) ++between;
    } else {
      if (between >= 0) {
        EXPECT_EQ(between, 2) << "two cycles between monitor messages";
      }
      between = 0;
    }
  }
  EXPECT_GE(gts, 55);
  // Consecutive GT messages are 0.02 s apart.
  std::vector<double> times;
  for (const auto& m : monitor.received)
    if (auto gt = parse_gt(m)) times.push_back(gt->t);
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_NEAR(times[i] - times[i - 1], 0.02, 1e-5);
  // Updates follow the real grammar: ((time ..))(RDS 0 1)(...).
  for (const auto& m : monitor.received) {
    if (m.find("(RDS 0 1)") == std::string::npos) continue;
    EXPECT_EQ(m.rfind("((time ", 0), 0u);
    EXPECT_TRUE(parser::check_sexp(m));
  }
}

/// Runs `agent` for `cycles` percepts answering with syn only; returns the last.
parser::Perception run_cycles(Agent& agent, int cycles, std::string_view first_reply = "") {
  parser::Perception last;
  for (int k = 0; k < cycles; ++k) {
    const auto msg = agent.next();
    if (msg.empty()) return {};
    last = parse(msg);
    agent.reply(k == 0 ? first_reply : "");
  }
  return last;
}

TEST(ServerMonitor, KickOffChangesThePlayModeAndStartsTheClock) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  Monitor monitor(server.monitor_port());
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start());
  auto p = run_cycles(agent, 5, "(init (unum 1)(teamname K))");
  ASSERT_TRUE(p.game_state);
  EXPECT_EQ(p.game_state->play_mode, parser::PlayMode::kBeforeKickOff);
  monitor.client.send("(kickOff Left)");
  std::this_thread::sleep_for(50ms);  // the command is read before the next cycles
  std::optional<int> seen_at;
  for (int k = 0; k < 10 && !seen_at; ++k) {
    p = run_cycles(agent, 1);
    ASSERT_TRUE(p.game_state);
    if (p.game_state->play_mode == parser::PlayMode::kKickOffLeft) seen_at = k;
  }
  ASSERT_TRUE(seen_at) << "KickOff_Left never arrived";
  EXPECT_LE(*seen_at, 3) << "executed on the next monitor cycle";
  const double t0 = p.game_state->game_time_s;
  p = run_cycles(agent, 10);
  EXPECT_NEAR(p.game_state->game_time_s - t0, 0.2, 0.011) << "the game clock runs";
  monitor.client.send("(playMode PlayOn)");
  std::this_thread::sleep_for(50ms);
  p = run_cycles(agent, 4);
  EXPECT_EQ(p.game_state->play_mode, parser::PlayMode::kPlayOn);
}

/// The latest rc3dGT message a monitor has received (draining it first).
std::optional<GtMessage> latest_gt(Monitor& monitor) {
  monitor.drain();
  for (auto it = monitor.received.rbegin(); it != monitor.received.rend(); ++it)
    if (auto gt = parse_gt(*it)) return gt;
  return std::nullopt;
}

TEST(ServerMonitor, KickOffEndsOnTheFirstRealBallTouchNotOnABallTeleport) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  Monitor monitor(server.monitor_port());
  monitor.client.send("(rc3dGroundTruth on)");
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start());
  // Beam beside the centre circle's edge, facing the ball (own frame, rot 0).
  run_cycles(agent, 4, "(init (unum 1)(teamname T))");
  run_cycles(agent, 40, "(beam -0.6 0 0)");
  monitor.client.send("(kickOff Left)");
  double game_time_s = -1;
  auto mode_after = [&](int cycles_max, parser::PlayMode wanted) {
    for (int k = 0; k < cycles_max; ++k) {
      const auto p = run_cycles(agent, 1);
      if (p.game_state && p.game_state->play_mode == wanted) {
        game_time_s = p.game_state->game_time_s;
        return true;
      }
    }
    return false;
  };
  // Conditions with generous limits, never sleeps: the command is read whenever the
  // server thread gets to it and executed on the next monitor cycle.
  ASSERT_TRUE(mode_after(500, parser::PlayMode::kKickOffLeft));
  // A trainer teleport giving the ball speed is no touch (the old velocity-change
  // approximation took it for one): the ball rolls away from the robot.
  monitor.client.send("(ball (pos 0 3 0.042) (vel 0 2 0))");
  bool moved = false;
  for (int k = 0; k < 500 && !moved; ++k) {
    run_cycles(agent, 1);
    const auto gt = latest_gt(monitor);
    moved = gt && gt->ball[1] > 2.9;
  }
  ASSERT_TRUE(moved) << "the ball command was never executed";
  for (int k = 0; k < 20; ++k) {
    const auto p = run_cycles(agent, 1);
    ASSERT_TRUE(p.game_state);
    EXPECT_EQ(p.game_state->play_mode, parser::PlayMode::kKickOffLeft) << "cycle " << k;
  }
  // The ball rolled into the robot's feet (world x -0.6): PlayOn.
  monitor.client.send("(ball (pos 0.3 0 0.042) (vel -3 0 0))");
  EXPECT_TRUE(mode_after(500, parser::PlayMode::kPlayOn)) << "the touch did not end KickOff";
  EXPECT_LT(game_time_s, 14.0) << "PlayOn by the touch, not by the 15 s drop ball";
  const auto gt = latest_gt(monitor);
  ASSERT_TRUE(gt);
  EXPECT_LT(gt->ball[0], 0.3) << "the ball reached the robot";
}

TEST(ServerMonitor, AgentMoveBallPosAndGroundTruthAgreeWithTheWorld) {
  ServerOptions o = sync_options();
  o.ground_truth_in_see = true;
  ServerThread server(o);
  ASSERT_TRUE(server.ok());
  Monitor monitor(server.monitor_port());
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start());
  run_cycles(agent, 6, "(init (unum 1)(teamname G))");
  // Facing +x is rot -90 in the trainer's convention (0 = facing +y).
  monitor.client.send(
      "(playMode PlayOn)(agent (unum 1) (team Left) (move -3 2 0.4 -90))(ball (pos 3 -2 0.042))"
      "(rc3dGroundTruth on)");
  std::this_thread::sleep_for(50ms);
  parser::Perception with_vision;
  for (int k = 0; k < 30; ++k) {
    const auto p = run_cycles(agent, 1);
    if (p.has_vision) with_vision = p;
  }
  monitor.drain();
  std::optional<GtMessage> gt;
  for (auto it = monitor.received.rbegin(); it != monitor.received.rend() && !gt; ++it)
    gt = parse_gt(*it);
  ASSERT_TRUE(gt);
  ASSERT_EQ(gt->agents.size(), 1u);
  const auto& a = gt->agents[0];
  EXPECT_NEAR(a.x, -3.0, 0.05);
  EXPECT_NEAR(a.y, 2.0, 0.05);
  // Forward axis (torso +y) of the GT quaternion points along world +x.
  const Eigen::Quaterniond q(a.qw, a.qx, a.qy, a.qz);
  const Eigen::Vector3d forward = q * Eigen::Vector3d::UnitY();
  EXPECT_GT(forward.x(), 0.95);
  EXPECT_NEAR(gt->ball[0], 3.0, 0.01);
  EXPECT_NEAR(gt->ball[1], -2.0, 0.01);
  EXPECT_NEAR(gt->ball[2], 0.042, 0.01);
  // The agent's own ground truth in See (left team: world frame) agrees.
  ASSERT_TRUE(with_vision.vision.my_pos_m && with_vision.vision.ball_pos_m);
  EXPECT_NEAR(with_vision.vision.my_pos_m->x, a.x, 0.08);
  EXPECT_NEAR(with_vision.vision.my_pos_m->y, a.y, 0.08);
  EXPECT_NEAR(with_vision.vision.ball_pos_m->x, gt->ball[0], 0.02);
  EXPECT_NEAR(with_vision.vision.ball_pos_m->y, gt->ball[1], 0.02);
}

TEST(ServerMonitor, PushMovesTheNamedRobotTheWayOfTheImpulse) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  Monitor monitor(server.monitor_port());
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start());
  run_cycles(agent, 6, "(init (unum 1)(teamname G))");
  monitor.client.send("(agent (unum 1) (team Left) (move -3 2 0.4 -90))(rc3dGroundTruth on)");
  run_cycles(agent, 40);  // settle after the move
  const auto torso_xy = [&]() -> std::optional<Eigen::Vector2d> {
    monitor.drain();
    for (auto it = monitor.received.rbegin(); it != monitor.received.rend(); ++it)
      if (const auto gt = parse_gt(*it); gt && gt->agents.size() == 1)
        return Eigen::Vector2d(gt->agents[0].x, gt->agents[0].y);
    return std::nullopt;
  };
  const auto before = torso_xy();
  ASSERT_TRUE(before);
  // Not our player: logged, nothing moves; then 6 N*s along world -y.
  monitor.client.send("(rc3dPush (team Right) (unum 1) (impulse 0 -6 0))");
  run_cycles(agent, 10);
  const auto unmoved = torso_xy();
  ASSERT_TRUE(unmoved);
  EXPECT_LT((*unmoved - *before).norm(), 0.01) << "a push on a missing player moved ours";
  monitor.client.send("(rc3dPush (team Left) (unum 1) (impulse 0 -6 0))");
  run_cycles(agent, 10);
  const auto after = torso_xy();
  ASSERT_TRUE(after);
  const Eigen::Vector2d d = *after - *unmoved;
  EXPECT_LT(d.y(), -0.05) << "the torso did not move along -y: " << d.transpose();
  EXPECT_LT(std::abs(d.x()), std::abs(d.y()) / 2) << d.transpose();
}

TEST(ServerMonitor, BeamRulesAndTheBeforeKickOffClearing) {
  ServerThread server(sync_options());  // noise off: exact beam targets
  ASSERT_TRUE(server.ok());
  Monitor monitor(server.monitor_port());
  monitor.client.send("(rc3dGroundTruth on)");
  Agent left(server.agent_port());
  Agent right(server.agent_port());
  ASSERT_TRUE(left.start());
  ASSERT_TRUE(right.start());
  std::string last_left;
  auto step = [&](std::string_view l, std::string_view r) {
    last_left = left.next();
    ASSERT_FALSE(last_left.empty());
    left.reply(l);
    ASSERT_FALSE(right.next().empty());
    right.reply(r);
  };
  step("(init (unum 1)(teamname L))", "(init (unum 1)(teamname R))");
  for (int k = 0; k < 3; ++k) step("", "");
  // Left beams into its own half; right beams to own-frame (-0.1, 3): world (0.1, -3),
  // its arms' centres (forward in the zero pose) reach over the centre line: moved to
  // own x = -2.5, i.e. world x = 2.5, at the start of the next cycle.
  step("(beam -4 1 0)", "(beam -0.1 3 0)");
  for (int k = 0; k < 6; ++k) step("", "");
  monitor.drain();
  std::optional<GtMessage> gt;
  for (auto it = monitor.received.rbegin(); it != monitor.received.rend() && !gt; ++it)
    gt = parse_gt(*it);
  ASSERT_TRUE(gt);
  ASSERT_EQ(gt->agents.size(), 2u);
  EXPECT_NEAR(gt->agents[0].x, -4.0, 0.05);
  EXPECT_NEAR(gt->agents[0].y, 1.0, 0.05);
  EXPECT_NEAR(gt->agents[1].x, 2.5, 0.05);
  EXPECT_NEAR(gt->agents[1].y, -3.0, 0.05);
  // The right robot faces -x (rot 0 = towards the opponent goal).
  const Eigen::Quaterniond q(gt->agents[1].qw, gt->agents[1].qx, gt->agents[1].qy,
                             gt->agents[1].qz);
  EXPECT_LT((q * Eigen::Vector3d::UnitY()).x(), -0.95);
  // After kick-off beam is ignored (logged).
  monitor.client.send("(kickOff Left)");
  // Wait for the mode in the percepts (generous limit), not for a fixed time.
  bool kick_off = false;
  for (int k = 0; k < 500 && !kick_off; ++k) {
    step("", "");
    const auto p = parse(last_left);
    kick_off = p.game_state && p.game_state->play_mode == parser::PlayMode::kKickOffLeft;
  }
  ASSERT_TRUE(kick_off);
  step("(beam -8 0 0)", "");
  EXPECT_TRUE(server.find_log({"beam ignored", "KickOff_Left"}));
}

TEST(ServerMonitor, KillRemovesTheRobotAndRepeatsTheLastPercept) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  Monitor monitor(server.monitor_port());
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start());
  run_cycles(agent, 5, "(init (unum 1)(teamname X))");
  EXPECT_EQ(server.stats().robots, 1u);
  monitor.client.send("(kill (unum 1) (team Left))");
  // Percepts of a living robot always differ (time); wait (generous limit) for the
  // first repetition, whenever the server gets to the command.
  std::vector<std::string> tail;
  for (int k = 0; k < 500; ++k) {
    const auto m = agent.next();
    ASSERT_FALSE(m.empty());
    tail.push_back(m);
    agent.reply("");
    if (tail.size() >= 2 && tail[tail.size() - 1] == tail[tail.size() - 2]) break;
  }
  ASSERT_GE(tail.size(), 2u);
  ASSERT_EQ(tail[tail.size() - 1], tail[tail.size() - 2]) << "no percept was ever repeated";
  for (int k = 0; k < 3; ++k) {
    const auto m = agent.next();
    EXPECT_EQ(m, tail.back()) << "the last percept is repeated verbatim";
    agent.reply("");
  }
  EXPECT_EQ(server.stats().robots, 0u);
}

TEST(ServerMonitor, KillsimStopsTheServer) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  Monitor monitor(server.monitor_port());
  ASSERT_FALSE(monitor.next().empty());
  monitor.client.send("(killSim)(killsim)");  // only the lower-case one is known
  EXPECT_TRUE(server.wait_finished(3s));
  EXPECT_TRUE(server.find_log({"unknown trainer command", "killSim"}, 100ms));
}

// ---------------------------------------------------------------- robustness

/// A well-behaved agent in real-time mode on its own thread, counting percepts.
class BackgroundAgent {
 public:
  explicit BackgroundAgent(std::uint16_t port, std::string team)
      : thread_([this, port, team] { run(port, team); }) {}
  ~BackgroundAgent() { stop(); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  /// Waits until the agent has an identity and some percepts.
  bool wait_ready(std::chrono::milliseconds timeout = 20s) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (ready_) return true;
      std::this_thread::sleep_for(5ms);
    }
    return false;
  }
  std::vector<double> times() {
    std::lock_guard lock(mutex_);
    return times_;
  }
  /// Waits until the agent has received at least `n` percepts in all.
  bool wait_percepts(std::size_t n, std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (times().size() >= n) return true;
      std::this_thread::sleep_for(5ms);
    }
    return times().size() >= n;
  }

 private:
  void run(std::uint16_t port, const std::string& team) {
    Client client(port);
    if (!client.connected()) return;
    client.send(std::string(kSceneNao) + "(syn)");
    int k = 0;
    while (!stop_) {
      const auto m = client.receive(200ms);
      if (!m) continue;
      const auto p = parse(*m);
      {
        std::lock_guard lock(mutex_);
        times_.push_back(p.time_s.value_or(-1));
      }
      client.send(++k == 1 ? "(init (unum 0)(teamname " + team + "))(syn)" : "(he1 0)(syn)");
      if (k > 5) ready_ = true;
    }
  }
  std::atomic<bool> stop_{false};
  std::atomic<bool> ready_{false};
  std::mutex mutex_;
  std::vector<double> times_;
  std::thread thread_;
};

class ServerRobustness : public ::testing::Test {
 protected:
  void SetUp() override {
    ServerOptions o;  // real-time mode: the server never waits for anybody
    o.noise = false;
    server_ = std::make_unique<ServerThread>(o);
    ASSERT_TRUE(server_->ok()) << server_->error();
    good_ = std::make_unique<BackgroundAgent>(server_->agent_port(), "Good");
    ASSERT_TRUE(good_->wait_ready());
    before_ = good_->times().size();
  }
  /// The good agent got a percept for every cycle, with no gap, while the test ran.
  void TearDown() override {
    if (!good_) return;
    // A condition, not a sleep: on a loaded machine 200 ms may hold only a few
    // cycles. A server that stopped serving the good agent still fails here.
    const bool receiving = good_->wait_percepts(before_ + 10, 20s);
    good_->stop();
    const auto times = good_->times();
    ASSERT_TRUE(receiving) << "the good agent stopped receiving (" << times.size() - before_
                           << " percepts during the test)";
    for (std::size_t i = 1; i < times.size(); ++i)
      ASSERT_NEAR(times[i] - times[i - 1], 0.02, 1e-6) << "gap before percept " << i;
  }
  ServerThread& server() { return *server_; }

  std::unique_ptr<ServerThread> server_;
  std::unique_ptr<BackgroundAgent> good_;
  std::size_t before_ = 0;
};

TEST_F(ServerRobustness, UnframedGarbageIsLoggedAndClosed) {
  Client bad(server().agent_port());
  ASSERT_TRUE(bad.send_raw("(scene rsg/agent/nao/nao.rsg)"));  // no length prefix
  EXPECT_TRUE(bad.wait_closed(10s));
  EXPECT_TRUE(server().find_log({"bad frame", "connection closed"}));
}

TEST_F(ServerRobustness, FramedGarbageIsLoggedAndTheConnectionKept) {
  Client bad(server().agent_port());
  ASSERT_TRUE(bad.send("hello world \x01"));
  ASSERT_TRUE(bad.send(std::string(kSceneNao)));
  EXPECT_TRUE(server().find_log({"command dropped"}));
  EXPECT_TRUE(bad.receive(10s).has_value()) << "the scene after the garbage still works";
}

TEST_F(ServerRobustness, FrameLengthFFFFFFFFIsLoggedAndClosed) {
  Client bad(server().agent_port());
  ASSERT_TRUE(bad.send(std::string(kSceneNao)));
  ASSERT_TRUE(bad.receive(10s).has_value());
  ASSERT_TRUE(bad.send_raw(std::string("\xFF\xFF\xFF\xFF", 4) + "(he1 1)"));
  EXPECT_TRUE(bad.wait_closed(10s));
  EXPECT_TRUE(server().find_log({"bad frame", "connection closed"}));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(server().stats().robots, 1u) << "its robot is removed";
}

TEST_F(ServerRobustness, FrameOverTheMaximumIsLoggedAndClosed) {
  Client bad(server().agent_port());
  const std::string big(70 * 1024, ' ');
  ASSERT_TRUE(bad.send(big));
  EXPECT_TRUE(bad.wait_closed(10s));
  EXPECT_TRUE(server().find_log({"bad frame"}));
}

TEST_F(ServerRobustness, FrameCutOffThenDisconnect) {
  Client bad(server().agent_port());
  ASSERT_TRUE(bad.send(std::string(kSceneNao)));
  ASSERT_TRUE(bad.receive(10s).has_value());
  const std::string frame = parser::encode_frame("(he1 1.0)(he2 1.0)");
  ASSERT_TRUE(bad.send_raw(frame.substr(0, 9)));
  std::this_thread::sleep_for(60ms);
  EXPECT_EQ(server().stats().robots, 2u);
  // FIN right after the cut frame (a plain close could become a RST because of
  // unread percepts, and a RST may drop the bytes before the server reads them).
  bad.shutdown_send();
  const auto line =
      server().find_log({"disconnected", "9 bytes of an incomplete message discarded"});
  EXPECT_TRUE(line);
  if (!line) {
    for (const auto& l : server().logs()) ADD_FAILURE() << l;
  }
  bad.close();
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(server().stats().robots, 1u);
}

TEST_F(ServerRobustness, UnknownEffectorIsLoggedAndTheRestExecuted) {
  Agent bad(server().agent_port());
  ASSERT_TRUE(bad.client.send(std::string(kSceneNao)));
  ASSERT_FALSE(bad.next().empty());
  bad.client.send("(frobnicate 1 2)(he1 2.0)(lle9 1)");
  std::optional<double> hj1;
  for (int k = 0; k < 10; ++k) {
    const auto m = bad.next(10s);
    ASSERT_FALSE(m.empty());
    hj1 = parse(m).joint(JointId::kHeadYaw);
  }
  EXPECT_TRUE(server().find_log({"No effector registered for predicate frobnicate"}));
  ASSERT_TRUE(hj1);
  EXPECT_GT(rad2deg(*hj1), 5.0) << "he1 after the unknown effector was executed";
}

TEST_F(ServerRobustness, SceneTwiceIsLoggedAndIgnored) {
  Agent bad(server().agent_port());
  ASSERT_TRUE(bad.client.send(std::string(kSceneNao)));
  ASSERT_FALSE(bad.next().empty());
  bad.client.send("(scene rsg/agent/nao/nao_hetero.rsg 4)");
  std::string last;
  for (int k = 0; k < 5; ++k) last = bad.next(10s);
  EXPECT_TRUE(server().find_log({"second scene ignored"}));
  EXPECT_EQ(parse(last).joint_count(), 22) << "still the first body";
  EXPECT_EQ(server().stats().robots, 2u);
}

TEST_F(ServerRobustness, InitBeforeSceneAndBadRobotType) {
  Client bad(server().agent_port());
  ASSERT_TRUE(bad.send("(init (unum 3)(teamname Early))"));
  EXPECT_TRUE(server().find_log({"No effector registered for predicate init"}));
  ASSERT_TRUE(bad.send("(scene rsg/agent/nao/nao_hetero.rsg 7)"));
  EXPECT_TRUE(server().find_log({"scene rejected"}));
  EXPECT_FALSE(bad.receive(200ms).has_value()) << "no body, nothing sent";
  EXPECT_EQ(server().stats().robots, 1u);
}

TEST_F(ServerRobustness, InitInTheSceneMessageIsRejectedAsUpstream) {
  // Upstream has no init effector before the body exists (built after that cycle).
  Agent early(server().agent_port());
  ASSERT_TRUE(early.client.send(std::string(kSceneNao) + "(init (unum 4)(teamname Good))"));
  for (int k = 0; k < 4; ++k) {
    const auto m = early.next(10s);
    ASSERT_FALSE(m.empty());
    EXPECT_EQ(m.find("(unum"), std::string::npos);
  }
  EXPECT_TRUE(server().find_log({"No effector registered for predicate init"}));
  early.client.send("(init (unum 4)(teamname Good))");  // after the first percept: fine
  bool identified = false;
  for (int k = 0; k < 5 && !identified; ++k)
    identified = early.next(10s).find("(unum 4)") != std::string::npos;
  EXPECT_TRUE(identified);
}

TEST_F(ServerRobustness, AbruptDisconnectRemovesTheRobot) {
  Client bad(server().agent_port());
  ASSERT_TRUE(bad.send(std::string(kSceneNao)));
  ASSERT_TRUE(bad.receive(10s).has_value());
  ASSERT_TRUE(bad.send("(init (unum 0)(teamname Good))"));
  std::this_thread::sleep_for(60ms);
  EXPECT_EQ(server().stats().robots, 2u);
  bad.reset();
  EXPECT_TRUE(server().find_log({"robot removed"}));
  std::this_thread::sleep_for(60ms);
  EXPECT_EQ(server().stats().robots, 1u);
}

TEST(ServerLifecycle, FiftyConnectDisconnectRoundsLeakNothing) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  for (int round = 0; round < 50; ++round) {
    Agent agent(server.agent_port());
    ASSERT_TRUE(agent.start());
    ASSERT_FALSE(agent.next().empty()) << "round " << round;
    agent.reply("(init (unum 0)(teamname Churn))");
    ASSERT_FALSE(agent.next().empty()) << "round " << round;
    if (round % 2 == 0) {
      agent.client.reset();
    } else {
      agent.client.close();
    }
  }
  for (int i = 0; i < 2000 && server.stats().agents_open > 0; ++i)
    std::this_thread::sleep_for(10ms);
  const auto stats = server.stats();
  EXPECT_EQ(stats.agents_connected, 50u);
  EXPECT_EQ(stats.agents_closed, 50u);
  EXPECT_EQ(stats.agents_open, 0u);
  EXPECT_EQ(stats.robots, 0u);
}

TEST(ServerLifecycle, SilentAgentInSyncModeIsLoggedAndTimedOut) {
  ServerOptions o = sync_options();
  o.sync_timeout_s = 1.5;
  ServerThread server(o);
  ASSERT_TRUE(server.ok());
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start());
  for (int k = 0; k < 8; ++k) {
    ASSERT_FALSE(agent.next().empty());
    agent.reply("");
  }
  // Go silent: the server waits, logs each second, then closes after 1.5 s.
  EXPECT_TRUE(server.find_log({"waiting for (syn)"}, 20s));
  EXPECT_TRUE(agent.client.wait_closed(20s));
  EXPECT_TRUE(server.find_log({"--sync-timeout", "connection closed"}));
}

// ---------------------------------------------------------------- replay

TEST(ServerReplay, UnmodifiedStandingReplayStands) {
  std::ifstream sent(std::string(RC3D_SHARED_DATA_DIR) + "/standing.sent.txt");
  ASSERT_TRUE(sent) << "missing fixture standing.sent.txt";
  std::vector<std::string> lines;
  for (std::string line; std::getline(sent, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 300u);
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  Client client(server.agent_port());
  ASSERT_TRUE(client.send(std::string(kSceneNao) + "(syn)"));
  parser::Perception last;
  for (const auto& line : lines) {
    const auto m = client.receive();
    ASSERT_TRUE(m);
    last = parse(*m);
    ASSERT_TRUE(client.send(line));  // the agent's reply, byte for byte
  }
  const auto& lf = last.frp(parser::FootSensor::kLeftFoot);
  const auto& rf = last.frp(parser::FootSensor::kRightFoot);
  ASSERT_TRUE(lf && rf) << "both feet on the ground";
  EXPECT_NEAR(lf->force_n.z, 22.6, 0.05 * 22.6);
  EXPECT_NEAR(rf->force_n.z, 22.6, 0.05 * 22.6);
  ASSERT_TRUE(last.acc_mps2);
  EXPECT_NEAR(last.acc_mps2->z, 9.81, 0.1);
}

}  // namespace
}  // namespace rc3d::sim::server::test
