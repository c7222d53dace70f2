// Unit tests of rc3d::sim::World with known geometry: vision (protocol.md §4's
// example, §5.8), field-of-view clipping of lines, the noise model (§5.8.5), FRP
// (§5.7), the hinge effector's clamp and limit rule (§6.1), placement (§6.2),
// determinism.

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <thread>
#include <vector>

namespace rc3d::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
using nao::JointId;
using parser::FootSensor;
using parser::Landmark;

WorldParams noise_off() {
  return WorldParams{.vision_noise = false, .seed = 7};
}

const parser::Polar& landmark(const parser::Perception& p, Landmark id) {
  const auto& l = p.vision.landmarks[static_cast<std::size_t>(id)];
  EXPECT_TRUE(l.has_value()) << parser::kLandmarkNames[static_cast<std::size_t>(id)];
  static const parser::Polar kNone{};
  return l ? *l : kNone;
}

void expect_polar(const parser::Polar& p, double d_m, double theta_deg, double phi_deg,
                  double tol_m = 0.006, double tol_deg = 0.006) {
  EXPECT_NEAR(p.distance_m, d_m, tol_m);
  EXPECT_NEAR(p.theta_rad / kDeg, theta_deg, tol_deg);
  EXPECT_NEAR(p.phi_rad / kDeg, phi_deg, tol_deg);
}

/// A robot standing still in the zero pose, camera at 0.54 m, at (x, y) facing yaw.
struct StandingRobot {
  World world;
  RobotId id;
  StandingRobot(WorldParams params, double x, double y, double yaw) : world(params) {
    id = world.add_robot(nao::RobotType::kType0);
    world.set_robot_identity(id, "MyTeam", 2, TeamSide::kLeft);
    // Torso centre at the standing height: camera at 0.385 + 0.155 = 0.54 m.
    world.place_robot(id, x, y,
                      nao::make_robot_model(nao::RobotType::kType0).standing_torso_height_m, yaw);
  }
};

TEST(WorldVision, SeesTheProtocolExampleFromMinusTenFacingPlusX) {
  StandingRobot r(noise_off(), -10, 0, 0);
  parser::Perception p;
  r.world.perceive(r.id, true, p);
  ASSERT_TRUE(p.has_vision);
  // protocol.md §4: noise-free values for a robot at (-10, 0) facing +x, camera at 0.54.
  expect_polar(landmark(p, Landmark::kG1R), 25.02, 2.41, 0.60);
  expect_polar(landmark(p, Landmark::kG2R), 25.02, -2.41, 0.60);
  expect_polar(landmark(p, Landmark::kF1R), 26.93, 21.80, -1.15);
  expect_polar(landmark(p, Landmark::kF2R), 26.93, -21.80, -1.15);
  expect_polar(landmark(p, Landmark::kBall), 10.01, 0.00, -2.85);
  // The left goal and flags are behind the robot.
  for (Landmark l : {Landmark::kG1L, Landmark::kG2L, Landmark::kF1L, Landmark::kF2L})
    EXPECT_FALSE(p.vision.landmarks[static_cast<std::size_t>(l)].has_value());
  // Its own lower arms (arms straight forward), not its head (closer than 0.1 m).
  ASSERT_EQ(p.vision.players.size(), 1u);
  const parser::SeenPlayer& self = p.vision.players[0];
  EXPECT_EQ(self.team, "MyTeam");
  EXPECT_EQ(self.id, 2);
  EXPECT_FALSE(self.parts[static_cast<std::size_t>(parser::BodyPart::kHead)].has_value());
  ASSERT_TRUE(self.parts[static_cast<std::size_t>(parser::BodyPart::kRLowerArm)].has_value());
  ASSERT_TRUE(self.parts[static_cast<std::size_t>(parser::BodyPart::kLLowerArm)].has_value());
  expect_polar(*self.parts[static_cast<std::size_t>(parser::BodyPart::kRLowerArm)], 0.19, -34.99,
               -22.56);
  expect_polar(*self.parts[static_cast<std::size_t>(parser::BodyPart::kLLowerArm)], 0.19, 34.99,
               -22.56);
  // The centre line, fully visible: (14.15, ∓45, -2.19).
  bool centre_line = false;
  for (const auto& l : p.vision.lines)
    if (std::abs(l.begin.distance_m - 14.15) < 0.01 && std::abs(l.end.distance_m - 14.15) < 0.01) {
      centre_line = true;
      expect_polar(l.begin, 14.15, -45.0, -2.19);
      expect_polar(l.end, 14.15, 45.0, -2.19);
    }
  EXPECT_TRUE(centre_line);
}

TEST(WorldVision, RobotsWithoutIdentityAreNotSeen) {
  World world(noise_off());
  const RobotId a = world.add_robot(nao::RobotType::kType0);
  const RobotId b = world.add_robot(nao::RobotType::kType0);
  world.place_robot(a, -10, 0, 0.385, 0);
  world.place_robot(b, -8, 0, 0.385, kPi);  // 2 m in front of a, facing it
  world.set_robot_identity(a, "A", 1, TeamSide::kLeft);
  parser::Perception p;
  world.perceive(a, true, p);
  ASSERT_EQ(p.vision.players.size(), 1u);  // only itself: b has no identity yet
  world.set_robot_identity(b, "B", 5, TeamSide::kRight);
  world.perceive(a, true, p);
  ASSERT_EQ(p.vision.players.size(), 2u);
  const parser::SeenPlayer& other = p.vision.players[1];
  EXPECT_EQ(other.team, "B");
  EXPECT_EQ(other.id, 5);
  // b's head is 2 m straight ahead at the camera's height.
  const auto& head = other.parts[static_cast<std::size_t>(parser::BodyPart::kHead)];
  ASSERT_TRUE(head.has_value());
  expect_polar(*head, 2.0, 0.0, 0.0);
  // b faces a (world -x), so b's right side is world +y: a's left, theta > 0.
  const auto& rarm = other.parts[static_cast<std::size_t>(parser::BodyPart::kRLowerArm)];
  ASSERT_TRUE(rarm.has_value());
  EXPECT_GT(rarm->theta_rad, 0.0);
}

