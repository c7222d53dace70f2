// Every message captured from the real rcssserver3d parses, with real values checked.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "captures.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/parser/server.hpp"
#include "rc3d/parser/sexp.hpp"

namespace rc3d::parser {
namespace {

using nao::JointId;
using test::read_capture;

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<Perception> parse_all(const std::string& name) {
  std::vector<Perception> out;
  const auto lines = read_capture(name);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    Perception p;
    const Status status = parse_perception(lines[i], p);
    EXPECT_TRUE(status) << name << ":" << i + 1 << ": offset " << status.error().offset << ": "
                        << status.error().reason;
    out.push_back(std::move(p));
  }
  return out;
}

TEST(Captures, EveryFileOfTheCaptureFolderIsRead) {
  // Each kind of file is covered below; a new file in the folder must be one of them.
  namespace fs = std::filesystem;
  const fs::path dir(RC3D_SHARED_DATA_DIR);
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  int percepts = 0;
  int sent = 0;
  int monitor = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".txt") continue;
    if (name == "monitor.txt") {
      ++monitor;
    } else if (name.size() > 9 && name.ends_with(".sent.txt")) {
      ++sent;
      EXPECT_NE(std::find(test::kSentCaptures.begin(), test::kSentCaptures.end(), name),
                test::kSentCaptures.end())
          << name << " is not in the test's list";
    } else {
      ++percepts;
      EXPECT_NE(std::find(test::kPerceptCaptures.begin(), test::kPerceptCaptures.end(), name),
                test::kPerceptCaptures.end())
          << name << " is not in the test's list";
    }
  }
  EXPECT_EQ(percepts, 4);
  EXPECT_EQ(sent, 4);
  EXPECT_EQ(monitor, 1);
}

TEST(Captures, EveryPerceptLineParses) {
  for (const auto& name : test::kPerceptCaptures) {
    const auto all = parse_all(name);
    EXPECT_GE(all.size(), 200u) << name;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const Perception& p = all[i];
      SCOPED_TRACE(name + ":" + std::to_string(i + 1));
      ASSERT_TRUE(p.time_s.has_value());
      ASSERT_TRUE(p.game_state.has_value());
      EXPECT_EQ(p.game_state->play_mode, PlayMode::kBeforeKickOff);
      EXPECT_EQ(p.game_state->play_mode_name(), "BeforeKickOff");
      EXPECT_TRUE(p.gyro_radps.has_value());
      EXPECT_TRUE(p.acc_mps2.has_value());
      EXPECT_EQ(p.unknown_perceptors, 0);
      if (i > 0) {
        EXPECT_NEAR(*p.time_s - *all[i - 1].time_s, 0.02, 1e-9);
      }
    }
  }
}

TEST(Captures, EverySentLineParsesWithTheServerSideParser) {
  for (const auto& name : test::kSentCaptures) {
    const auto lines = read_capture(name);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const EffectorMessage m = parse_effector_message(lines[i]);
      for (const auto& e : m.errors)
        ADD_FAILURE() << name << ":" << i + 1 << ": offset " << e.offset << ": " << e.reason;
      ASSERT_FALSE(m.commands.empty()) << name << ":" << i + 1;
      EXPECT_TRUE(std::holds_alternative<command::Syn>(m.commands.back()))
          << name << ":" << i + 1 << " (every reply ends with (syn))";
      for (const auto& c : m.commands)
        EXPECT_FALSE(std::holds_alternative<command::Unknown>(c)) << name << ":" << i + 1;
    }
    // Line 1 of each is the init the README describes.
    const EffectorMessage first = parse_effector_message(lines.at(0));
    ASSERT_EQ(first.commands.size(), 2u);
    const auto* init = std::get_if<command::Init>(&first.commands[0]);
    ASSERT_NE(init, nullptr) << name;
    EXPECT_EQ(init->unum, 1);
    EXPECT_EQ(init->team, "RefTest");
  }
}

