// Agent-side CommandWriter and server-side parse_effector_message (protocol.md §6, §11).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "rc3d/parser/effectors.hpp"
#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/server.hpp"

namespace rc3d::parser {
namespace {

using nao::JointId;
using nao::RobotType;

template <typename T>
const T& only(const EffectorMessage& m, std::size_t i = 0) {
  EXPECT_TRUE(m.errors.empty()) << (m.errors.empty() ? "" : m.errors[0].reason);
  EXPECT_GT(m.commands.size(), i);
  const T* c = std::get_if<T>(&m.commands.at(i));
  if (c == nullptr) throw std::runtime_error("unexpected command type");
  return *c;
}

TEST(CommandWriter, SceneForEachRobotType) {
  CommandWriter w;
  w.scene(RobotType::kType0);
  EXPECT_EQ(w.message(), "(scene rsg/agent/nao/nao.rsg)");
  w.clear();
  w.scene(RobotType::kType4);
  EXPECT_EQ(w.message(), "(scene rsg/agent/nao/nao_hetero.rsg 4)");
  for (int t = 0; t < nao::kRobotTypeCount; ++t) {
    w.clear();
    w.scene(*nao::robot_type_from_int(t));
    w.syn();
    const EffectorMessage m = parse_effector_message(w.message());
    const auto& scene = only<command::Scene>(m);
    ASSERT_TRUE(scene.robot_type) << t;
    EXPECT_EQ(static_cast<int>(*scene.robot_type), t);
    EXPECT_TRUE(std::holds_alternative<command::Syn>(m.commands.at(1)));
  }
}

TEST(CommandWriter, InitBeamSayPassSyn) {
  CommandWriter w;
  ASSERT_TRUE(w.init(7, "RefTest"));
  EXPECT_EQ(w.message(), "(init (unum 7)(teamname RefTest))");
  w.clear();
  ASSERT_TRUE(w.beam(-10.0, 1.25, std::numbers::pi / 2));
  EXPECT_EQ(w.message(), "(beam -10.0000 1.2500 90.0000)");
  w.clear();
  ASSERT_TRUE(w.say("ab12+-*x"));
  w.pass();
  w.syn();
  EXPECT_EQ(w.message(), "(say ab12+-*x)(pass)(syn)");
}

TEST(CommandWriter, RejectsBadValuesWithoutWriting) {
  CommandWriter w;
  EXPECT_FALSE(w.init(12, "T"));
  EXPECT_FALSE(w.init(-1, "T"));
  EXPECT_FALSE(w.init(1, "two words"));
  EXPECT_FALSE(w.init(1, ""));
  EXPECT_FALSE(w.init(1, "a(b"));
  EXPECT_FALSE(w.beam(NAN, 0, 0));
  EXPECT_FALSE(w.beam(0, INFINITY, 0));
  EXPECT_FALSE(w.hinge(JointId::kHeadYaw, NAN));
  EXPECT_TRUE(w.empty());
}

TEST(SayValidation, LengthAndCharacters) {
  EXPECT_TRUE(validate_say_message("a"));
  EXPECT_TRUE(validate_say_message(std::string(20, 'z')));
  EXPECT_TRUE(validate_say_message("!~'\"*+,-./:;<=>?@[]"));  // 0x21..0x7E minus ()
  EXPECT_TRUE(validate_say_message("^_`{|}\\"));
  const Status too_long = validate_say_message(std::string(21, 'z'));
  ASSERT_FALSE(too_long);
  EXPECT_EQ(too_long.error().offset, 20u);
  for (const char* bad : {"", "a b", "a(b", "a)b", "\x7F", "tab\t", "\x80"})
    EXPECT_FALSE(validate_say_message(bad)) << bad;
  EXPECT_EQ(validate_say_message("ab(").error().offset, 2u);
  // Every byte 0x00-0xFF: exactly 0x21-0x7E except the parentheses pass.
  for (int c = 0; c < 256; ++c) {
    const char ch = static_cast<char>(c);
    const bool ok = c >= 0x21 && c <= 0x7E && c != '(' && c != ')';
    EXPECT_EQ(static_cast<bool>(validate_say_message(std::string_view(&ch, 1))), ok) << c;
  }
  CommandWriter w;
  EXPECT_FALSE(w.say("hello world"));
  EXPECT_TRUE(w.empty());
}

TEST(CommandWriter, EveryHingeRoundTrips) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> velocity(-6.2, 6.2);
  CommandWriter w;  // 4 decimals
  std::vector<double> sent;
  for (int i = 0; i < nao::kJointCount; ++i) {
    sent.push_back(velocity(rng));
    ASSERT_TRUE(w.hinge(nao::joint_at(i), sent.back()));
  }
  w.syn();
  const EffectorMessage m = parse_effector_message(w.message());
  ASSERT_TRUE(m.errors.empty());
  ASSERT_EQ(m.commands.size(), static_cast<std::size_t>(nao::kJointCount) + 1);
  for (int i = 0; i < nao::kJointCount; ++i) {
    const auto& h = std::get<command::Hinge>(m.commands[static_cast<std::size_t>(i)]);
    EXPECT_EQ(h.joint, nao::joint_at(i));
    EXPECT_NEAR(h.velocity_radps, sent[static_cast<std::size_t>(i)], 0.00005 + 1e-12);
  }
  EXPECT_NE(w.message().find("(he1 "), std::string::npos);
  EXPECT_NE(w.message().find("(rle7 "), std::string::npos);
}

TEST(CommandWriter, InitBeamSayRoundTripThroughTheServerParser) {
  CommandWriter w(2);
  ASSERT_TRUE(w.init(0, "Team_A"));
  ASSERT_TRUE(w.beam(-5.5, -3.25, -0.75));
  ASSERT_TRUE(w.say("x9Ab"));
  w.syn();
  std::string framed;
  w.append_frame_to(framed);
  EXPECT_EQ(framed, encode_frame(w.message()));
  const EffectorMessage m = parse_effector_message(w.message());
  const auto& init = only<command::Init>(m, 0);
  EXPECT_EQ(init.unum, 0);
  EXPECT_EQ(init.team, "Team_A");
  const auto& beam = only<command::Beam>(m, 1);
  EXPECT_NEAR(beam.x_m, -5.5, 1e-12);
  EXPECT_NEAR(beam.y_m, -3.25, 1e-12);
  EXPECT_NEAR(beam.rot_rad, -0.75, 0.005 * std::numbers::pi / 180 + 1e-12);
  EXPECT_EQ(only<command::Say>(m, 2).message, "x9Ab");
  EXPECT_TRUE(std::holds_alternative<command::Syn>(m.commands.at(3)));
}

TEST(EffectorParser, AtofSemantics) {
  // §6: malformed numbers silently become 0; a numeric prefix is used.
  const EffectorMessage m = parse_effector_message("(he1 abc)(he2 1.5abc)(beam x 2 3)");
  ASSERT_TRUE(m.errors.empty());
  EXPECT_EQ(std::get<command::Hinge>(m.commands[0]).velocity_radps, 0.0);
  EXPECT_EQ(std::get<command::Hinge>(m.commands[1]).velocity_radps, 1.5);
  EXPECT_EQ(std::get<command::Beam>(m.commands[2]).x_m, 0.0);
  EXPECT_NEAR(std::get<command::Beam>(m.commands[2]).rot_rad, 3 * std::numbers::pi / 180, 1e-12);
}

TEST(EffectorParser, BadCommandIsSkippedTheRestExecutes) {
  const EffectorMessage m = parse_effector_message("(he1 1)(he2)(beam 1 2)(lae1 -2)(say a b)(syn)");
  ASSERT_EQ(m.errors.size(), 2u);
  EXPECT_EQ(m.errors[0].offset, 7u);   // (he2)
  EXPECT_EQ(m.errors[1].offset, 12u);  // (beam 1 2)
  ASSERT_EQ(m.commands.size(), 4u);
  EXPECT_EQ(std::get<command::Hinge>(m.commands[0]).joint, JointId::kHeadYaw);
  EXPECT_EQ(std::get<command::Hinge>(m.commands[1]).joint, JointId::kLShoulderPitch);
  EXPECT_EQ(std::get<command::Say>(m.commands[2]).message, "a");  // first token only
  EXPECT_TRUE(std::holds_alternative<command::Syn>(m.commands[3]));
}

TEST(EffectorParser, InitVariants) {
  const EffectorMessage m = parse_effector_message(
      "(init (teamname Blue)(unum 3))(init (unum 4))(init)(init (unum abc)(teamname X))");
  ASSERT_TRUE(m.errors.empty());
  ASSERT_EQ(m.commands.size(), 4u);
  EXPECT_EQ(std::get<command::Init>(m.commands[0]).unum, 3);
  EXPECT_EQ(std::get<command::Init>(m.commands[0]).team, "Blue");
  EXPECT_EQ(std::get<command::Init>(m.commands[1]).team, "");
  EXPECT_EQ(std::get<command::Init>(m.commands[2]).unum, 0);
  EXPECT_EQ(std::get<command::Init>(m.commands[3]).unum, 0);
}

TEST(EffectorParser, SceneTypes) {
  const EffectorMessage m = parse_effector_message(
      "(scene rsg/agent/nao/nao_hetero.rsg 2)(scene rsg/agent/nao/nao_hetero.rsg 7)"
      "(scene rsg/agent/nao/nao_hetero.rsg)(scene rsg/agent/other.rsg)");
  ASSERT_TRUE(m.errors.empty());
  ASSERT_EQ(m.commands.size(), 4u);
  const auto& ok = std::get<command::Scene>(m.commands[0]);
  EXPECT_EQ(ok.path, "rsg/agent/nao/nao_hetero.rsg");
  ASSERT_TRUE(ok.robot_type);
  EXPECT_EQ(*ok.robot_type, RobotType::kType2);
  const auto& seven = std::get<command::Scene>(m.commands[1]);
  ASSERT_FALSE(seven.robot_type);
  EXPECT_EQ(seven.robot_type.error().offset, 74u);  // the '7'
  EXPECT_FALSE(std::get<command::Scene>(m.commands[2]).robot_type);
  EXPECT_FALSE(std::get<command::Scene>(m.commands[3]).robot_type);
}

TEST(EffectorParser, UnknownAndWhitespace) {
  const EffectorMessage m = parse_effector_message("  (pantilt 1 2) (he1\t0.5)\n()(syn)(pass)");
  ASSERT_TRUE(m.errors.empty());
  ASSERT_EQ(m.commands.size(), 5u);
  const auto& u = std::get<command::Unknown>(m.commands[0]);
  EXPECT_EQ(u.name, "pantilt");
  EXPECT_EQ(u.offset, 2u);
  EXPECT_EQ(std::get<command::Hinge>(m.commands[1]).velocity_radps, 0.5);
  EXPECT_EQ(std::get<command::Unknown>(m.commands[2]).name, "");
  EXPECT_TRUE(std::holds_alternative<command::Syn>(m.commands[3]));
  EXPECT_TRUE(std::holds_alternative<command::Pass>(m.commands[4]));
}

TEST(EffectorParser, ReuseKeepsNoStaleState) {
  EffectorMessage m;
  parse_effector_message("(he1 1)(he2)", m);
  EXPECT_EQ(m.commands.size(), 1u);
  EXPECT_EQ(m.errors.size(), 1u);
  parse_effector_message("(syn)", m);
  EXPECT_EQ(m.commands.size(), 1u);
  EXPECT_TRUE(m.errors.empty());
}

}  // namespace
}  // namespace rc3d::parser
