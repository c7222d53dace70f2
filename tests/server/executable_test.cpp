// The simserver-lite executable: the ports line on stdout with port 0, --duration,
// SIGTERM, --help, bad flags, and the --log CSV.
#include <gtest/gtest.h>

#include "server_harness.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

namespace rc3d::sim::server::test {
namespace {

using namespace std::chrono_literals;

/// A child process running simserver-lite with its stdout on a pipe.
class Process {
 public:
  explicit Process(std::vector<std::string> args) {
    int out[2];
    if (::pipe(out) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], STDOUT_FILENO);
      ::close(out[0]);
      ::close(out[1]);
      std::vector<char*> argv;
      static std::string exe = SIMSERVER_LITE_EXE;
      argv.push_back(exe.data());
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(exe.c_str(), argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    stdout_ = ::fdopen(out[0], "r");
  }
  ~Process() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      wait(2s);
    }
    if (stdout_) std::fclose(stdout_);
  }
  /// One line of stdout (blocking).
  std::string line() {
    char buffer[4096];
    if (!stdout_ || !std::fgets(buffer, sizeof buffer, stdout_)) return {};
    return buffer;
  }
  std::string rest() {
    std::string all;
    for (std::string l = line(); !l.empty(); l = line()) all += l;
    return all;
  }
  void signal(int sig) { ::kill(pid_, sig); }
  /// Exit code, or nullopt if still running after `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(5ms);
    }
    return std::nullopt;
  }

 private:
  pid_t pid_ = -1;
  FILE* stdout_ = nullptr;
  bool exited_ = false;
};

std::optional<std::pair<int, int>> ports_of(const std::string& line) {
  std::smatch m;
  if (!std::regex_search(line, m,
                         std::regex(R"(^simserver-lite: agent port (\d+) monitor port (\d+)\n?$)")))
    return std::nullopt;
  return std::make_pair(std::stoi(m[1]), std::stoi(m[2]));
}

TEST(Executable, PrintsEphemeralPortsRunsForDurationAndWritesTheLog) {
  const std::string log_path = ::testing::TempDir() + "simserver-lite-gt.csv";
  Process server({"--agent-port", "0", "--monitor-port", "0", "--sync", "--noise", "off",
                  "--duration", "1", "--log", log_path});
  const auto ports = ports_of(server.line());
  ASSERT_TRUE(ports);
  EXPECT_GT(ports->first, 0);
  EXPECT_NE(ports->first, ports->second);
  Client agent(static_cast<std::uint16_t>(ports->first));
  ASSERT_TRUE(agent.connected());
  agent.send("(scene rsg/agent/nao/nao.rsg)(syn)");
  int percepts = 0;
  double last_time = 0;
  while (auto m = agent.receive(3s)) {
    ++percepts;
    last_time = parse(*m).time_s.value_or(-1);
    agent.send(percepts == 1 ? "(init (unum 5)(teamname Exe))(syn)" : "(syn)");
  }
  const auto code = server.wait(3s);
  ASSERT_TRUE(code) << "the server did not stop after --duration";
  EXPECT_EQ(*code, 0);
  EXPECT_NEAR(last_time, 1.0, 0.021);
  EXPECT_GE(percepts, 45);
  std::ifstream csv(log_path);
  ASSERT_TRUE(csv);
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("cycle,time_s,game_time_s,play_mode,team,unum,torso_x", 0), 0u);
  int rows = 0;
  std::string row;
  std::string last_row;
  while (std::getline(csv, row)) {
    ++rows;
    last_row = row;
  }
  EXPECT_GE(rows, 45);
  EXPECT_NE(last_row.find(",left,5,"), std::string::npos) << last_row;
}

TEST(Executable, StopsCleanlyOnSigterm) {
  Process server({"--agent-port", "0", "--monitor-port", "0"});
  const auto ports = ports_of(server.line());
  ASSERT_TRUE(ports);
  Client agent(static_cast<std::uint16_t>(ports->first));
  agent.send("(scene rsg/agent/nao/nao.rsg)");
  ASSERT_TRUE(agent.receive(2s));  // real-time mode: percepts without syn
  ASSERT_TRUE(agent.receive(2s));
  server.signal(SIGTERM);
  const auto code = server.wait(3s);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 0);
  EXPECT_TRUE(agent.wait_closed(1s));
}

TEST(Executable, HelpAndBadFlags) {
  {
    Process help({"--help"});
    const std::string text = help.rest();
    EXPECT_NE(text.find("--agent-port"), std::string::npos);
    EXPECT_NE(text.find("--ground-truth-in-see"), std::string::npos);
    EXPECT_EQ(help.wait(2s), 0);
  }
  {
    Process bad({"--agent-port", "99999"});
    EXPECT_EQ(bad.rest(), "");
    EXPECT_EQ(bad.wait(2s), 2);
  }
}

TEST(Executable, BusyPortIsAnError) {
  Process first({"--agent-port", "0", "--monitor-port", "0"});
  const auto ports = ports_of(first.line());
  ASSERT_TRUE(ports);
  Process second({"--agent-port", std::to_string(ports->first), "--monitor-port", "0"});
  EXPECT_EQ(second.wait(2s), 1);
  first.signal(SIGINT);
  EXPECT_EQ(first.wait(2s), 0);
}

}  // namespace
}  // namespace rc3d::sim::server::test