TEST(WorldVision, LinesAreClippedToTheViewCone) {
  StandingRobot r(noise_off(), -10, 0, 0);
  parser::Perception p;
  r.world.perceive(r.id, true, p);
  ASSERT_FALSE(p.vision.lines.empty());
  // The stock perceptor cuts a line in float and carries the cut back onto the line by
  // the law of sines (acosf, sinf), which simserver-lite reproduces operation for
  // operation (the noise-off stock recordings, sim_server_stock_replay_test): a cut end
  // lies within a float rounding of the border, here 0.00056° outside it and 6.5e-5 m
  // from the exact crossing. The print (2 decimals) shows 60.00.
  constexpr double kCutAngle_rad = 0.001 * kDeg;
  constexpr double kCutDistance_m = 1e-4;
  int clipped_at_edge = 0;
  for (const auto& l : p.vision.lines)
    for (const parser::Polar* e : {&l.begin, &l.end}) {
      EXPECT_LE(std::abs(e->theta_rad), 60 * kDeg + kCutAngle_rad);
      EXPECT_LE(std::abs(e->phi_rad), 60 * kDeg + kCutAngle_rad);
      if (std::abs(std::abs(e->theta_rad) - 60 * kDeg) < kCutAngle_rad) ++clipped_at_edge;
    }
  // Both side lines (y = ±10) run out of the view at theta = ±60 (x = -10 + 10/tan 60).
  EXPECT_GE(clipped_at_edge, 2);
  const double x_edge = -10 + 10 / std::tan(60 * kDeg);
  const double d_edge = std::sqrt(std::pow(x_edge + 10, 2) + 100 + 0.54 * 0.54);
  int side_lines = 0;
  for (const auto& l : p.vision.lines)
    for (const parser::Polar* e : {&l.begin, &l.end})
      if (std::abs(e->distance_m - d_edge) < kCutDistance_m) ++side_lines;
  EXPECT_EQ(side_lines, 2);
  // Lines entirely behind (left goal line, left penalty area) are dropped: the
  // visible ones are the centre line, right goal line, 2 side lines, 3 right
  // penalty lines and the circle chords in front (all 10 are ahead of x = -10).
  EXPECT_EQ(p.vision.lines.size(), 1u + 1 + 2 + 3 + 10);
}

TEST(WorldVision, FollowsTheHeadYaw) {
  StandingRobot r(noise_off(), -10, 0, 0);
  parser::Perception before;
  r.world.perceive(r.id, true, before);
  ASSERT_EQ(r.world.set_joint_velocity(r.id, JointId::kHeadYaw, 1.0), JointCommandResult::kApplied);
  for (int i = 0; i < 25; ++i) r.world.step();
  parser::Perception after;
  r.world.perceive(r.id, true, after);
  const double yaw = r.world.joint_angle(r.id, JointId::kHeadYaw);
  ASSERT_NEAR(yaw, 0.5, 0.05);
  // Turning the head left by yaw moves every object right by yaw (the camera sits
  // on the yaw axis); the robot itself barely moves while standing.
  EXPECT_NEAR(landmark(after, Landmark::kG1R).theta_rad,
              landmark(before, Landmark::kG1R).theta_rad - yaw, 0.3 * kDeg);
  EXPECT_NEAR(landmark(after, Landmark::kBall).theta_rad,
              landmark(before, Landmark::kBall).theta_rad - yaw, 0.3 * kDeg);
}

TEST(WorldVision, NoiseHasTheRealServersSpreadAndIsDeterministic) {
  auto sample = [](std::uint64_t seed) {
    StandingRobot r(WorldParams{.vision_noise = true, .seed = seed}, -10, 0, 0);
    std::vector<parser::Polar> g1r;
    parser::Perception p;
    for (int i = 0; i < 2000; ++i) {
      r.world.perceive(r.id, true, p);
      g1r.push_back(landmark(p, Landmark::kG1R));
    }
    return g1r;
  };
  const auto a = sample(11);
  const auto a2 = sample(11);
  const auto b = sample(12);
  ASSERT_EQ(a.size(), a2.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], a2[i]) << i;
  EXPECT_NE(a[0], b[0]);

  auto stats = [](const std::vector<parser::Polar>& v, auto get, double& mean, double& sd) {
    mean = 0;
    for (const auto& p : v) mean += get(p);
    mean /= static_cast<double>(v.size());
    double s = 0;
    for (const auto& p : v) s += (get(p) - mean) * (get(p) - mean);
    sd = std::sqrt(s / static_cast<double>(v.size() - 1));
  };
  double m = 0, sd = 0;
  stats(
      a, [](const parser::Polar& p) { return p.theta_rad / kDeg; }, m, sd);
  EXPECT_NEAR(sd, nao::VisionSpec::kThetaSigma_deg, 0.1 * nao::VisionSpec::kThetaSigma_deg);
  // The calibration offset (≤ 0.0087 m at 25 m) shifts the mean by ≤ 0.02°.
  EXPECT_NEAR(m, 2.41, 0.03);
  stats(
      a, [](const parser::Polar& p) { return p.phi_rad / kDeg; }, m, sd);
  EXPECT_NEAR(sd, nao::VisionSpec::kPhiSigma_deg, 0.1 * nao::VisionSpec::kPhiSigma_deg);
  stats(
      a, [](const parser::Polar& p) { return p.distance_m; }, m, sd);
  EXPECT_NEAR(sd, nao::VisionSpec::kDistanceSigma * 25.02 / 100, 0.1 * 0.0965 * 25.02 / 100);
  EXPECT_NEAR(m, 25.02, 0.015);
}

