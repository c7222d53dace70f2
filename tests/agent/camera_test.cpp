// The camera chain: See's polar -> camera point -> level frame. Checked against
// an independent forward model: the head pose worked out by hand from the joint
// table of docs/nao-model.md (§2, §3), not nao::body_poses, and the polar the
// server computes (protocol.md §5.8: the world point in the head frame).
#include "rc3d/agent/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rc3d/nao/frames.hpp"

namespace rc3d::agent {
namespace {

/// The server's polar of a camera-frame point (simserver-lite world.cpp).
parser::Polar server_polar(const Eigen::Vector3d& p) {
  parser::Polar pol;
  pol.distance_m = p.norm();
  pol.theta_rad = std::atan2(-p.x(), p.y());
  pol.phi_rad = std::atan2(p.z(), std::hypot(p.x(), p.y()));
  return pol;
}

/// The head (camera) pose in the torso frame, by hand from nao-model.md: hj1
/// turns the neck about the torso's z axis through (0, 0, 0.09); hj2 turns the
/// head about the neck's x axis through (0, 0, 0.15); the head centre (the
/// camera) is (0, 0, 0.155) at the zero pose, 5 mm above hj2. hj1's rotation
/// leaves hj2's anchor on the z axis, so
///   R_torso_head = Rz(yaw) · Rx(pitch),
///   p_torso_head = (0, 0, 0.15) + Rz(yaw) · Rx(pitch) · (0, 0, 0.005)
///                = (0.005 sin(yaw) sin(pitch), -0.005 cos(yaw) sin(pitch),
///                   0.15 + 0.005 cos(pitch)).
struct HeadPose {
  Eigen::Matrix3d R_torso_head;
  Eigen::Vector3d p_torso_m;
};
HeadPose head_by_hand(double yaw_rad, double pitch_rad) {
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  HeadPose h;
  h.R_torso_head << cy, -sy * cp, sy * sp,  //
      sy, cy * cp, -cy * sp,                //
      0, sp, cp;
  h.p_torso_m = {0.005 * sy * sp, -0.005 * cy * sp, 0.15 + 0.005 * cp};
  return h;
}

nao::JointAngles head_joints(double yaw_rad, double pitch_rad) {
  nao::JointAngles q{};
  q[static_cast<std::size_t>(nao::index(nao::JointId::kHeadYaw))] = yaw_rad;
  q[static_cast<std::size_t>(nao::index(nao::JointId::kHeadPitch))] = pitch_rad;
  return q;
}

TEST(Camera, CameraPointInvertsTheServersPolar) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-20, 20);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng) / 10);
    EXPECT_LT((camera_point(server_polar(p)) - p).norm(), 1e-9) << p.transpose();
  }
  // Conventions of protocol.md §5.8: straight ahead is +y, theta > 0 is to the left (-x).
  EXPECT_NEAR(camera_point({2.0, 0.0, 0.0}).y(), 2.0, 1e-12);
  EXPECT_LT(camera_point({2.0, 0.3, 0.0}).x(), 0.0);
  EXPECT_GT(camera_point({2.0, 0.0, 0.2}).z(), 0.0);
}

