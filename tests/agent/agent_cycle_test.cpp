// AgentCycle without a socket: the stock server's percepts of a real run
// (tests/data/rcssserver3d-0.7.3/beam_walk.txt: BeforeKickOff, unum and side
// in message 3, KickOff_Left from message 103) go in as framed bytes, the
// replies come out as framed bytes and are read back with the server's own
// effector parser.
#include "rc3d/agent/agent_cycle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rc3d/agent/cycle_log.hpp"
#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/server.hpp"
#include "../temp_dir.hpp"

namespace rc3d::agent {
namespace {

namespace command = parser::command;

constexpr int kUnum = 2;          // what the recording's agent asked for
constexpr int kFirstKickOff = 103;  // 1-based message with pm KickOff_Left
constexpr int kHingesType0 = 22;

std::vector<std::string> recorded_percepts() {
  const std::string path =
      std::string(RC3D_SOURCE_DIR) + "/tests/data/rcssserver3d-0.7.3/beam_walk.txt";
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.empty()) ADD_FAILURE() << "missing or empty capture " << path;
  return lines;
}

Options recording_options() {
  Options o;
  o.team = "Rc3d";
  o.unum = kUnum;
  o.scenario = "table2-forward";
  o.sync = true;
  o.quiet = true;
  return o;
}

/// The payload of the one frame in `bytes` (a reply is always one frame).
std::string payload_of(const std::string& bytes) {
  parser::FrameDecoder decoder;
  decoder.feed(bytes);
  const auto frame = decoder.next();
  EXPECT_TRUE(frame.has_value()) << "not a whole frame: " << bytes.substr(0, 80);
  EXPECT_FALSE(decoder.next().has_value()) << "more than one frame";
  return frame ? std::string(*frame) : std::string();
}

struct Reply {
  int inits = 0, beams = 0, hinges = 0, syns = 0, scenes = 0, others = 0;
  bool ends_with_syn = false;
  command::Init init;
  command::Beam beam;
  std::vector<command::Hinge> hinge_list;
};

Reply read_reply(const std::string& bytes) {
  const parser::EffectorMessage msg = parser::parse_effector_message(payload_of(bytes));
  EXPECT_TRUE(msg.errors.empty()) << bytes;
  Reply r;
  for (const parser::Command& c : msg.commands) {
    if (const auto* i = std::get_if<command::Init>(&c)) {
      ++r.inits;
      r.init = *i;
    } else if (const auto* b = std::get_if<command::Beam>(&c)) {
      ++r.beams;
      r.beam = *b;
    } else if (const auto* h = std::get_if<command::Hinge>(&c)) {
      ++r.hinges;
      r.hinge_list.push_back(*h);
    } else if (std::holds_alternative<command::Syn>(c)) {
      ++r.syns;
    } else if (std::holds_alternative<command::Scene>(c)) {
      ++r.scenes;
    } else {
      ++r.others;
    }
  }
  r.ends_with_syn =
      !msg.commands.empty() && std::holds_alternative<command::Syn>(msg.commands.back());
  return r;
}

TEST(AgentCycle, SceneFirstThenInitAfterTheFirstPerceptThenOneBeamInBeforeKickOff) {
  const std::vector<std::string> percepts = recorded_percepts();
  ASSERT_GT(percepts.size(), static_cast<std::size_t>(kFirstKickOff));
  std::ostringstream err;
  AgentCycle agent(recording_options(), err);
  ASSERT_FALSE(agent.finished()) << err.str();

  const parser::EffectorMessage scene = parser::parse_effector_message(payload_of(agent.start()));
  ASSERT_EQ(scene.commands.size(), 2u);
  const auto* s = std::get_if<command::Scene>(&scene.commands[0]);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->path, "rsg/agent/nao/nao.rsg");
  EXPECT_TRUE(std::holds_alternative<command::Syn>(scene.commands[1]));

