// simserver-lite against bad clients, in real-time mode beside a well-behaved agent
// that must keep getting a percept every cycle: garbage, bad frames, unknown
// effectors, a second scene, init before scene, abrupt disconnects.
#include <gtest/gtest.h>

#include "protocol_test_support.hpp"

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

namespace rc3d::sim::server::test {
namespace {

using nao::JointId;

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
  EXPECT_TRUE(server().wait_until([](const ServerStats& s) { return s.robots == 1; }))
      << "its robot is removed";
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
  EXPECT_EQ(server().stats().robots, 2u) << "a percept came, so its robot exists";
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
  EXPECT_TRUE(server().wait_until([](const ServerStats& s) { return s.robots == 1; }));
}

TEST_F(ServerRobustness, UnknownEffectorIsLoggedAndTheRestExecuted) {
  Agent bad(server().agent_port());
  ASSERT_TRUE(bad.client.send(std::string(kSceneNao)));
  ASSERT_FALSE(bad.next().empty());
  bad.client.send("(frobnicate 1 2)(he1 2.0)(lle9 1)");
  // Real time: the command lands in whichever cycle follows its arrival, so wait (up
  // to 10 s of percepts) for the head to have turned, not for a number of cycles.
  std::optional<double> hj1;
  for (int k = 0; k < 500 && !(hj1 && rad2deg(*hj1) > 5.0); ++k) {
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
  // Cycles went on after the rejection (the good agent got 10 more percepts): a body
  // would have sent its first percept by then.
  EXPECT_TRUE(good_->wait_percepts(good_->times().size() + 10, 20s));
  EXPECT_FALSE(bad.receive(100ms).has_value()) << "no body, nothing sent";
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
  // Real time: wait (up to 10 s of percepts) for the identity, not a number of cycles.
  bool identified = false;
  for (int k = 0; k < 500 && !identified; ++k) {
    const auto m = early.next(10s);
    ASSERT_FALSE(m.empty());
    identified = m.find("(unum 4)") != std::string::npos;
  }
  EXPECT_TRUE(identified);
}

TEST_F(ServerRobustness, AbruptDisconnectRemovesTheRobot) {
  Client bad(server().agent_port());
  ASSERT_TRUE(bad.send(std::string(kSceneNao)));
  ASSERT_TRUE(bad.receive(10s).has_value());
  ASSERT_TRUE(bad.send("(init (unum 0)(teamname Good))"));
  EXPECT_EQ(server().stats().robots, 2u) << "a percept came, so its robot exists";
  bad.reset();
  EXPECT_TRUE(server().find_log({"robot removed"}));
  EXPECT_TRUE(server().wait_until([](const ServerStats& s) { return s.robots == 1; }));
}

}  // namespace
}  // namespace rc3d::sim::server::test
