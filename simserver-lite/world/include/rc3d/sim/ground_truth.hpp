#pragma once
// What the World tells the game layer, the scenario runner, the referee and the monitor
// about the physics, never sent to agents: poses, a robot's ground truth, the ball, and
// boxes in the world frame (nao-model.md §1.2). Included by rc3d/sim/world.hpp.
//
// Frames (rc3d/nao/frames.hpp): world is the world frame W (x towards the right goal);
// a body frame has the torso frame's axes at the zero pose (x = the robot's right,
// y = forward, z = up).

#include <Eigen/Core>

#include <optional>

namespace rc3d::sim {

/// A rigid pose in the world frame.
struct Pose {
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();         ///< body centre, world frame, m
  Eigen::Matrix3d R_world_body = Eigen::Matrix3d::Identity();  ///< body axes in world frame
};

/// Ground truth of one foot (or toe) body.
struct FootTruth {
  Pose pose;                ///< foot (toe) body centre and axes
  bool in_contact = false;  ///< had at least one contact joint in the last step
  /// Sum of the contact forces acting on the foot in the last step, world frame, N
  /// (zero when not in contact).
  Eigen::Vector3d force_world_N = Eigen::Vector3d::Zero();
};

/// Ground truth of one robot, after the last step() (for the scenario runner,
/// the referee and the --log file; never sent to agents).
struct GroundTruth {
  double time_s = 0;  ///< simulated time of the world (step count · 0.02), s
  Pose torso;         ///< torso centre and axes
  Eigen::Vector3d v_torso_world_mps = Eigen::Vector3d::Zero();  ///< torso linear velocity
  Eigen::Vector3d com_world_m = Eigen::Vector3d::Zero();        ///< whole-body centre of mass
  /// Heading of the torso forward axis (torso +y) projected on the ground, in the
  /// yaw convention of rc3d/sim/placement.hpp (0 = world +x, CCW positive), rad.
  double yaw_rad = 0;
  FootTruth left_foot;
  FootTruth right_foot;
  std::optional<FootTruth> left_toe;                       ///< type 4 only
  std::optional<FootTruth> right_toe;                      ///< type 4 only
  Eigen::Vector3d ball_world_m = Eigen::Vector3d::Zero();  ///< ball centre
};

/// State of the ball after the last step().
struct BallTruth {
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_world_mps = Eigen::Vector3d::Zero();
};

/// An axis-aligned box in the world frame.
struct Aabb {
  Eigen::Vector3d min_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_world_m = Eigen::Vector3d::Zero();
};

}  // namespace rc3d::sim