TEST(Captures, MonitorLinesTokenize) {
  const auto lines = read_capture("monitor.txt");
  ASSERT_GE(lines.size(), 2u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Status status = check_sexp(lines[i]);
    EXPECT_TRUE(status) << "monitor.txt:" << i + 1 << ": " << status.error().reason;
  }
  // §10.2: three expressions; a full state (RSG) first, then mostly updates (RDS)
  // with a full state again whenever the scene structure changed.
  SexpTree tree;
  int updates = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    ASSERT_TRUE(tree.parse(lines[i]));
    ASSERT_EQ(tree.child_count(0), 3u) << "monitor.txt:" << i + 1;
    const std::uint32_t second = tree.node(tree.root().first_child).next_sibling;
    const std::string_view kind = tree.head(second);
    if (i == 0) {
      EXPECT_EQ(kind, "RSG");
    }
    EXPECT_TRUE(kind == "RSG" || kind == "RDS") << "monitor.txt:" << i + 1;
    updates += kind == "RDS" ? 1 : 0;
  }
  EXPECT_GE(updates, 10);
}

TEST(Captures, StandingEndsStandingOnBothFeet) {
  const auto all = parse_all("standing.txt");
  ASSERT_FALSE(all.empty());
  const Perception& last = all.back();
  EXPECT_EQ(last.joint_count(), 22);
  EXPECT_FALSE(last.joint(JointId::kLToePitch).has_value());
  ASSERT_TRUE(last.frp(FootSensor::kLeftFoot).has_value());
  ASSERT_TRUE(last.frp(FootSensor::kRightFoot).has_value());
  EXPECT_NEAR(last.frp(FootSensor::kLeftFoot)->force_n.z, 22.6, 0.1);
  EXPECT_NEAR(last.frp(FootSensor::kRightFoot)->force_n.z, 22.6, 0.1);
  // Contact point on the sole, 1 cm below the foot box centre (§5.7).
  EXPECT_NEAR(last.frp(FootSensor::kLeftFoot)->point_m.z, -0.01, 0.002);
  EXPECT_FALSE(last.frp(FootSensor::kLeftToe).has_value());
  ASSERT_TRUE(last.acc_mps2.has_value());
  EXPECT_NEAR(last.acc_mps2->z, 9.81, 0.01);
  EXPECT_NEAR(last.acc_mps2->x, 0.0, 0.05);
}

TEST(Captures, InitIsAnsweredOnceWithUnumAndTeam) {
  for (const auto& name : test::kPerceptCaptures) {
    const auto all = parse_all(name);
    int with_unum = 0;
    for (const auto& p : all) {
      if (!p.game_state || !p.game_state->unum) continue;
      ++with_unum;
      EXPECT_EQ(*p.game_state->unum, 1) << name;
      EXPECT_EQ(p.game_state->team, TeamSide::kLeft) << name;
    }
    EXPECT_EQ(with_unum, 1) << name;
  }
}

TEST(Captures, VisionEveryThirdMessage) {
  for (const auto& name : test::kPerceptCaptures) {
    const auto all = parse_all(name);
    std::vector<std::size_t> vision;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i].has_vision) vision.push_back(i);
    ASSERT_GE(vision.size(), all.size() / 3) << name;
    for (std::size_t k = 1; k < vision.size(); ++k)
      EXPECT_EQ(vision[k] - vision[k - 1], 3u) << name << " message " << vision[k] + 1;
    for (std::size_t i : vision) {
      // A standing robot always sees field lines (a fallen one may see none).
      if (name == "standing.txt") {
        EXPECT_FALSE(all[i].vision.lines.empty()) << name << ":" << i + 1;
      }
      EXPECT_EQ(all[i].vision.dropped_lines, 0);
      for (const auto& line : all[i].vision.lines) {
        // Field of view 120 deg: |theta| <= 60 deg plus noise.
        EXPECT_LE(std::abs(line.begin.theta_rad), 61 * kDeg);
        EXPECT_LE(std::abs(line.end.phi_rad), 61 * kDeg);
      }
    }
  }
}