TEST(WorldFrp, AbsentInTheAirPresentWhenStanding) {
  World world(noise_off());
  const RobotId id = world.add_robot(nao::RobotType::kType0);
  parser::Perception p;
  world.step();
  world.step();  // the first sample after creation reads +g (v_prev = 0)
  world.perceive(id, false, p);
  for (const auto& f : p.foot_pressure) EXPECT_FALSE(f.has_value());
  EXPECT_FALSE(world.ground_truth(id).left_foot.in_contact);
  // Free fall: the accelerometer reads ~0.
  EXPECT_NEAR(p.acc_mps2->z, 0.0, 0.05);

  world.place_robot(id, -3, 0, 0.4, 0);  // away from the ball
  for (int i = 0; i < 60; ++i) world.step();
  world.perceive(id, false, p);
  ASSERT_TRUE(p.frp(FootSensor::kLeftFoot).has_value());
  ASSERT_TRUE(p.frp(FootSensor::kRightFoot).has_value());
  EXPECT_FALSE(p.frp(FootSensor::kLeftToe).has_value());
  const double weight_N = nao::kTotalMass_kg * 9.81;
  const double fz =
      p.frp(FootSensor::kLeftFoot)->force_n.z + p.frp(FootSensor::kRightFoot)->force_n.z;
  EXPECT_NEAR(fz, weight_N, 0.02 * weight_N);
  // Contact point on the sole (foot box 0.02 m high), inside the foot.
  const auto& c = p.frp(FootSensor::kLeftFoot)->point_m;
  EXPECT_NEAR(c.z, -0.01, 0.003);
  EXPECT_LT(std::abs(c.x), 0.04);
  EXPECT_LT(std::abs(c.y), 0.08);
  EXPECT_NEAR(p.acc_mps2->z, 9.81, 0.05);
  const GroundTruth gt = world.ground_truth(id);
  EXPECT_TRUE(gt.left_foot.in_contact && gt.right_foot.in_contact);
  EXPECT_NEAR(gt.left_foot.force_world_N.z() + gt.right_foot.force_world_N.z(), weight_N,
              0.02 * weight_N);
  EXPECT_NEAR(gt.torso.p_world_m.z(), 0.385, 0.005);
  // Zero-pose CoM (nao-model.md §5.2): (0, +0.0163, -0.0788) from the torso centre.
  const Eigen::Vector3d com_torso =
      gt.torso.R_world_body.transpose() * (gt.com_world_m - gt.torso.p_world_m);
  EXPECT_NEAR(com_torso.y(), 0.0163, 0.001);
  EXPECT_NEAR(com_torso.z(), -0.0788, 0.001);
}

TEST(WorldFrp, ToesOfType4HaveTheirOwnSensors) {
  World world(noise_off());
  const RobotId id = world.add_robot(nao::RobotType::kType4);
  world.place_robot(id, -3, 0, 0.4, 0);  // away from the ball
  for (int i = 0; i < 60; ++i) world.step();
  parser::Perception p;
  world.perceive(id, false, p);
  EXPECT_TRUE(p.frp(FootSensor::kLeftToe).has_value());
  EXPECT_TRUE(p.frp(FootSensor::kRightToe).has_value());
  EXPECT_EQ(p.joint_count(), nao::kJointCount);
  EXPECT_TRUE(world.ground_truth(id).left_toe.has_value());
}

TEST(WorldJoints, VelocityIsClampedToTheJointsMaxSpeed) {
  World world(noise_off());
  const RobotId t0 = world.add_robot(nao::RobotType::kType0);
  const RobotId t2 = world.add_robot(nao::RobotType::kType2);
  EXPECT_EQ(world.set_joint_velocity(t0, JointId::kHeadYaw, 10.0), JointCommandResult::kClamped);
  // Commands and limits reach ODE in float, as through SimSpark's interface.
  auto f = [](double x) { return static_cast<double>(static_cast<float>(x)); };
  // The rsg's $MaxAbsJointSpeed: eval($PI * eval(351.77 / 180.0)) through 6-digit text,
  // 6.13955 rad/s (the UT agent commands -6.13955 and gets it; ut_ball's ODE trace).
  EXPECT_EQ(world.joint_target_velocity(t0, JointId::kHeadYaw), f(6.13955));
  EXPECT_EQ(world.set_joint_velocity(t0, JointId::kHeadYaw, -10.0), JointCommandResult::kClamped);
  EXPECT_EQ(world.joint_target_velocity(t0, JointId::kHeadYaw), -f(6.13955));
  EXPECT_EQ(world.set_joint_velocity(t0, JointId::kHeadYaw, 1.5), JointCommandResult::kApplied);
  EXPECT_DOUBLE_EQ(world.joint_target_velocity(t0, JointId::kHeadYaw), 1.5);
  // Type 2 ankles: pitch faster, roll slower (nao-model.md §4).
  const auto& m2 = world.robot_model(t2);
  EXPECT_EQ(world.set_joint_velocity(t2, JointId::kLAnklePitch, 8.0), JointCommandResult::kApplied);
  EXPECT_EQ(world.set_joint_velocity(t2, JointId::kLAnkleRoll, 4.0), JointCommandResult::kClamped);
  EXPECT_DOUBLE_EQ(world.joint_target_velocity(t2, JointId::kLAnkleRoll),
                   f(m2.joint(JointId::kLAnkleRoll).max_speed_radps));
  // No toes on type 0.
  EXPECT_EQ(world.set_joint_velocity(t0, JointId::kLToePitch, 1.0),
            JointCommandResult::kNoSuchJoint);
  EXPECT_EQ(world.set_joint_velocity(RobotId{999}, JointId::kHeadYaw, 1.0),
            JointCommandResult::kNoSuchJoint);
}