  int beam_at = 0, beams = 0;
  for (std::size_t k = 0; k < percepts.size(); ++k) {
    const int message = static_cast<int>(k) + 1;
    const Reply r = read_reply(agent.on_bytes(parser::encode_frame(percepts[k])));
    // Every reply: the 22 hinges of a type-0 robot, each joint once, then (syn).
    ASSERT_EQ(r.hinges, kHingesType0) << "message " << message;
    std::vector<bool> seen(nao::kJointCount, false);
    for (const command::Hinge& h : r.hinge_list) {
      const auto j = static_cast<std::size_t>(nao::index(h.joint));
      EXPECT_FALSE(seen[j]) << "message " << message << ": a joint twice";
      seen[j] = true;
    }
    EXPECT_EQ(r.syns, 1) << "message " << message;
    EXPECT_TRUE(r.ends_with_syn) << "message " << message;
    EXPECT_EQ(r.scenes + r.others, 0) << "message " << message;
    // init exactly once, in the reply to the first percept.
    EXPECT_EQ(r.inits, message == 1 ? 1 : 0) << "message " << message;
    if (message == 1) {
      EXPECT_EQ(r.init.unum, kUnum);
      EXPECT_EQ(r.init.team, "Rc3d");
    }
    if (r.beams > 0) {
      beams += r.beams;
      if (beam_at == 0) beam_at = message;
      EXPECT_DOUBLE_EQ(r.beam.x_m, -14.0);  // the scenario's start pose
      EXPECT_DOUBLE_EQ(r.beam.y_m, 0.0);
      EXPECT_DOUBLE_EQ(r.beam.rot_rad, 0.0);
    }
  }
  // Message 3 is the first to carry (unum 2)(team left), so the beam goes with
  // the reply to the next one, once, long before the kick-off.
  EXPECT_EQ(beams, 1);
  EXPECT_EQ(beam_at, 4);
  EXPECT_FALSE(agent.finished());
  const RunSummary sum = agent.summary();
  EXPECT_EQ(sum.exit_code, kExitOk) << sum.error;
  EXPECT_EQ(sum.cycles, static_cast<long>(percepts.size()));
  EXPECT_EQ(sum.malformed_messages, 0);
  EXPECT_EQ(err.str().find("malformed"), std::string::npos) << err.str();
}

TEST(AgentCycle, APerceptCutAnywhereGetsTheSameReplyAsWhole) {
  const std::vector<std::string> percepts = recorded_percepts();
  std::ostringstream err_whole, err_cut, err_bytewise;
  AgentCycle whole(recording_options(), err_whole);
  AgentCycle cut(recording_options(), err_cut);
  AgentCycle bytewise(recording_options(), err_bytewise);
  (void)whole.start();
  (void)cut.start();
  (void)bytewise.start();
  // Through the connection sequence and past the kick-off, so that init, beam
  // and walking replies are all compared.
  const std::size_t n = std::min<std::size_t>(percepts.size(), kFirstKickOff + 60);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string frame = parser::encode_frame(percepts[k]);
    const std::string expected = whole.on_bytes(frame);
    ASSERT_FALSE(expected.empty());
    // Two pieces, the cut moving through the frame (length prefix included).
    const std::size_t at = (k * 7919) % frame.size();
    const std::string first = cut.on_bytes(std::string_view(frame).substr(0, at));
    EXPECT_TRUE(first.empty()) << "message " << k + 1 << " cut at " << at;
    EXPECT_EQ(cut.on_bytes(std::string_view(frame).substr(at)), expected)
        << "message " << k + 1 << " cut at " << at;
    // One byte at a time: a cut after every byte.
    std::string reply;
    for (std::size_t b = 0; b < frame.size(); ++b) {
      const std::string out = bytewise.on_bytes(std::string_view(frame).substr(b, 1));
      if (b + 1 < frame.size()) {
        ASSERT_TRUE(out.empty()) << "message " << k + 1 << ": a reply before byte " << b + 1;
      }
      reply += out;
    }
    EXPECT_EQ(reply, expected) << "message " << k + 1 << " byte by byte";
  }
  EXPECT_EQ(cut.summary().cycles, whole.summary().cycles);
  EXPECT_EQ(bytewise.summary().cycles, whole.summary().cycles);
}