TEST(Captures, OwnLowerArmsAreSeen) {
  // §5.8: the observer's own body parts are reported; arms straight forward put
  // the lower arms at about 0.19 m, theta +-35 deg, phi -22 deg.
  const auto all = parse_all("standing.txt");
  int seen = 0;
  for (const auto& p : all) {
    for (const auto& player : p.vision.players) {
      EXPECT_EQ(player.team, "RefTest");
      EXPECT_EQ(player.id, 1);
      const auto& r = player.parts[static_cast<std::size_t>(BodyPart::kRLowerArm)];
      const auto& l = player.parts[static_cast<std::size_t>(BodyPart::kLLowerArm)];
      if (!r || !l) continue;
      ++seen;
      EXPECT_NEAR(r->distance_m, 0.185, 0.01);
      EXPECT_NEAR(r->theta_rad, -36.5 * kDeg, 2 * kDeg);
      EXPECT_NEAR(l->theta_rad, 34.4 * kDeg, 2 * kDeg);
      EXPECT_NEAR(l->phi_rad, -22.0 * kDeg, 1.5 * kDeg);
    }
  }
  EXPECT_GE(seen, 90);
}

TEST(Captures, TypeFourHasToesAndToeSensors) {
  const auto all = parse_all("type4.txt");
  int lf1 = 0;
  int rf1 = 0;
  for (const auto& p : all) {
    EXPECT_EQ(p.joint_count(), 24);
    EXPECT_TRUE(p.joint(JointId::kLToePitch).has_value());
    EXPECT_TRUE(p.joint(JointId::kRToePitch).has_value());
    lf1 += p.frp(FootSensor::kLeftToe).has_value() ? 1 : 0;
    rf1 += p.frp(FootSensor::kRightToe).has_value() ? 1 : 0;
  }
  EXPECT_GT(lf1, 50);
  EXPECT_GT(rf1, 50);
  for (const auto& name : {"standing.txt", "moving.txt", "unitvel_he1.txt"}) {
    for (const auto& p : parse_all(name)) {
      EXPECT_EQ(p.joint_count(), 22) << name;
      EXPECT_FALSE(p.frp(FootSensor::kLeftToe).has_value()) << name;
    }
  }
}

TEST(Captures, HingeCommandIsRadiansPerSecond) {
  // unitvel_he1: he1 = +1.0 for 50 cycles, then -0.5. Degrees on the wire must
  // come out as 1 rad/s and -0.5 rad/s of hj1 (the conversion happens here).
  const auto all = parse_all("unitvel_he1.txt");
  ASSERT_GE(all.size(), 150u);
  auto rate = [&](std::size_t i) {
    return (*all[i + 1].joint(JointId::kHeadYaw) - *all[i].joint(JointId::kHeadYaw)) /
           (*all[i + 1].time_s - *all[i].time_s);
  };
  EXPECT_NEAR(rate(30), 0.0, 1e-3);
  EXPECT_NEAR(rate(75), 1.0, 0.01);
  EXPECT_NEAR(rate(125), -0.5, 0.01);
}

TEST(Captures, MovingRobotFallsOnItsSide) {
  // README: the robot falls on its side about 3.5 s after the joints start; the
  // accelerometer then reads gravity along a horizontal torso axis.
  const auto all = parse_all("moving.txt");
  ASSERT_FALSE(all.empty());
  const Vec3 a = *all.back().acc_mps2;
  EXPECT_NEAR(std::hypot(a.x, a.y, a.z), 9.81, 0.5);
  EXPECT_GT(std::hypot(a.x, a.y), 7.0);
}

}  // namespace
}  // namespace rc3d::parser
