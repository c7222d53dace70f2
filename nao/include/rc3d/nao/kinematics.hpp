#pragma once
// Kinematics of the simulated NAO on top of model.hpp: forward kinematics of
// every body (and so the whole-body centre of mass), and forward and analytic
// inverse kinematics of each leg from the torso to the sole.
//
// Frames (rc3d/nao/frames.hpp): every vector in this header is in the torso
// frame T; `T_torso_sole` is the pose of the sole frame S with T's axes at the
// zero pose (its origin is the centre of the bottom face of foot + toe when the
// toe is flat). Units: SI (m, rad).
//
// Joint convention (nao-model.md §1.3): a hinge angle q rotates the child body
// by +q about the joint axis (right-hand rule) relative to its parent, with the
// axis fixed in the parent; at the zero pose every body is parallel to the torso.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rc3d/nao/joints.hpp"
#include "rc3d/nao/model.hpp"

#include <array>
#include <cstdint>

namespace rc3d::nao {

/// Angles of every joint, rad, indexed by index(JointId). Entries of joints a
/// robot type lacks (the toes of types 0-3) are ignored.
using JointAngles = std::array<double, kJointCount>;

/// Angles of one leg, rad, in chain order (see LegJoint).
using LegAngles = std::array<double, kLegJointCount>;

/// Position of a joint inside LegAngles; same order as the JointId block of a side.
enum LegJoint : int {
  kLegHipYawPitch = 0,
  kLegHipRoll = 1,
  kLegHipPitch = 2,
  kLegKneePitch = 3,
  kLegAnklePitch = 4,
  kLegAnkleRoll = 5,
};

/// The JointId of leg joint `i` (0..5) of `side`.
constexpr JointId leg_joint_id(Side side, int i) {
  return joint_at(index(first_leg_joint(side)) + i);
}

constexpr int side_index(Side side) {
  return side == Side::kLeft ? 0 : 1;
}

/// Leg dimensions of one robot type, derived from the model's anchors (nothing
/// retyped). Vectors are torso-frame vectors at the zero pose.
struct LegGeometry {
  /// Hip joint centre (where the three hip axes meet), per side_index().
  std::array<Eigen::Vector3d, 2> hip_torso_m;
  /// Hip yaw-pitch axis per side: right (-1,0,1)/√2, left (-1,0,-1)/√2.
  std::array<Eigen::Vector3d, 2> hip_yaw_pitch_axis;
  /// Hip centre -> knee axis point (lj4 anchor), e.g. (0, 0.005, -0.12) for type 0.
  Eigen::Vector3d knee_from_hip_m;
  /// Knee axis point -> ankle pitch axis point (lj5 anchor), e.g. (0, 0, -0.10).
  Eigen::Vector3d ankle_from_knee_m;
  /// Ankle pitch axis -> ankle roll axis along their common perpendicular, (0, 0, -0.005).
  /// The two ankle axes do not intersect.
  Eigen::Vector3d roll_from_ankle_m;
  /// Point of the ankle roll axis on that perpendicular -> sole centre, e.g. (0, 0.03, -0.045).
  Eigen::Vector3d sole_from_roll_m;
  /// Joint limits, rad, [side_index][LegJoint].
  std::array<std::array<double, kLegJointCount>, 2> min_rad;
  std::array<std::array<double, kLegJointCount>, 2> max_rad;
  /// Sole rectangle (foot + toe): length along y, width along x, m.
  double sole_length_m;
  double sole_width_m;
  /// Sole centre relative to the centre of the foot body, torso axes.
  Eigen::Vector3d sole_from_foot_body_m;
  /// Longest and shortest hip-centre-to-ankle-pitch-axis distance the knee allows, m.
  double max_hip_to_ankle_m;
  double min_hip_to_ankle_m;
};

/// The leg geometry of a model. Asserts the structure IK relies on (parallel
/// pitch axes, hip axes through one point).
LegGeometry make_leg_geometry(const RobotModel& model);

/// Forward kinematics of one leg: T_torso_sole for the six leg angles.
Eigen::Isometry3d leg_fk(const LegGeometry& geometry, Side side, const LegAngles& q);

enum class IkStatus : std::uint8_t {
  kReachable,   ///< exact solution inside every joint limit
  kJointLimit,  ///< exact solution exists but at least one joint was clamped to its limit
  kOutOfReach,  ///< the hip-ankle distance is outside what the knee allows (leg stretched
                ///< or folded as far as it goes, then clamped to limits as well)
};

/// Result of leg_ik. The angles are always inside the joint limits; when they
/// had to be clamped the status says so and the masks say which joint and which end.
struct LegIkResult {
  LegAngles angles{};
  IkStatus status = IkStatus::kReachable;
  std::uint8_t below_min_mask = 0;  ///< bit LegJoint i: the exact angle was below min_rad
  std::uint8_t above_max_mask = 0;  ///< bit LegJoint i: the exact angle was above max_rad
  /// Hip-to-ankle distance beyond the reachable interval, m (0 when reachable;
  /// > 0 too far, < 0 too close).
  double reach_error_m = 0.0;

  bool reachable() const { return status == IkStatus::kReachable; }
  bool clamped(int leg_joint) const {
    return ((below_min_mask | above_max_mask) >> leg_joint) & 1U;
  }
};

/// Analytic inverse kinematics of one leg: the six angles that put the sole at
/// `T_torso_sole`. Handles the 45° hip yaw-pitch axis exactly; each leg is solved
/// with its own hip yaw-pitch angle (the simulator's two lj1 hinges are independent).
/// Knee bent (negative) branch.
LegIkResult leg_ik(const LegGeometry& geometry, Side side, const Eigen::Isometry3d& T_torso_sole);

/// Pose of a body: rotation and position of its centre, torso frame.
struct BodyPose {
  Eigen::Matrix3d R_torso_body = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_torso_m = Eigen::Vector3d::Zero();
};
using BodyPoses = std::array<BodyPose, kBodyCount>;

/// Forward kinematics of every body the type has (others stay identity at the origin).
BodyPoses body_poses(const RobotModel& model, const JointAngles& q);

/// Whole-body centre of mass, torso frame, m.
Eigen::Vector3d com_torso(const RobotModel& model, const JointAngles& q);
/// Same, from poses computed by body_poses.
Eigen::Vector3d com_torso(const RobotModel& model, const BodyPoses& poses);

/// T_torso_sole of one foot from whole-body poses (foot body pose + sole offset).
Eigen::Isometry3d sole_pose(const LegGeometry& geometry, const BodyPoses& poses, Side side);

/// Copy the six angles of one leg out of / into a whole-body vector.
LegAngles leg_angles(const JointAngles& q, Side side);
void set_leg_angles(JointAngles& q, Side side, const LegAngles& leg);

}  // namespace rc3d::nao
