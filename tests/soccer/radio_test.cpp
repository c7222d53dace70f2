// The radio codec, the speaking schedule and the team state built on them.
#include <gtest/gtest.h>

#include <set>

#include "rc3d/parser/effectors.hpp"
#include "rc3d/soccer/radio.hpp"
#include "rc3d/soccer/team_state.hpp"

namespace rc3d::soccer {
namespace {

TeamMessage sample() {
  TeamMessage m;
  m.unum = 7;
  m.position_m = {-3.21, 4.56};
  m.fallen = true;
  m.on_ball = true;
  m.ball_m = Vec2(12.34, -9.87);
  m.ball_age_s = 0.35;
  return m;
}

TEST(Radio, RoundTripWithinTheQuantisation) {
  const TeamMessage m = sample();
  const std::string text = radio::encode(m, "rc3d");
  ASSERT_EQ(text.size(), radio::kMessageLength);
  ASSERT_LE(text.size(), parser::kMaxSayLength);
  EXPECT_TRUE(parser::validate_say_message(text));
  const auto d = radio::decode(text, "rc3d");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->unum, 7);
  EXPECT_TRUE(d->fallen);
  EXPECT_TRUE(d->on_ball);
  EXPECT_NEAR(d->position_m.x(), -3.21, 0.005);
  EXPECT_NEAR(d->position_m.y(), 4.56, 0.005);
  ASSERT_TRUE(d->ball_m);
  EXPECT_NEAR(d->ball_m->x(), 12.34, 0.005);
  EXPECT_NEAR(d->ball_m->y(), -9.87, 0.005);
  EXPECT_NEAR(d->ball_age_s, 0.35, 0.026);
}

TEST(Radio, EveryFlagAndNumberSurvives) {
  for (int unum = 1; unum <= 11; ++unum)
    for (int flags = 0; flags < 8; ++flags) {
      TeamMessage m;
      m.unum = unum;
      m.fallen = flags & 1;
      m.on_ball = flags & 2;
      if (flags & 4) m.ball_m = Vec2(1, 2);
      const std::string text = radio::encode(m, "T");
      ASSERT_TRUE(parser::validate_say_message(text)) << text;
      const auto d = radio::decode(text, "T");
      ASSERT_TRUE(d) << text;
      EXPECT_EQ(d->unum, unum);
      EXPECT_EQ(d->fallen, m.fallen);
      EXPECT_EQ(d->on_ball, m.on_ball);
      EXPECT_EQ(d->ball_m.has_value(), m.ball_m.has_value());
    }
}

TEST(Radio, FarPositionsAreClampedNotWrapped) {
  TeamMessage m;
  m.unum = 2;
  m.position_m = {40.0, -40.0};
  const auto d = radio::decode(radio::encode(m, "rc3d"), "rc3d");
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->position_m.x(), radio::kMaxAbsX_m, 1e-9);
  EXPECT_NEAR(d->position_m.y(), -radio::kMaxAbsY_m, 1e-9);
}

TEST(Radio, GarbledMessagesAreRejected) {
  const std::string text = radio::encode(sample(), "rc3d");
  int accepted = 0;
  for (std::size_t i = 0; i < text.size(); ++i)
    for (char c = 0x21; c <= 0x7E; ++c) {
      if (c == text[i]) continue;
      std::string g = text;
      g[i] = c;
      if (radio::decode(g, "rc3d")) ++accepted;
    }
  // A two-character check sum lets about 1 in 8464 random changes through.
  EXPECT_LE(accepted, 2);
  EXPECT_FALSE(radio::decode(text.substr(0, 11), "rc3d"));
  EXPECT_FALSE(radio::decode(text + "x", "rc3d"));
  EXPECT_FALSE(radio::decode("", "rc3d"));
  EXPECT_FALSE(radio::decode("hello world!", "rc3d"));
  EXPECT_FALSE(radio::decode(std::string(12, ' '), "rc3d"));
}

TEST(Radio, AnotherTeamsMessageIsRejected) {
  const std::string text = radio::encode(sample(), "UTAustinVilla_Base");
  EXPECT_TRUE(radio::decode(text, "UTAustinVilla_Base"));
  EXPECT_FALSE(radio::decode(text, "rc3d"));
}

TEST(Radio, OneSpeakerPerSlotAndEveryPlayerInTurn) {
  std::set<int> spoke;
  for (int cycle = 0; cycle < 44; ++cycle) {
    const double t = 12.34 + 0.02 * cycle;
    int speakers = 0;
    for (int u = 1; u <= 11; ++u)
      if (radio::my_turn(t, u, 11)) {
        ++speakers;
        spoke.insert(u);
      }
    // Every second cycle is a slot: a listener hears one teammate per two cycles.
    EXPECT_EQ(speakers, radio::cycle_of(t) % 2 == 0 ? 1 : 0) << cycle;
  }
  EXPECT_EQ(spoke.size(), 11u);
}

parser::Hear hear(const std::string& team, const std::string& message, bool self = false) {
  parser::Hear h;
  h.team = team;
  h.message = message;
  h.self = self;
  return h;
}

TEST(TeamState, TakesTeammatesAndIgnoresForeignGarbledAndSelf) {
  TeamState s;
  TeamMessage m = sample();
  const std::vector<parser::Hear> heard{
      hear("rc3d", radio::encode(m, "rc3d")),
      hear("other", radio::encode(m, "other")),        // an opponent's
      hear("rc3d", "garbage!"),                        // not a message of ours
      hear("rc3d", radio::encode(m, "other")),         // salted for another team
      hear("rc3d", radio::encode(sample(), "rc3d"), true),  // our own
  };
  s.hear(heard, "rc3d", 3, 100.0);
  EXPECT_EQ(s.accepted(), 1);
  EXPECT_EQ(s.foreign(), 1);
  EXPECT_EQ(s.garbled(), 2);
  EXPECT_TRUE(s.alive(7, 100.0));
  EXPECT_FALSE(s.alive(5, 100.0));
  const auto b = s.heard_ball();
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->first.x(), 12.34, 0.01);
  EXPECT_NEAR(b->second, 100.0 - 0.02 - 0.35, 0.03);
}

TEST(TeamState, AMessageClaimingOurOwnNumberIsNotTrusted) {
  TeamState s;
  TeamMessage m = sample();
  m.unum = 3;
  const std::vector<parser::Hear> heard{hear("rc3d", radio::encode(m, "rc3d"))};
  s.hear(heard, "rc3d", 3, 1.0);
  EXPECT_EQ(s.accepted(), 0);
  EXPECT_FALSE(s.alive(3, 1.0));
}

TEST(TeamState, ASilentTeammateIsNoticed) {
  TeamState s;
  const std::vector<parser::Hear> heard{hear("rc3d", radio::encode(sample(), "rc3d"))};
  s.hear(heard, "rc3d", 3, 10.0);
  EXPECT_TRUE(s.alive(7, 11.9));
  EXPECT_FALSE(s.alive(7, 12.1));
}

}  // namespace
}  // namespace rc3d::soccer
