#pragma once
// Where the camera is and where it looks, from the head joints and the trunk
// orientation, so that what See reports (polar coordinates in the camera frame,
// protocol.md §5.8) becomes positions around the robot.
//
// Frames:
//   camera  the head body frame: origin at the head centre, x = robot's right,
//           y = forward, z = up at the zero pose (nao-model.md §1.1, §5.8)
//   torso   the torso body frame, same axes
//   level   origin at the torso centre, z = world up, x = the robot's heading
//           (the torso's forward axis projected on the ground), y = to its left.
//           A level-frame point turns into a world point by the robot's 2D pose.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rc3d/nao/kinematics.hpp"
#include "rc3d/parser/perception.hpp"

namespace rc3d::agent {

/// A seen polar (distance, theta left of straight ahead, phi above the camera's
/// horizontal plane) as a camera-frame point, m. Inverse of the server's
/// theta = atan2(-x, y), phi = atan2(z, hypot(x, y)).
Eigen::Vector3d camera_point(const parser::Polar& polar);

/// Heading of the torso's forward axis (torso y) in the world, rad, CCW from +x.
double heading_of(const Eigen::Quaterniond& q_world_torso);

struct CameraPose {
  Eigen::Matrix3d R_level_camera = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_level_camera_m = Eigen::Vector3d::Zero();

  /// A seen polar as a level-frame point, m.
  Eigen::Vector3d level_point(const parser::Polar& polar) const {
    return p_level_camera_m + R_level_camera * camera_point(polar);
  }
};

/// The camera in the level frame: head pose by forward kinematics of `q` (the
/// head joints matter, nao::body_poses), tilt from `q_world_torso` (its heading
/// is taken out).
CameraPose camera_pose(const nao::RobotModel& model, const nao::JointAngles& q,
                       const Eigen::Quaterniond& q_world_torso);

}  // namespace rc3d::agent
