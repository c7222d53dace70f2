// simserver-lite's monitor port through real sockets: the full state, updates and
// rc3dGT, and the trainer commands (kick-off, play mode, ball, agent, push, beam
// rules, kill, killsim).
#include <gtest/gtest.h>

#include "capture_text.hpp"
#include "protocol_test_support.hpp"

#include "rc3d/parser/sexp.hpp"

#include <Eigen/Geometry>

#include <algorithm>

namespace rc3d::sim::server::test {
namespace {

using nao::JointId;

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
  ASSERT_TRUE(send_trainer(server, monitor, "(rc3dGroundTruth on)"));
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

TEST(ServerMonitor, KickOffChangesThePlayModeAndStartsTheClock) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  Monitor monitor(server.monitor_port());
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start());
  auto p = run_cycles(agent, 4, "(init (unum 1)(teamname K))");
  // Percept 5; the kick-off is read before the reply to it, so it runs in the first
  // monitor cycle that reply starts: one of the next two.
  p = parse(agent.next());
  ASSERT_TRUE(p.game_state);
  EXPECT_EQ(p.game_state->play_mode, parser::PlayMode::kBeforeKickOff);
  ASSERT_TRUE(send_trainer(server, monitor, "(kickOff Left)"));
  agent.reply("");
  std::optional<int> seen_at;
  for (int k = 0; k < 10 && !seen_at; ++k) {
    p = run_cycles(agent, 1);
    ASSERT_TRUE(p.game_state);
    if (p.game_state->play_mode == parser::PlayMode::kKickOffLeft) seen_at = k;
  }
  ASSERT_TRUE(seen_at) << "KickOff_Left never arrived";
  // k = 0 is the percept made before the reply's cycle ran.
  EXPECT_GE(*seen_at, 1) << "shown before the cycle that executes it";
  EXPECT_LE(*seen_at, 2) << "executed on the next monitor cycle";
  const double t0 = p.game_state->game_time_s;
  p = run_cycles(agent, 10);
  EXPECT_NEAR(p.game_state->game_time_s - t0, 0.2, 0.011) << "the game clock runs";
  ASSERT_TRUE(send_trainer(server, monitor, "(playMode PlayOn)"));
  p = run_cycles(agent, 4);
  EXPECT_EQ(p.game_state->play_mode, parser::PlayMode::kPlayOn);
}

TEST(ServerMonitor, KickOffEndsOnTheFirstRealBallTouchNotOnABallTeleport) {
  ServerThread server(sync_options());
  ASSERT_TRUE(server.ok());
  Monitor monitor(server.monitor_port());
  ASSERT_TRUE(send_trainer(server, monitor, "(rc3dGroundTruth on)"));
  Agent agent(server.agent_port());
  ASSERT_TRUE(agent.start());
  // Beam beside the centre circle's edge, facing the ball (own frame, rot 0).
  run_cycles(agent, 4, "(init (unum 1)(teamname T))");
  run_cycles(agent, 40, "(beam -0.6 0 0)");
  ASSERT_TRUE(send_trainer(server, monitor, "(kickOff Left)"));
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
  ASSERT_TRUE(send_trainer(server, monitor, "(ball (pos 0 3 0.042) (vel 0 2 0))"));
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
  ASSERT_TRUE(send_trainer(server, monitor, "(ball (pos 0.3 0 0.042) (vel -3 0 0))"));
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
  ASSERT_TRUE(send_trainer(
      server, monitor,
      "(playMode PlayOn)(agent (unum 1) (team Left) (move -3 2 0.4 -90))(ball (pos 3 -2 0.042))"
      "(rc3dGroundTruth on)"));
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
  ASSERT_TRUE(send_trainer(server, monitor,
                           "(agent (unum 1) (team Left) (move -3 2 0.4 -90))(rc3dGroundTruth on)"));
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
  ASSERT_TRUE(send_trainer(server, monitor, "(rc3dPush (team Right) (unum 1) (impulse 0 -6 0))"));
  run_cycles(agent, 10);
  const auto unmoved = torso_xy();
  ASSERT_TRUE(unmoved);
  EXPECT_LT((*unmoved - *before).norm(), 0.01) << "a push on a missing player moved ours";
  ASSERT_TRUE(server.find_log({"rc3dPush: no such player"}));
  ASSERT_TRUE(send_trainer(server, monitor, "(rc3dPush (team Left) (unum 1) (impulse 0 -6 0))"));
  run_cycles(agent, 10);
  const auto after = torso_xy();
  ASSERT_TRUE(after);
  const Eigen::Vector2d d = *after - *unmoved;
  EXPECT_LT(d.y(), -0.05) << "the torso did not move along -y: " << d.transpose();
  EXPECT_LT(std::abs(d.x()), std::abs(d.y()) / 2) << d.transpose();
}

TEST(ServerMonitor, BeamRulesAndTheBeforeKickOffClearing) {
  ServerThread server(sync_options_for(2));  // noise off: exact beam targets
  ASSERT_TRUE(server.ok());
  Monitor monitor(server.monitor_port());
  ASSERT_TRUE(send_trainer(server, monitor, "(rc3dGroundTruth on)"));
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
  ASSERT_TRUE(send_trainer(server, monitor, "(kickOff Left)"));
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
  ASSERT_TRUE(send_trainer(server, monitor, "(kill (unum 1) (team Left))"));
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
  EXPECT_TRUE(server.wait_finished(20s));
  EXPECT_TRUE(server.find_log({"unknown trainer command", "killSim"}, 100ms));
}

}  // namespace
}  // namespace rc3d::sim::server::test
