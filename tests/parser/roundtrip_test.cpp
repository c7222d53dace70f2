// write_perception reproduces the real server's text; write -> parse round trips.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "captures.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/parser/server.hpp"

namespace rc3d::parser {
namespace {

using nao::JointId;
constexpr double kDeg = std::numbers::pi / 180.0;

TEST(WritePerception, ReproducesEveryCapturedMessageByteForByte) {
  // The captures print 3 decimals; with decimals = 3 our writer must give back
  // the exact same bytes: same predicate order, spacing, -0.000 and rounding.
  Perception p;
  std::string written;
  for (const auto& name : test::kPerceptCaptures) {
    const auto lines = test::read_capture(name);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      ASSERT_TRUE(parse_perception(lines[i], p)) << name << ":" << i + 1;
      written.clear();
      write_perception(p, written, 3);
      ASSERT_EQ(written, lines[i]) << name << ":" << i + 1;
    }
  }
}

TEST(WritePerception, ProtocolDocumentExampleWithTwoDecimals) {
  // protocol.md §4, the complete type-0 vision percept.
  const std::string example =
      "(time (now 47.82))(GS (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff))(GYR (n torso) (rt 0.00 "
      "-0.01 0.00))(ACC (n torso) (a 0.00 0.01 9.81))(HJ (n hj1) (ax 0.00))(HJ (n hj2) (ax "
      "0.00))(See (G1R (pol 25.02 2.41 0.60)) (G2R (pol 25.02 -2.41 0.60)) (F1R (pol 26.93 21.80 "
      "-1.15)) (F2R (pol 26.93 -21.80 -1.15)) (B (pol 10.01 0.00 -2.85)) (P (team MyTeam) (id 2) "
      "(rlowerarm (pol 0.19 -34.99 -22.56)) (llowerarm (pol 0.19 34.99 -22.56))) (L (pol 14.15 "
      "-45.00 -2.19) (pol 14.15 45.00 -2.19)))(HJ (n raj1) (ax 0.00))(HJ (n raj2) (ax 0.00))(HJ "
      "(n raj3) (ax 0.00))(HJ (n raj4) (ax 0.00))(HJ (n laj1) (ax 0.00))(HJ (n laj2) (ax "
      "0.00))(HJ (n laj3) (ax 0.00))(HJ (n laj4) (ax 0.00))(HJ (n rlj1) (ax 0.00))(HJ (n rlj2) "
      "(ax 0.00))(HJ (n rlj3) (ax 0.00))(HJ (n rlj4) (ax 0.00))(HJ (n rlj5) (ax 0.00))(FRP (n rf) "
      "(c 0.00 -0.01 -0.01) (f 0.00 0.00 22.60))(HJ (n rlj6) (ax 0.00))(HJ (n llj1) (ax 0.00))(HJ "
      "(n llj2) (ax 0.00))(HJ (n llj3) (ax 0.00))(HJ (n llj4) (ax 0.00))(HJ (n llj5) (ax "
      "0.00))(FRP (n lf) (c 0.00 -0.01 -0.01) (f 0.00 0.00 22.60))(HJ (n llj6) (ax 0.00))";
  Perception p;
  ASSERT_TRUE(parse_perception(example, p));
  EXPECT_EQ(p.joint_count(), 22);
  ASSERT_EQ(p.vision.players.size(), 1u);
  EXPECT_EQ(p.vision.players[0].team, "MyTeam");
  EXPECT_NEAR(p.vision.landmarks[static_cast<std::size_t>(Landmark::kG1R)]->theta_rad, 2.41 * kDeg,
              1e-12);
  // The example lists G1R before G2R, which is not the server's scene order
  // (G1L G2L G2R G1R ...); the writer uses scene order, everything else is equal.
  std::string expected = example;
  const std::string g1r = "(G1R (pol 25.02 2.41 0.60))";
  const std::string g2r = "(G2R (pol 25.02 -2.41 0.60))";
  expected.replace(expected.find(g1r + " " + g2r), g1r.size() + 1 + g2r.size(), g2r + " " + g1r);
  EXPECT_EQ(write_perception(p), expected);
}

/// A Perception with every field set, values on a 0.01 grid of the wire units.
Perception full_perception() {
  Perception p;
  p.time_s = 93.6;
  GameState& gs = p.game_state.emplace();
  gs.unum = 7;
  gs.team = TeamSide::kRight;
  gs.score_left = 2;
  gs.score_right = 11;
  gs.game_time_s = 301.24;
  gs.play_mode = PlayMode::kDirectFreeKickRight;
  p.hear.push_back(Hear{"MyTeam", 12.3, true, 0.0, "helloworld"});
  p.hear.push_back(Hear{"Opp", 12.3, false, -151.25 * kDeg, "x9Ab+-*"});
  p.gyro_radps = Vec3{0.01 * kDeg, 0.07 * kDeg, -120.46 * kDeg};
  p.acc_mps2 = Vec3{0.2, -0.2, 9.79};
  for (int i = 0; i < nao::kJointCount; ++i)
    p.joint_angle_rad[static_cast<std::size_t>(i)] = (i * 7.31 - 80.0) * kDeg;
  for (int s = 0; s < kFootSensorCount; ++s)
    p.foot_pressure[static_cast<std::size_t>(s)] =
        ForceResistance{Vec3{-0.02, 0.03 * s, -0.01}, Vec3{-0.13, -2.46, 8.9 + s}};
  p.touch.push_back(Touch{"bumper", 1});
  p.has_vision = true;
  Vision& v = p.vision;
  for (int l = 0; l < kLandmarkCount; ++l)
    v.landmarks[static_cast<std::size_t>(l)] =
        Polar{10.0 + l, (l * 11.0 - 50.0) * kDeg, -2.5 * kDeg};
  SeenPlayer a;
  a.team = "teamRed";
  a.id = 1;
  a.parts[static_cast<std::size_t>(BodyPart::kHead)] = Polar{16.98, -0.21 * kDeg, 3.19 * kDeg};
  a.parts[static_cast<std::size_t>(BodyPart::kLFoot)] = Polar{16.95, -0.51 * kDeg, 1.32 * kDeg};
  SeenPlayer b = a;
  b.id = 11;
  b.parts[static_cast<std::size_t>(BodyPart::kRLowerArm)] =
      Polar{0.19, -34.99 * kDeg, -22.56 * kDeg};
  v.players = {a, b};
  v.players_before_landmarks = 1;
  v.lines.push_back(
      SeenLine{Polar{12.11, -40.77 * kDeg, -2.4 * kDeg}, Polar{12.95, 59.99 * kDeg, 0}});
  v.my_pos_m = Vec3{-10.0, 0.5, 0.54};
  v.my_orien_rad = 90.0 * kDeg;
  v.ball_pos_m = Vec3{0.0, 0.0, 0.04};
  AgentState& s = p.agent_state.emplace();
  s.pan_rad = 10 * kDeg;
  s.tilt_rad = -5 * kDeg;
  s.battery = 100.0;
  s.temperature_degc = 23.0;
  return p;
}

void expect_same(const Perception& a, const Perception& b, double tol_rad, double tol) {
  ASSERT_TRUE(b.time_s && b.game_state && b.gyro_radps && b.acc_mps2 && b.agent_state);
  EXPECT_NEAR(*a.time_s, *b.time_s, tol);
  EXPECT_EQ(a.game_state->unum, b.game_state->unum);
  EXPECT_EQ(a.game_state->team, b.game_state->team);
  EXPECT_EQ(a.game_state->score_left, b.game_state->score_left);
  EXPECT_EQ(a.game_state->score_right, b.game_state->score_right);
  EXPECT_NEAR(a.game_state->game_time_s, b.game_state->game_time_s, tol);
  EXPECT_EQ(a.game_state->play_mode, b.game_state->play_mode);
  EXPECT_EQ(a.game_state->play_mode_name(), b.game_state->play_mode_name());
  ASSERT_EQ(a.hear.size(), b.hear.size());
  for (std::size_t i = 0; i < a.hear.size(); ++i) {
    EXPECT_EQ(a.hear[i].team, b.hear[i].team);
    EXPECT_EQ(a.hear[i].self, b.hear[i].self);
    EXPECT_NEAR(a.hear[i].direction_rad, b.hear[i].direction_rad, tol_rad);
    EXPECT_EQ(a.hear[i].message, b.hear[i].message);
  }
  EXPECT_NEAR(a.gyro_radps->z, b.gyro_radps->z, tol_rad);
  EXPECT_NEAR(a.acc_mps2->z, b.acc_mps2->z, tol);
  for (std::size_t i = 0; i < a.joint_angle_rad.size(); ++i) {
    ASSERT_EQ(a.joint_angle_rad[i].has_value(), b.joint_angle_rad[i].has_value()) << i;
    if (a.joint_angle_rad[i]) {
      EXPECT_NEAR(*a.joint_angle_rad[i], *b.joint_angle_rad[i], tol_rad);
    }
  }
  for (std::size_t i = 0; i < a.foot_pressure.size(); ++i) {
    ASSERT_EQ(a.foot_pressure[i].has_value(), b.foot_pressure[i].has_value()) << i;
    if (!a.foot_pressure[i]) continue;
    EXPECT_NEAR(a.foot_pressure[i]->force_n.z, b.foot_pressure[i]->force_n.z, tol);
    EXPECT_NEAR(a.foot_pressure[i]->point_m.y, b.foot_pressure[i]->point_m.y, tol);
  }
  ASSERT_EQ(a.touch.size(), b.touch.size());
  EXPECT_EQ(a.touch[0].name, b.touch[0].name);
  EXPECT_EQ(a.touch[0].value, b.touch[0].value);
  ASSERT_EQ(a.has_vision, b.has_vision);
  for (std::size_t l = 0; l < a.vision.landmarks.size(); ++l) {
    ASSERT_EQ(a.vision.landmarks[l].has_value(), b.vision.landmarks[l].has_value());
    if (!a.vision.landmarks[l]) continue;
    EXPECT_NEAR(a.vision.landmarks[l]->distance_m, b.vision.landmarks[l]->distance_m, tol);
    EXPECT_NEAR(a.vision.landmarks[l]->theta_rad, b.vision.landmarks[l]->theta_rad, tol_rad);
  }
  ASSERT_EQ(a.vision.players.size(), b.vision.players.size());
  EXPECT_EQ(a.vision.players_before_landmarks, b.vision.players_before_landmarks);
  for (std::size_t i = 0; i < a.vision.players.size(); ++i) {
    EXPECT_EQ(a.vision.players[i].team, b.vision.players[i].team);
    EXPECT_EQ(a.vision.players[i].id, b.vision.players[i].id);
    for (std::size_t k = 0; k < kBodyPartCount; ++k) {
      ASSERT_EQ(a.vision.players[i].parts[k].has_value(), b.vision.players[i].parts[k].has_value());
      if (a.vision.players[i].parts[k]) {
        EXPECT_NEAR(a.vision.players[i].parts[k]->phi_rad, b.vision.players[i].parts[k]->phi_rad,
                    tol_rad);
      }
    }
  }
  ASSERT_EQ(a.vision.lines.size(), b.vision.lines.size());
  EXPECT_NEAR(a.vision.lines[0].end.theta_rad, b.vision.lines[0].end.theta_rad, tol_rad);
  ASSERT_TRUE(b.vision.my_pos_m && b.vision.my_orien_rad && b.vision.ball_pos_m);
  EXPECT_NEAR(a.vision.my_pos_m->z, b.vision.my_pos_m->z, tol);
  EXPECT_NEAR(*a.vision.my_orien_rad, *b.vision.my_orien_rad, tol_rad);
  EXPECT_NEAR(a.vision.ball_pos_m->z, b.vision.ball_pos_m->z, tol);
  EXPECT_NEAR(*a.agent_state->pan_rad, *b.agent_state->pan_rad, 0.5 * kDeg);
  EXPECT_NEAR(*a.agent_state->tilt_rad, *b.agent_state->tilt_rad, 0.5 * kDeg);
  EXPECT_NEAR(*a.agent_state->battery, *b.agent_state->battery, tol);
}

TEST(RoundTrip, NumbersArePrintedAsTheFloatsTheStockServerHolds) {
  // 0.055 as a double is just above the midpoint (prints 0.06); the float nearest it
  // is just below, and the stock server, whose perceptors hold floats, prints 0.05
  // (HJ llj3 -0.34 for the angle whose double prints -0.35 in stock type4_fall).
  Perception p = full_perception();
  p.acc_mps2 = Vec3{0.055, 0.0, 9.81};
  const std::string text = write_perception(p);
  EXPECT_NE(text.find("(a 0.05 0.00 9.81)"), std::string::npos) << text;
  // A number beyond float range stays printable (and parseable) as a double.
  p.acc_mps2 = Vec3{1e300, 0.0, 0.0};
  Perception parsed;
  EXPECT_TRUE(parse_perception(write_perception(p), parsed));
}

TEST(RoundTrip, EveryFieldTwoDecimals) {
  const Perception original = full_perception();
  const std::string text = write_perception(original);
  Perception parsed;
  const Status s = parse_perception(text, parsed);
  ASSERT_TRUE(s) << s.error().offset << ": " << s.error().reason << "\n" << text;
  expect_same(original, parsed, 0.005 * kDeg + 1e-12, 0.005 + 1e-12);
  EXPECT_EQ(parsed.unknown_perceptors, 0);
  // Writing what was parsed gives the same text again.
  EXPECT_EQ(write_perception(parsed), text);
  // Spot checks of the text form.
  EXPECT_NE(text.find("(GS (unum 7) (team right) (sl 2) (sr 11) (t 301.24) "
                      "(pm direct_free_kick_right))"),
            std::string::npos);
  EXPECT_NE(text.find("(hear MyTeam 12.30 self helloworld)(hear Opp 12.30 -151.25 x9Ab+-*)"),
            std::string::npos);
  EXPECT_NE(text.find("(See (P (team teamRed) (id 1) (head (pol 16.98 -0.21 3.19)) (lfoot"),
            std::string::npos);
  // The ground truth after the objects, before the lines, as the stock server writes it.
  EXPECT_NE(text.find("(mypos -10.00 0.50 0.54) (myorien 90.00) (ballpos 0.00 0.00 0.04) (L (pol "),
            std::string::npos);
  EXPECT_NE(text.find("(TCH (n bumper) (val 1))(AgentState (pan_tilt 10 -5) (battery 100.00) "
                      "(temp 23.00))"),
            std::string::npos);
  EXPECT_NE(text.find("(FRP (n rf1) (c -0.02 0.09 -0.01) (f -0.13 -2.46 11.90))(HJ (n rlj7)"),
            std::string::npos);
}

TEST(RoundTrip, UnknownPlayModeAndEmptySeeKeepTheirText) {
  Perception p;
  ASSERT_TRUE(
      parse_perception("(time (now 1.00))(GS (t 0.00) (pm FancyNewMode) (k left))(See )", p));
  EXPECT_EQ(p.game_state->play_mode, PlayMode::kUnknown);
  EXPECT_EQ(p.game_state->play_mode_name(), "FancyNewMode");
  EXPECT_TRUE(p.has_vision);
  EXPECT_EQ(write_perception(p),
            "(time (now 1.00))(GS (sl 0) (sr 0) (t 0.00) (pm FancyNewMode))(See )");
}

TEST(RoundTrip, EmptyTeamNames) {
  // An init without teamname registers the team "" (protocol.md §6.4); the
  // server then writes "(team )" and a hear without its team label.
  Perception p;
  p.has_vision = true;
  SeenPlayer& player = p.vision.players.emplace_back();
  player.id = 3;
  player.parts[static_cast<std::size_t>(BodyPart::kHead)] = Polar{1.0, 0.0, 0.0};
  p.hear.push_back(Hear{"", 1.5, true, 0.0, "hi"});
  const std::string text = write_perception(p);
  EXPECT_EQ(text, "(hear 1.50 self hi)(See (P (team ) (id 3) (head (pol 1.00 0.00 0.00))))");
  Perception parsed;
  ASSERT_TRUE(parse_perception(text, parsed));
  ASSERT_EQ(parsed.vision.players.size(), 1u);
  EXPECT_EQ(parsed.vision.players[0].team, "");
  EXPECT_EQ(parsed.vision.players[0].id, 3);
  ASSERT_EQ(parsed.hear.size(), 1u);
  EXPECT_EQ(parsed.hear[0].team, "");
  EXPECT_TRUE(parsed.hear[0].self);
  EXPECT_EQ(write_perception(parsed), text);
}

TEST(ParsePerception, AnySpacingAndFieldOrderGiveTheSameValues) {
  // The server's exact layout takes a fast path; every other layout must read the same.
  const char* variants[] = {"(HJ (n llj3) (ax -12.50))",        "(HJ(n llj3)(ax -12.50))",
                            "( HJ  (n  llj3 )\t(ax -12.50 ) )", "(HJ (ax -12.50) (n llj3))",
                            "(HJ (n llj3) (ax -12.50) (rt 1))", "(HJ (n llj3) (ax -1.25e1))",
                            "\n(HJ (n llj3) (ax -12.5))\n"};
  for (const char* v : variants) {
    Perception p;
    const Status s = parse_perception(v, p);
    ASSERT_TRUE(s) << v << ": " << s.error().reason;
    ASSERT_TRUE(p.joint(JointId::kLHipPitch)) << v;
    EXPECT_NEAR(*p.joint(JointId::kLHipPitch), -12.5 * kDeg, 1e-15) << v;
    EXPECT_EQ(p.joint_count(), 1) << v;
  }
  Perception p;
  ASSERT_TRUE(parse_perception("(HJ (n llj8) (ax 1.00))(HJ (n xx) (ax 1.00))", p));
  EXPECT_EQ(p.joint_count(), 0);
  EXPECT_EQ(p.unknown_perceptors, 2);  // not NAO joints: skipped and counted
  EXPECT_FALSE(parse_perception("(HJ (n llj3) (ax 1.00)x)", p));
  EXPECT_FALSE(parse_perception("(HJ (n llj3) (axe 1.00))", p));  // no 'ax'
  EXPECT_FALSE(parse_perception("(HJ (n llj3) (ax nan))", p));
}

TEST(RoundTrip, OnlyUnknownPredicates) {
  Perception p;
  ASSERT_TRUE(parse_perception("(UJ (n x) (ax1 1.00) (ax2 2.00))(Battery 3)", p));
  EXPECT_EQ(p.unknown_perceptors, 2);
  EXPECT_EQ(write_perception(p), "");
}

TEST(RoundTrip, RandomPerceptionsThreeDecimals) {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  std::uniform_real_distribution<double> any(-500.0, 500.0);
  Perception parsed;
  for (int round = 0; round < 300; ++round) {
    Perception p = full_perception();
    for (auto& a : p.joint_angle_rad)
      if (rng() % 4 == 0)
        a.reset();
      else
        a = angle(rng) * kDeg;
    for (auto& f : p.foot_pressure)
      if (rng() % 3 == 0)
        f.reset();
      else
        f = ForceResistance{Vec3{any(rng), any(rng), any(rng)}, Vec3{any(rng), any(rng), any(rng)}};
    p.gyro_radps = Vec3{angle(rng) * kDeg, angle(rng) * kDeg, angle(rng) * kDeg};
    p.vision.players_before_landmarks = rng() % 3;
    if (p.vision.players_before_landmarks > p.vision.players.size())
      p.vision.players_before_landmarks = p.vision.players.size();
    const std::string text = write_perception(p, 3);
    ASSERT_TRUE(parse_perception(text, parsed)) << text;
    // Half a unit of the last decimal, plus the float rounding of every number the
    // writer prints as the stock server does (|v| < 500 here: 500 · 2^-24).
    const double float_ulp = 500.0 * std::ldexp(1.0, -24);
    expect_same(p, parsed, (0.0005 + float_ulp) * kDeg + 1e-12, 0.0005 + float_ulp + 1e-12);
    for (std::size_t i = 0; i < p.foot_pressure.size(); ++i)
      if (p.foot_pressure[i]) {
        EXPECT_NEAR(p.foot_pressure[i]->point_m.x, parsed.foot_pressure[i]->point_m.x,
                    0.0005 + float_ulp + 1e-12);
      }
  }
}

}  // namespace
}  // namespace rc3d::parser
