#pragma once
// Frames the agent uses, listed once.
//
//   torso  - the torso body frame of the wire (protocol.md §5.1, nao-model.md §1.1):
//            x = robot's right, y = forward, z = up. GYR and ACC are in this frame.
//   robot  - the walk's frame, attached to the torso's projection on the ground:
//            x = forward, y = robot's left, z = up ((x, y, z)_robot = (y, -x, z)_torso).
//            Walk commands (vx, vy, ω) and roll/pitch are in this frame.
//   world  - the agent's field frame = the own team frame of beam (protocol.md §7):
//            origin at the centre spot, x towards the opponent goal, z up.
//            The orientation filter's R_world_torso maps torso vectors into it.

#include <Eigen/Core>

namespace rc3d::agent {

/// Torso-frame vector -> robot frame (x forward, y left, z up).
inline Eigen::Vector3d robot_from_torso(const Eigen::Vector3d& v_torso) {
  return {v_torso.y(), -v_torso.x(), v_torso.z()};
}

/// Robot-frame vector -> torso frame.
inline Eigen::Vector3d torso_from_robot(const Eigen::Vector3d& v_robot) {
  return {-v_robot.y(), v_robot.x(), v_robot.z()};
}

}  // namespace rc3d::agent