TEST(AgentCycle, AMalformedPerceptIsCountedAndTheRunGoesOn) {
  const std::vector<std::string> percepts = recorded_percepts();
  ASSERT_GT(percepts.size(), 20u);
  std::ostringstream err;
  AgentCycle agent(recording_options(), err);
  (void)agent.start();
  for (std::size_t k = 0; k < 10; ++k) (void)agent.on_bytes(parser::encode_frame(percepts[k]));
  // Unbalanced parentheses: a whole frame that does not parse.
  const std::string broken = "(time (now 212.1))(GS (sl 0) (sr 0";
  const std::string reply = agent.on_bytes(parser::encode_frame(broken));
  EXPECT_FALSE(agent.finished());
  EXPECT_EQ(agent.summary().malformed_messages, 1);
  EXPECT_NE(err.str().find("malformed message"), std::string::npos) << err.str();
  // The cycle still answers from the last good state, and the next percepts too.
  EXPECT_EQ(read_reply(reply).hinges, kHingesType0);
  for (std::size_t k = 10; k < 20; ++k) {
    const Reply r = read_reply(agent.on_bytes(parser::encode_frame(percepts[k])));
    EXPECT_EQ(r.hinges, kHingesType0) << "message " << k + 1;
  }
  const RunSummary sum = agent.summary();
  EXPECT_EQ(sum.exit_code, kExitOk) << sum.error;
  EXPECT_EQ(sum.malformed_messages, 1);
  EXPECT_EQ(sum.cycles, 21);  // 20 percepts and the malformed one
}

TEST(AgentCycle, BrokenFramingEndsTheRunWithAProtocolError) {
  const std::vector<std::string> percepts = recorded_percepts();
  std::ostringstream err;
  AgentCycle agent(recording_options(), err);
  (void)agent.start();
  (void)agent.on_bytes(parser::encode_frame(percepts.at(0)));
  // A length prefix far beyond any frame the agent accepts.
  const std::string huge_prefix("\x7f\xff\xff\xff", 4);
  EXPECT_TRUE(agent.on_bytes(huge_prefix).empty());
  EXPECT_TRUE(agent.finished());
  const RunSummary sum = agent.summary();
  EXPECT_EQ(sum.exit_code, kExitProtocol);
  EXPECT_NE(sum.error.find("broken framing"), std::string::npos) << sum.error;
  EXPECT_TRUE(agent.on_bytes(parser::encode_frame(percepts.at(1))).empty());
}

TEST(AgentCycle, SummaryAndLogDescribeTheRun) {
  const std::vector<std::string> percepts = recorded_percepts();
  const test::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  Options o = recording_options();
  o.log_path = (dir.path() / "agent.csv").string();
  {
    std::ostringstream err;
    AgentCycle agent(o, err);
    (void)agent.start();
    for (const std::string& p : percepts) (void)agent.on_bytes(parser::encode_frame(p));
    const RunSummary sum = agent.summary();
    EXPECT_EQ(sum.exit_code, kExitOk) << sum.error;
    EXPECT_TRUE(sum.error.empty());
    EXPECT_EQ(sum.cycles, static_cast<long>(percepts.size()));
    EXPECT_EQ(sum.robot_type, 0);
    EXPECT_FALSE(sum.motion.empty());
    EXPECT_EQ(sum.falls, 0);  // the recorded robot walked without falling
    // The recording ends 13.14 s after the kick-off (message 103 at 213.95 s),
    // before the end of the 24 s scenario.
    EXPECT_FALSE(sum.completed);
    EXPECT_FALSE(agent.finished());
    EXPECT_NEAR(sum.scenario_time_s, 227.09 - 213.95, 1e-9);
    EXPECT_EQ(agent.scenario().name, "table2-forward");
    // The transport can still end it; the summary says where.
    agent.fail_transport(kExitServer, "server closed", false);
    EXPECT_TRUE(agent.finished());
    EXPECT_EQ(agent.summary().exit_code, kExitServer);
    EXPECT_NE(agent.summary().error.find("during the scenario at t = 13.14"), std::string::npos)
        << agent.summary().error;
  }
  std::ifstream log(o.log_path);
  std::string header;
  ASSERT_TRUE(std::getline(log, header));
  EXPECT_EQ(header + "\n", cycle_log_header());
  const std::size_t columns = cycle_log_columns().size();
  long rows = 0;
  for (std::string line; std::getline(log, line); ++rows) {
    const auto fields = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
    ASSERT_EQ(fields, columns) << "row " << rows + 1 << ": " << line;
  }
  // One row per cycle: the first already sends init, so it is logged too.
  EXPECT_EQ(rows, static_cast<long>(percepts.size()));
}

}  // namespace
}  // namespace rc3d::agent
