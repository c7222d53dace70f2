// The simserver-lite executable: the ports line on stdout with port 0, --duration,
// SIGTERM, --help, bad flags, the --log CSV and the --record game log.
#include <gtest/gtest.h>

#include "../temp_dir.hpp"
#include "process_harness.hpp"
#include "server_harness.hpp"

#include <fstream>
#include <sstream>
#include <vector>

namespace rc3d::sim::server::test {
namespace {

using namespace std::chrono_literals;

TEST(Executable, PrintsEphemeralPortsRunsForDurationAndWritesTheLog) {
  const rc3d::test::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string log_path = (dir.path() / "simserver-lite-gt.csv").string();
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
  while (auto m = agent.receive(10s)) {
    ++percepts;
    last_time = parse(*m).time_s.value_or(-1);
    agent.send(percepts == 1 ? "(init (unum 5)(teamname Exe))(syn)" : "(syn)");
  }
  const auto code = server.wait(10s);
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

TEST(Executable, RecordsTheGameLogALineEvery10Cycles) {
  const rc3d::test::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string record = (dir.path() / "sparkmonitor.log").string();
  Process server({"--agent-port", "0", "--monitor-port", "0", "--sync", "--noise", "off",
                  "--duration", "1", "--record", record});
  const auto ports = ports_of(server.line());
  ASSERT_TRUE(ports);
  Client agent(static_cast<std::uint16_t>(ports->first));
  ASSERT_TRUE(agent.connected());
  agent.send("(scene rsg/agent/nao/nao.rsg)(syn)");
  int percepts = 0;
  while (agent.receive(10s)) agent.send(++percepts == 1 ? "(init (unum 5)(teamname Rec))(syn)"
                                                        : "(syn)");
  ASSERT_EQ(server.wait(10s), 0);
  std::ifstream in(record);
  ASSERT_TRUE(in) << "no --record file";
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // 1 s = 50 cycles: lines at cycles 10, 20, 30, 40, 50.
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("((FieldLength 30)", 0), 0u);
  EXPECT_NE(lines[0].find("(RSG 0 1)"), std::string::npos);
  EXPECT_NE(lines[0].find("(team_left Rec)"), std::string::npos);
  EXPECT_NE(lines[0].find("matNum5"), std::string::npos);
  for (std::size_t i = 1; i < lines.size(); ++i)
    EXPECT_NE(lines[i].find("(RDS 0 1)"), std::string::npos) << "line " << i + 1;

  Process unwritable({"--agent-port", "0", "--monitor-port", "0", "--record",
                      (dir.path() / "no-such-dir" / "x.log").string()});
  EXPECT_EQ(unwritable.wait(10s), 1);
}

TEST(Executable, StopsCleanlyOnSigterm) {
  Process server({"--agent-port", "0", "--monitor-port", "0"});
  const auto ports = ports_of(server.line());
  ASSERT_TRUE(ports);
  Client agent(static_cast<std::uint16_t>(ports->first));
  agent.send("(scene rsg/agent/nao/nao.rsg)");
  ASSERT_TRUE(agent.receive(10s));  // real-time mode: percepts without syn
  ASSERT_TRUE(agent.receive(10s));
  server.signal(SIGTERM);
  const auto code = server.wait(10s);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 0);
  EXPECT_TRUE(agent.wait_closed(10s));
}

TEST(Executable, HelpAndBadFlags) {
  {
    Process help({"--help"});
    const std::string text = help.rest();
    EXPECT_NE(text.find("--agent-port"), std::string::npos);
    EXPECT_NE(text.find("--ground-truth-in-see"), std::string::npos);
    EXPECT_EQ(help.wait(10s), 0);
  }
  {
    Process bad({"--agent-port", "99999"});
    EXPECT_EQ(bad.rest(), "");
    EXPECT_EQ(bad.wait(10s), 2);
  }
}

TEST(Executable, BusyPortIsAnError) {
  Process first({"--agent-port", "0", "--monitor-port", "0"});
  const auto ports = ports_of(first.line());
  ASSERT_TRUE(ports);
  Process second({"--agent-port", std::to_string(ports->first), "--monitor-port", "0"});
  EXPECT_EQ(second.wait(10s), 1);
  first.signal(SIGINT);
  EXPECT_EQ(first.wait(10s), 0);
}

}  // namespace
}  // namespace rc3d::sim::server::test
