#pragma once
// Where the camera is and where it looks, from the head joints and the trunk
// orientation, so that what See reports (polar coordinates in the camera frame,
// protocol.md §5.8) becomes positions around the robot.
//
// Frames (rc3d/nao/frames.hpp): camera K (the head body frame), torso T and
// level L (torso centre, z up, x along the heading); a level-frame point turns
// into a field point by the robot's planar pose.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rc3d/nao/kinematics.hpp"
#include "rc3d/parser/perception.hpp"

namespace rc3d::agent {

/// A seen polar (distance, theta left of straight ahead, phi above the camera's
/// horizontal plane) as a camera-frame point, m. Inverse of the server's
/// theta = atan2(-x, y), phi = atan2(z, hypot(x, y)).
Eigen::Vector3d camera_point(const parser::Polar& polar);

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
