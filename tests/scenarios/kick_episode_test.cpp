// Scenario level, in process (simserver-lite's cycle and the agent, rc3d_episode):
// the robot stands with the ball where its kick wants it, asks for the long kick,
// and the ball goes forward far, the robot stays up and walks again; a pass asked
// for a short distance goes less far. Judged by the server's ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <variant>

#include "../temp_dir.hpp"
#include "rc3d/agent/kick_keyframes.hpp"
#include "rc3d/optimize/episode.hpp"

namespace {

using rc3d::agent::KickFoot;
constexpr auto kType = rc3d::nao::RobotType::kType0;

struct Kick {
  rc3d::optimize::EpisodeResult result;
  double forward_m = NAN, lateral_m = NAN;  ///< ball travel along / across the heading
  std::string motions;                      ///< the agent's motions in order, repeats collapsed
};

/// One kick episode; `shape`, when given, is played for the request instead of
/// kick_params_for()'s (rc3d-agent --kick-params).
Kick kick(const rc3d::test::TempDir& dir, KickFoot foot, std::optional<double> distance_m,
          std::uint64_t seed, std::optional<rc3d::agent::KickShape> given = {}) {
  const rc3d::agent::KickShape shape =
      given.value_or(rc3d::agent::kick_params_for(kType, {foot, distance_m, 0.0}));
  const Eigen::Vector2d ball = rc3d::agent::kick_ball_position_m(kType, foot, shape);
  const std::string path = (dir.path() / "kick.yaml").string();
  {
    std::ofstream f(path);
    f << "start: {x_m: -8.0, y_m: 0.0, rot_deg: 0}\nduration_s: 10\n"
      << "ball: {forward_m: " << ball.x() << ", left_m: " << ball.y() << "}\n"
      << "timeline:\n  - {t_s: 0, action: stop}\n  - {t_s: 1, action: kick, kick: {foot: "
      << (foot == KickFoot::kRight ? "right" : "left");
    if (distance_m) f << ", distance_m: " << *distance_m;
    f << "}}\n";
  }
  rc3d::optimize::EpisodeOptions o;
  if (given) {
    o.kick_params = (dir.path() / "kick.txt").string();
    std::ofstream(o.kick_params) << std::visit(
        [](const auto& p) { return rc3d::agent::to_text(p); }, *given);
  }
  o.scenario = path;
  o.seed = seed;
  o.out_dir = (dir.path() / "run").string();
  std::ostringstream err;
  Kick k;
  k.result = rc3d::optimize::run_episode(o, err);
  EXPECT_TRUE(k.result.completed) << k.result.error << err.str();
  if (!k.result.ball) return k;
  const auto& b = *k.result.ball;
  const double dx = b.final_x_m - b.placed_x_m, dy = b.final_y_m - b.placed_y_m;
  const double c = std::cos(b.robot_yaw_rad), s = std::sin(b.robot_yaw_rad);
  k.forward_m = c * dx + s * dy;
  k.lateral_m = -s * dx + c * dy;
  std::ifstream log(dir.path() / "run" / "agent.csv");
  std::string line, last;
  std::getline(log, line);
  while (std::getline(log, line)) {
    const std::string motion = line.substr(line.rfind(',') + 1);
    if (motion != last) k.motions += (k.motions.empty() ? "" : " ") + motion;
    last = motion;
  }
  return k;
}

TEST(KickEpisode, TheLongKickSendsTheBallFarAndTheRobotWalksOn) {
  const rc3d::test::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  for (const KickFoot foot : {KickFoot::kRight, KickFoot::kLeft}) {
    const Kick k = kick(dir, foot, std::nullopt, 3);
    ASSERT_TRUE(k.result.ball.has_value());
    ASSERT_TRUE(k.result.ball->moved_s.has_value()) << "the kick missed the ball";
    // Contact within 2 s of the request at 1 s: the stop, the shift and the swing.
    EXPECT_LT(*k.result.ball->moved_s - 1.0, 2.0);
    EXPECT_GT(k.forward_m, 2.0);                           // far, and forward ...
    EXPECT_LT(std::abs(k.lateral_m), 0.35 * k.forward_m);  // ... within 19 deg of the heading
    EXPECT_GT(k.result.min_torso_z_m, 0.25);               // no fall
    EXPECT_EQ(k.motions, "walk kick_stop kick walk");
  }
}

TEST(KickEpisode, AShortPassGoesLessFarThanTheLongKick) {
  const rc3d::test::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const Kick long_kick = kick(dir, KickFoot::kRight, std::nullopt, 4);
  const Kick pass = kick(dir, KickFoot::kRight, 1.0, 4);
  ASSERT_TRUE(pass.result.ball && pass.result.ball->moved_s);
  EXPECT_GT(pass.forward_m, 0.3);
  EXPECT_LT(pass.forward_m, 0.7 * long_kick.forward_m);
  EXPECT_GT(pass.result.min_torso_z_m, 0.25);
}

TEST(KickEpisode, TheLongKickIsTheLiftedKickAndGoesFartherThanTheIkKick) {
  const rc3d::test::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const Kick lifted = kick(dir, KickFoot::kRight, std::nullopt, 5);
  const Kick ik = kick(dir, KickFoot::kRight, std::nullopt, 5,
                       rc3d::agent::KickShape{rc3d::agent::long_kick_params(kType)});
  ASSERT_TRUE(lifted.result.ball && lifted.result.ball->moved_s);
  // The IK kick rolled the ball 2.6-3.1 m from its spot (docs/results/kick.md).
  EXPECT_GT(lifted.forward_m, 3.4);
  EXPECT_GT(lifted.forward_m, ik.forward_m + 0.4);
  EXPECT_GT(lifted.result.min_torso_z_m, 0.25);
  EXPECT_EQ(lifted.motions, "walk kick_stop kick walk");
}

TEST(KickEpisode, AThreeMetrePassIsStillTheIkKick) {
  const rc3d::test::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const Kick pass = kick(dir, KickFoot::kLeft, 3.0, 6);
  rc3d::agent::KickParams ik = rc3d::agent::long_kick_params(kType);
  ik.swing_s = rc3d::agent::pass_swing_s(kType, 3.0);
  const Kick played_ik = kick(dir, KickFoot::kLeft, 3.0, 6, rc3d::agent::KickShape{ik});
  ASSERT_TRUE(pass.result.ball && played_ik.result.ball);
  EXPECT_EQ(pass.result.ball->final_x_m, played_ik.result.ball->final_x_m);  // the same kick
  EXPECT_EQ(pass.result.ball->final_y_m, played_ik.result.ball->final_y_m);
  EXPECT_NEAR(pass.forward_m, 3.0, 0.6);
}

}  // namespace
