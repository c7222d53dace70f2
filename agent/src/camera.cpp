#include "rc3d/agent/camera.hpp"

#include <cmath>

#include "rc3d/nao/frames.hpp"

namespace rc3d::agent {

Eigen::Vector3d camera_point(const parser::Polar& p) {
  const double horizontal = p.distance_m * std::cos(p.phi_rad);
  return {-horizontal * std::sin(p.theta_rad), horizontal * std::cos(p.theta_rad),
          p.distance_m * std::sin(p.phi_rad)};
}

CameraPose camera_pose(const nao::RobotModel& model, const nao::JointAngles& q,
                       const Eigen::Quaterniond& q_world_torso) {
  const nao::BodyPoses poses = nao::body_poses(model, q);
  const nao::BodyPose& head = poses[static_cast<std::size_t>(nao::BodyId::kHead)];
  // Level axes from torso axes: the torso's rotation in the world, then the
  // heading taken out, so level x is the heading and y its left.
  const Eigen::Matrix3d R_level_world =
      Eigen::AngleAxisd(-nao::heading_of(q_world_torso), Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  const Eigen::Matrix3d R_level_torso = R_level_world * q_world_torso.toRotationMatrix();
  CameraPose pose;
  pose.R_level_camera = R_level_torso * head.R_torso_body;
  pose.p_level_camera_m = R_level_torso * head.p_torso_m;
  return pose;
}

}  // namespace rc3d::agent