TEST(WorldJoints, CommandsAtALimitAreIgnoredAndTheOldVelocityPersists) {
  World world(noise_off());
  const RobotId id = world.add_robot(nao::RobotType::kType0);
  world.place_robot(id, -3, 0, 0.4, 0);  // away from the ball
  const double max_deg = nao::joint_names(JointId::kHeadPitch).max_deg;
  ASSERT_EQ(world.set_joint_velocity(id, JointId::kHeadPitch, 6.0), JointCommandResult::kApplied);
  int steps = 0;
  while (world.joint_angle(id, JointId::kHeadPitch) / kDeg < max_deg && steps < 20) {
    world.step();
    ++steps;
  }
  // 6 rad/s = 6.9 deg per step: the head passes 45 deg on the 7th step.
  ASSERT_GE(world.joint_angle(id, JointId::kHeadPitch) / kDeg, max_deg);
  EXPECT_EQ(steps, 7);
  // At (or over) the limit the command is ignored (0.7.3) and the old 6 rad/s stays.
  EXPECT_EQ(world.set_joint_velocity(id, JointId::kHeadPitch, -1.0),
            JointCommandResult::kIgnoredAtLimit);
  EXPECT_DOUBLE_EQ(world.joint_target_velocity(id, JointId::kHeadPitch), 6.0);
  // The stop (StopERP 0.8, bounce 1) pushes the head back inside the range, where
  // a command is written again.
  int inside_after = 0;
  while (world.joint_angle(id, JointId::kHeadPitch) / kDeg >= max_deg && inside_after < 20) {
    world.step();
    ++inside_after;
  }
  ASSERT_LT(world.joint_angle(id, JointId::kHeadPitch) / kDeg, max_deg) << "stuck over the stop";
  EXPECT_EQ(world.set_joint_velocity(id, JointId::kHeadPitch, -1.0), JointCommandResult::kApplied);
  EXPECT_DOUBLE_EQ(world.joint_target_velocity(id, JointId::kHeadPitch), -1.0);
  // Inside the range a command persists over steps: hj1 integrates 0.5 rad/s.
  EXPECT_EQ(world.set_joint_velocity(id, JointId::kHeadYaw, 0.5), JointCommandResult::kApplied);
  for (int i = 0; i < 10; ++i) world.step();
  EXPECT_DOUBLE_EQ(world.joint_target_velocity(id, JointId::kHeadYaw), 0.5);
  EXPECT_NEAR(world.joint_angle(id, JointId::kHeadYaw), 0.5 * 10 * kStep_s, 0.01);
}

TEST(WorldPlacement, YawConventionAndJointPoseKept) {
  World world(noise_off());
  const RobotId id = world.add_robot(nao::RobotType::kType0);
  // File position: torso at (0, -1, 1.5) facing world +y.
  GroundTruth gt = world.ground_truth(id);
  EXPECT_NEAR(gt.torso.p_world_m.y(), -1.0, 1e-9);
  EXPECT_NEAR(gt.torso.p_world_m.z(), 1.5, 1e-9);
  EXPECT_NEAR(gt.yaw_rad, kPi / 2, 1e-9);

  world.set_joint_velocity(id, JointId::kLShoulderPitch, -3.0);
  for (int i = 0; i < 10; ++i) world.step();
  const double shoulder = world.joint_angle(id, JointId::kLShoulderPitch);
  ASSERT_LT(shoulder, -0.3);

  world.place_robot(id, 3, 4, 0.4, 0.0);
  gt = world.ground_truth(id);
  // Placements compute in float as SimSpark's MoveAndRotateAgent: ~1e-7 relative.
  constexpr double kFloat = 1e-6;
  EXPECT_NEAR(gt.torso.p_world_m.x(), 3, kFloat);
  EXPECT_NEAR(gt.torso.p_world_m.y(), 4, kFloat);
  EXPECT_NEAR(gt.torso.p_world_m.z(), 0.4, kFloat);
  EXPECT_NEAR(gt.yaw_rad, 0.0, kFloat);
  // Facing +x: the torso's forward axis (+y) is world +x, its right (+x) world -y.
  EXPECT_NEAR(gt.torso.R_world_body(0, 1), 1.0, kFloat);
  EXPECT_NEAR(gt.torso.R_world_body(1, 0), -1.0, kFloat);
  EXPECT_NEAR(gt.v_torso_world_mps.norm(), 0.0, 1e-12);
  EXPECT_NEAR(world.joint_angle(id, JointId::kLShoulderPitch), shoulder, 1e-6);
  // The right foot is on the robot's right: world -y when facing +x.
  EXPECT_LT(gt.right_foot.pose.p_world_m.y(), gt.left_foot.pose.p_world_m.y());

  EXPECT_NEAR(world_yaw_from_trainer_move(-90), 0.0, 1e-12);
  EXPECT_NEAR(world_yaw_from_trainer_move(0), kPi / 2, 1e-12);
  EXPECT_NEAR(world_yaw_from_beam(90, TeamSide::kLeft), kPi / 2, 1e-12);
  EXPECT_NEAR(world_yaw_from_beam(0, TeamSide::kRight), kPi, 1e-12);
  EXPECT_NEAR(world_yaw_for_side(TeamSide::kRight), kPi, 1e-12);

  world.translate_robot(id, -1, -2, 0.5);
  gt = world.ground_truth(id);
  EXPECT_NEAR(gt.torso.p_world_m.x(), -1, 1e-9);
  EXPECT_NEAR(gt.yaw_rad, 0.0, kFloat);
}