TEST(Camera, HeadingIsTheTorsoForwardAxis) {
  // Torso forward (+y) along world +x: heading 0. Rotating by a about z turns it.
  const Eigen::Quaterniond facing_x(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(nao::heading_of(facing_x), 0.0, 1e-12);
  const Eigen::Quaterniond turned = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * facing_x;
  EXPECT_NEAR(nao::heading_of(turned), 0.7, 1e-12);
}

TEST(Camera, StraightAheadAtTheZeroPoseIsAlongTheHeadingAtHeadHeight) {
  const nao::RobotModel model = nao::make_robot_model(nao::RobotType::kType0);
  nao::JointAngles q{};
  const Eigen::Quaterniond facing(Eigen::AngleAxisd(0.4 - M_PI / 2, Eigen::Vector3d::UnitZ()));
  const CameraPose cam = camera_pose(model, q, facing);
  // The head centre is 0.155 m above the torso centre (nao-model.md §2; hj2's
  // anchor is 5 mm below it, which at zero pitch changes nothing).
  EXPECT_NEAR(cam.p_level_camera_m.z(), 0.155, 1e-9);
  EXPECT_NEAR(cam.p_level_camera_m.head<2>().norm(), 0.0, 1e-9);
  const Eigen::Vector3d ahead = cam.level_point({5.0, 0.0, 0.0});
  EXPECT_NEAR(ahead.x(), 5.0, 1e-9);
  EXPECT_NEAR(ahead.y(), 0.0, 1e-9);
  // Head yaw to the left turns the same polar to the left by that angle.
  q[static_cast<std::size_t>(nao::index(nao::JointId::kHeadYaw))] = 0.5;
  const Eigen::Vector3d left = camera_pose(model, q, facing).level_point({5.0, 0.0, 0.0});
  EXPECT_NEAR(std::atan2(left.y(), left.x()), 0.5, 1e-3);
}

TEST(Camera, HeadPosesWorkedOutByHand) {
  // Upright, facing the field's +x: level = (torso y, -torso x, torso z).
  const nao::RobotModel model = nao::make_robot_model(nao::RobotType::kType0);
  const Eigen::Quaterniond facing_x(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()));
  struct Case {
    double yaw_rad, pitch_rad;
    Eigen::Vector3d p_level_m;  ///< camera position
    Eigen::Vector3d axis_level;  ///< where straight ahead looks
  };
  const Case cases[] = {
      // Zero pose: 0.155 m above the torso centre, looking along the heading.
      {0.0, 0.0, {0.0, 0.0, 0.155}, {1.0, 0.0, 0.0}},
      // Head turned 90° left and pitched 45° up: the head centre swings 5 mm·sin 45°
      // to the right of hj2 (the pitch tips it backwards, the yaw turns backwards
      // into right) and drops to 0.15 + 5 mm·cos 45°; it looks left and up.
      {M_PI / 2, M_PI / 4, {0.0, -0.0035355339, 0.1535355339}, {0.0, M_SQRT1_2, M_SQRT1_2}},
      // Pitched 0.5 rad down: the head centre moves 5 mm·sin 0.5 forward.
      {0.0, -0.5, {0.0023971277, 0.0, 0.1543879128}, {0.8775825619, 0.0, -0.4794255386}},
  };
  for (const Case& c : cases) {
    const CameraPose cam = camera_pose(model, head_joints(c.yaw_rad, c.pitch_rad), facing_x);
    EXPECT_LT((cam.p_level_camera_m - c.p_level_m).norm(), 1e-9) << c.yaw_rad << " " << c.pitch_rad;
    EXPECT_LT((cam.R_level_camera * Eigen::Vector3d::UnitY() - c.axis_level).norm(), 1e-9)
        << c.yaw_rad << " " << c.pitch_rad;
    // The same with the hand model of head_by_hand, in torso axes.
    const HeadPose h = head_by_hand(c.yaw_rad, c.pitch_rad);
    EXPECT_LT((nao::to_walk(h.p_torso_m) - c.p_level_m).norm(), 1e-9);
  }
}

TEST(Camera, LevelPointMatchesTheServersViewForAnyPose) {
  const nao::RobotModel model = nao::make_robot_model(nao::RobotType::kType0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    const double head_yaw = 1.5 * u(rng), head_pitch = 0.6 * u(rng);
    nao::JointAngles q = head_joints(head_yaw, head_pitch);
    // Arms and legs anywhere: they do not carry the camera.
    for (int j = 2; j < model.joint_count; ++j) q[static_cast<std::size_t>(j)] = u(rng);
    // A tilted torso at some heading and place.
    const double yaw = 3.0 * u(rng);
    const Eigen::Quaterniond q_world_torso =
        Eigen::AngleAxisd(yaw - M_PI / 2, Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d::UnitX()) *
        Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d::UnitY());
    const Eigen::Vector3d torso_world(10 * u(rng), 8 * u(rng), 0.35);
    // The server: camera at the head centre, polar in the head frame.
    const HeadPose head = head_by_hand(head_yaw, head_pitch);
    const Eigen::Matrix3d R_world_head = q_world_torso.toRotationMatrix() * head.R_torso_head;
    const Eigen::Vector3d cam_world = torso_world + q_world_torso * head.p_torso_m;
    const Eigen::Vector3d landmark(15, 1.05, 0.8);
    const parser::Polar seen = server_polar(R_world_head.transpose() * (landmark - cam_world));
    // The agent: the same point, relative to the torso, in the level frame.
    const Eigen::Vector3d expected =
        Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()) * (landmark - torso_world);
    const Eigen::Vector3d got = camera_pose(model, q, q_world_torso).level_point(seen);
    EXPECT_LT((got - expected).norm(), 1e-9) << i;
  }
}

}  // namespace
}  // namespace rc3d::agent
