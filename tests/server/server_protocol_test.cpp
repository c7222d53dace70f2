// simserver-lite's server through real sockets on 127.0.0.1 (ephemeral ports):
// connection sequence, cycle latency, sync-mode determinism and start, say/hear,
// the connection lifecycle, and an unmodified replay of a real agent's commands.
// The monitor port is in server_monitor_test.cpp, bad clients in
// server_robustness_test.cpp.
#include <gtest/gtest.h>

#include "protocol_test_support.hpp"

#include <fstream>
#include <memory>
#include <thread>

namespace rc3d::sim::server::test {
namespace {

using nao::JointId;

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
  ServerOptions o = sync_options_for(2);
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
  ServerThread server(sync_options_for(2));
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
  EXPECT_TRUE(server.find_log({"init refused", "is taken"}));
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
  // The first cycle waits for all three scenes: Red 1's body is built in cycle 1 and
  // the others' in cycle 2 whatever the timing of the connections, so every agent's
  // k-th reply lands in the same cycle on every run.
  ServerThread server(sync_options_for(3));
  ASSERT_TRUE(server.ok());
  std::vector<std::unique_ptr<Agent>> agents;
  const char* inits[] = {"(init (unum 1)(teamname Red))", "(init (unum 2)(teamname Red))",
                         "(init (unum 1)(teamname Blue))"};
  // In sync mode every connected agent must answer.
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

// ---------------------------------------------------------------- sync start

/// The simulated time of a lone agent's first percept.
std::optional<double> lone_agent_first_percept_s() {
  ServerThread server(sync_options());
  if (!server.ok()) return std::nullopt;
  Agent agent(server.agent_port());
  if (!agent.start()) return std::nullopt;
  return parse(agent.next()).time_s;
}

TEST(ServerSyncStart, FirstCycleWaitsUntilEveryAgentHasSpoken) {
  const auto lone_s = lone_agent_first_percept_s();
  ASSERT_TRUE(lone_s);
  ServerThread server(sync_options_for(2));
  ASSERT_TRUE(server.ok());
  Agent a(server.agent_port());
  ASSERT_TRUE(a.start());
  // A server that started with `a` alone would send its first percept within three
  // cycles, i.e. well within this wait.
  EXPECT_FALSE(a.client.receive(300ms).has_value()) << "a cycle ran before the second agent spoke";
  EXPECT_EQ(server.stats().cycles, 0u);
  Agent b(server.agent_port());
  ASSERT_TRUE(b.start());
  const auto pa = parse(a.next());
  a.reply("");
  const auto pb = parse(b.next());
  ASSERT_TRUE(pa.time_s && pb.time_s);
  EXPECT_DOUBLE_EQ(*pa.time_s, *lone_s) << "the first agent starts as if it were alone";
  EXPECT_NEAR(*pb.time_s - *pa.time_s, 0.02, 1e-9) << "the second agent's scene runs in cycle 2";
}

TEST(ServerSyncStart, AgentsStartedTogetherGetTheSameStreamsOnEveryRun) {
  // Two runs of three agents whose connections and scenes land at different moments
  // against the server's thread: the same percepts, byte for byte.
  const auto run = [](int stagger) {
    ServerThread server(sync_options_for(3));
    std::vector<std::unique_ptr<Agent>> agents;
    std::vector<std::vector<std::string>> streams(3);
    for (int i = 0; i < 3; ++i) {
      agents.push_back(std::make_unique<Agent>(server.agent_port()));
      if (stagger > 0) std::this_thread::sleep_for(std::chrono::milliseconds(stagger * i));
      if (!agents.back()->start()) return streams;
    }
    for (int k = 0; k < 12; ++k) {
      for (int i = 0; i < 3; ++i) {
        const auto m = agents[i]->next();
        if (m.empty()) return streams;
        streams[i].push_back(m);
        const std::string init =
            "(init (unum " + std::to_string(i + 1) + ")(teamname S" + std::to_string(i % 2) + "))";
        agents[i]->reply(k == 0 ? init : k == 3 ? "(he1 1.0)(say hi)" : "");
      }
    }
    return streams;
  };
  const auto together = run(0);
  const auto staggered = run(40);
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(together[i].size(), 12u) << "agent " << i;
    ASSERT_EQ(staggered[i].size(), 12u) << "agent " << i;
    for (std::size_t k = 0; k < 12; ++k)
      EXPECT_EQ(together[i][k], staggered[i][k]) << "agent " << i << ", percept " << k + 1;
  }
}

// ---------------------------------------------------------------- lifecycle

TEST(ServerLifecycle, SilentConnectionDoesNotStopTheSyncSimulation) {
  ServerOptions o = sync_options();
  o.sync_grace_wait_s = 0.1;  // the default: a silent connection is waited for this long
  ServerThread server(o);
  ASSERT_TRUE(server.ok());
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start());
  ASSERT_TRUE(run_cycles(agent, 10, "(init (unum 1)(teamname P))").time_s);
  Client probe(server.agent_port());  // connects, never sends
  ASSERT_TRUE(probe.connected());
  ASSERT_TRUE(server.wait_until([](const ServerStats& s) { return s.agents_connected == 2; }));
  for (int k = 0; k < 20; ++k) {
    ASSERT_FALSE(agent.next().empty()) << "the simulation stopped for a silent connection, percept "
                                       << k;
    agent.reply("");
  }
  EXPECT_EQ(server.stats().agents_open, 2u);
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