TEST(WorldPlacement, InitShowsTheAccelerometerSpikeBeamDoesNot) {
  World world(noise_off());
  const RobotId a = world.add_robot(nao::RobotType::kType0);
  const RobotId b = world.add_robot(nao::RobotType::kType0);
  world.place_robot(b, 5, 0, 1.5, 0);  // both fall freely side by side
  // The captures' sequence: created, three steps, init, one step, beam (moving.txt).
  for (int i = 0; i < 3; ++i) world.step();
  world.place_robot(a, -5, 0, 0.4, 0, PlacementTiming::kBeforeAccelerometerSample);
  world.place_robot(b, 5, 0, 0.4, 0, PlacementTiming::kBeforeAccelerometerSample);
  world.step();
  parser::Perception pa, pb;
  world.perceive(a, false, pa);
  // (0 − (−0.392))/0.02 + 9.81 ≈ 29.42: the captures' init spike.
  EXPECT_NEAR(pa.acc_mps2->z, 29.42, 0.05);
  world.place_robot(a, -5, 0, 0.4, 0, PlacementTiming::kBeforeAccelerometerSample);
  world.place_robot(b, 5, 0, 0.4, 0, PlacementTiming::kAfterAccelerometerSample);
  world.step();
  world.perceive(a, false, pa);
  world.perceive(b, false, pb);
  // a: its last sample was taken right after the previous teleport (v = 0), and
  // it is at rest again: 9.81. b: the sample was taken before the beam, from the
  // free-fall step: ≈ 0 (moving.txt message 4: 0.001).
  EXPECT_NEAR(pa.acc_mps2->z, 9.81, 0.05);
  EXPECT_NEAR(pb.acc_mps2->z, 0.0, 0.05);
  world.step();
  world.perceive(b, false, pb);
  EXPECT_NEAR(pb.acc_mps2->z, 9.81, 0.05);  // moving.txt message 5: 9.85 (joints moving)
}

TEST(WorldBall, DropsBouncesAndRestsOnTheGround) {
  World world(noise_off());
  // ball.rsg's position reaches ODE through a float Transform.
  EXPECT_EQ(world.ball().p_world_m.z(), static_cast<double>(static_cast<float>(nao::Ball::kRadius_m)));
  world.place_ball(Eigen::Vector3d(1, 2, 1.0));
  double max_z_after_first_bounce = 0;
  bool bounced = false;
  for (int i = 0; i < 250; ++i) {
    world.step();
    const BallTruth b = world.ball();
    if (b.v_world_mps.z() > 0.5) bounced = true;
    if (bounced) max_z_after_first_bounce = std::max(max_z_after_first_bounce, b.p_world_m.z());
  }
  EXPECT_TRUE(bounced);
  EXPECT_GT(max_z_after_first_bounce, 0.2);  // bounce 0.8 from 1 m
  EXPECT_LT(max_z_after_first_bounce, 1.0);
  EXPECT_NEAR(world.ball().p_world_m.z(), nao::Ball::kRadius_m, 0.003);
  EXPECT_NEAR(world.ball().p_world_m.x(), 1.0, 1e-3);
}

TEST(WorldBall, GoalBackWallBouncesTheBallBack) {
  World world(noise_off());
  world.place_ball(Eigen::Vector3d(14.0, 0, 0.042), Eigen::Vector3d(5, 0, 0));
  double max_x = 0;
  for (int i = 0; i < 100; ++i) {
    world.step();
    max_x = std::max(max_x, world.ball().p_world_m.x());
  }
  EXPECT_GT(max_x, 15.3);                                 // went into the goal
  EXPECT_LT(max_x, 15.56 - nao::Ball::kRadius_m + 0.01);  // stopped by the back wall
  EXPECT_LT(world.ball().v_world_mps.x(), 0.0);           // bounce 0.8: rolls back out
  EXPECT_LT(world.ball().p_world_m.x(), 15.0);
}

TEST(WorldRobots, RemoveKeepsOthersAndNeverReusesIds) {
  World world(noise_off());
  const RobotId a = world.add_robot(nao::RobotType::kType0);
  const RobotId b = world.add_robot(nao::RobotType::kType1);
  world.place_robot(a, -3, 0, 0.4, 0);
  world.place_robot(b, 3, 0, 0.45, 0);
  for (int i = 0; i < 5; ++i) world.step();
  EXPECT_TRUE(world.remove_robot(a));
  EXPECT_FALSE(world.remove_robot(a));
  EXPECT_FALSE(world.has_robot(a));
  ASSERT_EQ(world.robots().size(), 1u);
  for (int i = 0; i < 5; ++i) world.step();
  const RobotId c = world.add_robot(nao::RobotType::kType0);
  EXPECT_NE(c, a);
  EXPECT_NE(c, b);
  EXPECT_EQ(world.robot_type(b), nao::RobotType::kType1);
  parser::Perception p;
  world.perceive(b, true, p);
  EXPECT_EQ(p.joint_count(), nao::kJointCountNoToes);
}

