// The camera chain: See's polar -> camera point -> level frame, against the
// server's own forward model (simserver-lite's World::see: polar of the
// world point in the head frame).
#include "rc3d/agent/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

TEST(Camera, LevelPointMatchesTheServersViewForAnyPose) {
  const nao::RobotModel model = nao::make_robot_model(nao::RobotType::kType0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    nao::JointAngles q{};
    q[static_cast<std::size_t>(nao::index(nao::JointId::kHeadYaw))] = 1.5 * u(rng);
    q[static_cast<std::size_t>(nao::index(nao::JointId::kHeadPitch))] = 0.6 * u(rng);
    // A tilted torso at some heading and place.
    const double yaw = 3.0 * u(rng);
    const Eigen::Quaterniond q_world_torso =
        Eigen::AngleAxisd(yaw - M_PI / 2, Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d::UnitX()) *
        Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d::UnitY());
    const Eigen::Vector3d torso_world(10 * u(rng), 8 * u(rng), 0.35);
    // The server: camera at the head centre, polar in the head frame.
    const nao::BodyPose head =
        nao::body_poses(model, q)[static_cast<std::size_t>(nao::BodyId::kHead)];
    const Eigen::Matrix3d R_world_head = q_world_torso.toRotationMatrix() * head.R_torso_body;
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