TEST(WorldRobots, TwoRobotsCollideButNotWithThemselves) {
  World world(noise_off());
  const RobotId a = world.add_robot(nao::RobotType::kType0);
  const RobotId b = world.add_robot(nao::RobotType::kType0);
  // b dropped onto a's head: it must come to rest above a's head, not pass through.
  world.place_robot(a, 0, 0, 0.385, 0);
  world.place_robot(b, 0, 0, 0.385 + 0.61 + 0.05, 0);
  for (int i = 0; i < 10; ++i) world.step();
  EXPECT_GT(world.ground_truth(b).torso.p_world_m.z(), 0.385 + 0.3);
  // A robot alone in the zero pose: the overlapping arm/torso boxes do not push
  // each other apart (no self-collision), so it stands still.
  World single(noise_off());
  const RobotId s = single.add_robot(nao::RobotType::kType0);
  single.place_robot(s, 0, 0, 0.385, 0);
  for (int i = 0; i < 50; ++i) single.step();
  for (int j = 0; j < nao::kJointCountNoToes; ++j)
    EXPECT_NEAR(single.joint_angle(s, nao::joint_at(j)), 0.0, 0.01)
        << nao::joint_names(nao::joint_at(j)).perceptor;
}

TEST(WorldDeterminism, SameCallsGiveIdenticalResults) {
  auto run = [] {
    World world(WorldParams{.vision_noise = true, .seed = 3});
    const RobotId id = world.add_robot(nao::RobotType::kType0);
    world.set_robot_identity(id, "T", 1, TeamSide::kLeft);
    world.place_robot(id, -5, 0, 0.4, 0);
    std::vector<double> out;
    parser::Perception p;
    for (int i = 0; i < 200; ++i) {
      world.set_joint_velocity(id, JointId::kLHipPitch, std::sin(i * 0.1));
      world.set_joint_velocity(id, JointId::kRKneePitch, -std::cos(i * 0.07));
      world.step();
      world.perceive(id, i % 3 == 0, p);
      out.push_back(p.acc_mps2->y);
      out.push_back(*p.joint(JointId::kRKneePitch));
      const auto& g1r = p.vision.landmarks[static_cast<std::size_t>(Landmark::kG1R)];
      if (p.has_vision) out.push_back(g1r ? g1r->theta_rad : 1e9);
    }
    return out;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace rc3d::sim

namespace rc3d::sim {
namespace {

TEST(WorldReferee, ZeroPoseHasNoSelfCollisionNorAnArmThroughTheTorsoOnParallelHinges) {
  World world(WorldParams{.vision_noise = false, .seed = 1});
  const RobotId id = world.add_robot(nao::RobotType::kType0);
  world.place_robot(id, -3, 0, 0.4, 0);
  EXPECT_TRUE(world.self_collisions(id).empty());
  EXPECT_TRUE(world.self_collisions(id, 0.0).empty());
  // Right arm hanging down (raj1 -> -89.4 deg), then the elbow flexed inward
  // (raj4 -> 90 deg): the lower arm lies across the torso box, overlapping it by
  // about 0.057 x 0.05 x 0.05 m. The stock test still finds no collision: the lower
  // arm's axes stay nearly parallel to the torso's, and a cross axis of two nearly
  // parallel axes is nearly zero, which separates (stock_boxes_collide).
  world.set_joint_velocity(id, JointId::kRShoulderPitch, -6.0);
  world.set_joint_velocity(id, JointId::kRElbowRoll, 6.0);
  for (int i = 0; i < 13; ++i) world.step();
  world.set_joint_velocity(id, JointId::kRShoulderPitch, 0.0);
  for (int i = 0; i < 5; ++i) world.step();
  ASSERT_NEAR(world.joint_angle(id, JointId::kRShoulderPitch) / kDeg, -89.4, 2.0);
  ASSERT_GT(world.joint_angle(id, JointId::kRElbowRoll) / kDeg, 80.0);
  EXPECT_TRUE(world.self_collisions(id).empty());
}

RefereeBox box(const Eigen::Vector3f& centre, const Eigen::Matrix3f& axes, float half) {
  return RefereeBox{centre, axes, Eigen::Vector3f::Constant(half)};
}

TEST(WorldReferee, StockBoxTestSeparatesOnParallelAxesAndUnnormalisedCrossAxes) {
  const Eigen::Matrix3f I = Eigen::Matrix3f::Identity();
  // Turned 45 deg about z, then 45 deg about x: no axis parallel to the other box's.
  const Eigen::Matrix3f R =
      (Eigen::AngleAxisf(0.785398f, Eigen::Vector3f::UnitX()) *
       Eigen::AngleAxisf(0.785398f, Eigen::Vector3f::UnitZ()))
          .toRotationMatrix();
  const auto a = box(Eigen::Vector3f::Zero(), I, 0.05f);
  // The same centre: every axis overlaps by far more than the tolerance.
  EXPECT_TRUE(stock_boxes_collide(a, box(Eigen::Vector3f::Zero(), R, 0.05f), 0.04f));
  // Two identical, aligned boxes at the same place: the parallel axes give L = 0,
  // and 0 + tol > 0 separates. The stock referee never sees this pair collide.
  EXPECT_FALSE(stock_boxes_collide(a, box(Eigen::Vector3f::Zero(), I, 0.05f), 0.04f));
  // Turned only 20 deg about z and x, concentric: a textbook test with normalised
  // axes finds more than 0.04 m of overlap on every axis, the stock test does not
  // (its short cross axes ask for 0.04 / |L|).
  const Eigen::Matrix3f R20 =
      (Eigen::AngleAxisf(0.349066f, Eigen::Vector3f::UnitX()) *
       Eigen::AngleAxisf(0.349066f, Eigen::Vector3f::UnitZ()))
          .toRotationMatrix();
  EXPECT_FALSE(stock_boxes_collide(a, box(Eigen::Vector3f::Zero(), R20, 0.05f), 0.04f));
  EXPECT_TRUE(stock_boxes_collide(a, box(Eigen::Vector3f::Zero(), R20, 0.05f), 0.0f));
  // Apart along x by 0.1 m: the face axis x separates.
  EXPECT_FALSE(stock_boxes_collide(a, box(Eigen::Vector3f(0.2f, 0, 0), R, 0.05f), 0.04f));
  // A centre offset the tolerance decides: colliding without it, not with it.
  const auto near = box(Eigen::Vector3f(0.07f, 0.0f, 0.0f), R, 0.05f);
  EXPECT_TRUE(stock_boxes_collide(a, near, 0.0f));
  EXPECT_FALSE(stock_boxes_collide(a, near, 0.04f));
}

TEST(WorldReferee, FrozenJointListsFollowTheBoxes) {
  EXPECT_TRUE(self_collision_joints(nao::BodyId::kTorso, nao::RobotType::kType0).empty());
  const auto arm = self_collision_joints(nao::BodyId::kLLowerArm, nao::RobotType::kType0);
  ASSERT_EQ(arm.size(), 4u);
  EXPECT_EQ(arm.front(), JointId::kLShoulderPitch);
  EXPECT_EQ(arm.back(), JointId::kLElbowRoll);
  EXPECT_EQ(self_collision_joints(nao::BodyId::kRShank, nao::RobotType::kType0).size(), 6u);
  const auto leg4 = self_collision_joints(nao::BodyId::kRFoot, nao::RobotType::kType4);
  ASSERT_EQ(leg4.size(), 7u);
  EXPECT_EQ(leg4.back(), JointId::kRToePitch);
}

TEST(WorldReferee, BoundsEncloseTheStandingRobot) {
  World world(WorldParams{.vision_noise = false, .seed = 1});
  const RobotId id = world.add_robot(nao::RobotType::kType0);
  world.place_robot(id, -3, 2, 0.385, 0);
  const Aabb b = world.robot_bounds(id);
  EXPECT_NEAR(b.min_world_m.z(), 0.0, 1e-6);    // sole
  EXPECT_NEAR(b.max_world_m.z(), 0.605, 1e-6);  // top of the head
  // Facing +x: arms reach 0.14 + 0.055 = 0.195 m forward of the torso centre.
  EXPECT_NEAR(b.max_world_m.x(), -3 + 0.195, 1e-6);
  EXPECT_LT(b.min_world_m.y(), 2 - 0.1);
  EXPECT_GT(b.max_world_m.y(), 2 + 0.1);
}

TEST(WorldVision, GroundTruthInSeeIsInTheTeamFrame) {
  World world(WorldParams{.vision_noise = true, .seed = 1, .ground_truth_in_see = true});
  const RobotId left = world.add_robot(nao::RobotType::kType0);
  const RobotId right = world.add_robot(nao::RobotType::kType0);
  world.set_robot_identity(left, "L", 1, TeamSide::kLeft);
  world.set_robot_identity(right, "R", 1, TeamSide::kRight);
  world.place_robot(left, -4, 1, 0.385, 0);
  world.place_robot(right, 4, 1, 0.385, kPi);
  world.place_ball(Eigen::Vector3d(1, 2, 0.042));
  parser::Perception p;
  world.perceive(left, true, p);
  ASSERT_TRUE(p.vision.my_pos_m && p.vision.my_orien_rad && p.vision.ball_pos_m);
  // Placements compute in float as SimSpark's MoveAndRotateAgent: ~1e-7 relative.
  constexpr double kFloat = 1e-6;
  EXPECT_NEAR(p.vision.my_pos_m->x, -4, kFloat);
  EXPECT_NEAR(p.vision.my_pos_m->z, 0.54, kFloat);
  EXPECT_NEAR(*p.vision.my_orien_rad, 0.0, kFloat);
  EXPECT_NEAR(p.vision.ball_pos_m->y, 2, 1e-9);
  world.perceive(right, true, p);
  EXPECT_NEAR(p.vision.my_pos_m->x, -4, kFloat);  // own frame: x and y negated
  EXPECT_NEAR(p.vision.my_pos_m->y, -1, kFloat);
  EXPECT_NEAR(std::abs(*p.vision.my_orien_rad), 0.0, kFloat);  // faces the opponent goal
  EXPECT_NEAR(p.vision.ball_pos_m->x, -1, 1e-9);
  // Off by default (the real NAO model disables it).
  World plain(WorldParams{});
  const RobotId id = plain.add_robot(nao::RobotType::kType0);
  plain.perceive(id, true, p);
  EXPECT_FALSE(p.vision.my_pos_m.has_value());
}

}  // namespace
}  // namespace rc3d::sim

namespace rc3d::sim {
namespace {

TEST(WorldDeterminism, PhysicsThreadsDoNotChangeResults) {
  auto run = [](int threads) {
    World world(WorldParams{.vision_noise = false, .seed = 3, .physics_threads = threads});
    std::vector<RobotId> ids;
    for (int i = 0; i < 4; ++i) {
      ids.push_back(world.add_robot(nao::RobotType::kType0));
      world.place_robot(ids.back(), -10 + 3.0 * i, 2, 0.4, 0);
    }
    std::vector<double> out;
    for (int c = 0; c < 100; ++c) {
      for (std::size_t i = 0; i < ids.size(); ++i)
        world.set_joint_velocity(ids[i], JointId::kLHipPitch,
                                 std::sin(0.1 * c + static_cast<double>(i)));
      world.step();
      for (RobotId id : ids) {
        const GroundTruth gt = world.ground_truth(id);
        out.push_back(gt.torso.p_world_m.x());
        out.push_back(gt.torso.p_world_m.z());
        out.push_back(world.joint_angle(id, JointId::kLHipPitch));
      }
    }
    return out;
  };
  const auto one = run(1);
  EXPECT_EQ(one, run(2));
  EXPECT_EQ(one, run(1));
}

}  // namespace
}  // namespace rc3d::sim

namespace rc3d::sim {
namespace {

TEST(WorldThreads, AWorldBuiltInOneThreadStepsInAnother) {
  World world(WorldParams{.vision_noise = false, .seed = 1});
  const RobotId id = world.add_robot(nao::RobotType::kType0);
  world.place_robot(id, -3, 0, 0.4, 0);
  std::thread t([&] {
    for (int i = 0; i < 30; ++i) world.step();
  });
  t.join();
  parser::Perception p;
  world.perceive(id, false, p);
  EXPECT_TRUE(p.frp(parser::FootSensor::kLeftFoot).has_value());  // collision ran
}

}  // namespace
}  // namespace rc3d::sim

namespace rc3d::sim {
namespace {

class WorldEveryType : public ::testing::TestWithParam<int> {};

TEST_P(WorldEveryType, StandsAfterInitPlacementWithItsWeightOnTheSoles) {
  const auto type = static_cast<nao::RobotType>(GetParam());
  World world(WorldParams{.vision_noise = false, .seed = 1});
  const RobotId id = world.add_robot(type);
  for (int i = 0; i < 3; ++i) world.step();
  // init places every type at z = 0.4: types 1 and 3 start with the soles below
  // the ground (nao-model.md §5.3) and are pushed out by the contacts.
  world.place_robot(id, -3, 0, nao::Placement::kAgentRadius_m, 0);
  for (int i = 0; i < 100; ++i) world.step();
  parser::Perception p;
  world.perceive(id, false, p);
  EXPECT_EQ(p.joint_count(), nao::joint_count(type));
  const GroundTruth gt = world.ground_truth(id);
  EXPECT_NEAR(gt.torso.p_world_m.z(), world.robot_model(id).standing_torso_height_m, 0.003);
  double fz = 0;
  for (const auto& f : p.foot_pressure)
    if (f) fz += f->force_n.z;
  EXPECT_NEAR(fz, nao::kTotalMass_kg * 9.81, 0.02 * nao::kTotalMass_kg * 9.81);
  EXPECT_EQ(p.frp(FootSensor::kLeftToe).has_value(), type == nao::RobotType::kType4);
  EXPECT_NEAR(p.acc_mps2->z, 9.81, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Types, WorldEveryType, ::testing::Range(0, nao::kRobotTypeCount));

}  // namespace
}  // namespace rc3d::sim

namespace rc3d::sim {
namespace {

TEST(WorldBadInput, NonFiniteValuesAreRejectedAndChangeNothing) {
  World world(WorldParams{.vision_noise = false, .seed = 1});
  const RobotId id = world.add_robot(nao::RobotType::kType0);
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(world.set_joint_velocity(id, JointId::kHeadYaw, nan), JointCommandResult::kNotFinite);
  EXPECT_EQ(world.set_joint_velocity(id, JointId::kHeadYaw, inf), JointCommandResult::kNotFinite);
  EXPECT_DOUBLE_EQ(world.joint_target_velocity(id, JointId::kHeadYaw), 0.0);
  EXPECT_FALSE(world.place_robot(id, nan, 0, 0.4, 0));
  EXPECT_FALSE(world.place_robot(id, 0, 0, 0.4, inf));
  EXPECT_FALSE(world.translate_robot(id, 0, inf, 0.4));
  EXPECT_NEAR(world.ground_truth(id).torso.p_world_m.z(), 1.5, 1e-12);
  EXPECT_FALSE(world.place_ball(Eigen::Vector3d(nan, 0, 0)));
  EXPECT_FALSE(world.place_ball(Eigen::Vector3d(1, 0, 0.042), Eigen::Vector3d(0, inf, 0)));
  EXPECT_NEAR(world.ball().p_world_m.x(), 0.0, 1e-12);
  EXPECT_FALSE(world.place_robot(RobotId{12345}, 0, 0, 0.4, 0));
  world.step();
  EXPECT_TRUE(world.ground_truth(id).torso.p_world_m.allFinite());
}

}  // namespace
}  // namespace rc3d::sim

namespace rc3d::sim {
namespace {

TEST(WorldRobots, StepsSinceAddedCountsFromCreation) {
  World world(WorldParams{.vision_noise = false, .seed = 1});
  world.step();
  const RobotId a = world.add_robot(nao::RobotType::kType0);
  EXPECT_EQ(world.steps_since_added(a), 0u);
  world.step();
  const RobotId b = world.add_robot(nao::RobotType::kType0);
  world.step();
  EXPECT_EQ(world.steps_since_added(a), 2u);
  EXPECT_EQ(world.steps_since_added(b), 1u);
  EXPECT_GE(world.steps_since_added(a), World::kStepsBeforeFirstPercept);
  EXPECT_LT(world.steps_since_added(b), World::kStepsBeforeFirstPercept);
}

}  // namespace
}  // namespace rc3d::sim
