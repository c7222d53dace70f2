#pragma once
// Every frame the walk engine uses, listed once, and the one place where the
// walk's x-forward convention meets the NAO model's x-right torso frame.
//
// Naming: T_a_b is the pose of frame b expressed in frame a, so
// T_a_b * T_b_c = T_a_c chains with matching inner letters; p_a is a point in
// frame a; R_a_b is the rotation part of T_a_b. Units: m, rad.
//
//   field   F  origin at the centre spot on the ground, x towards the opponent
//              goal, y left, z up (nao-model.md §1.2). The engine never uses it;
//              the agent maps the walk's odometry into it.
//   ground  G  the walk's odometry frame: on the ground plane (z = 0 is the sole
//              plane), fixed where the engine was reset, x = the robot's forward
//              direction at reset, y = its left, z up. Footsteps, ZMP, CoM and
//              feet of the engine are in G.
//   body   B   at the torso centre, x forward, y left, z up, rigidly attached
//              to the torso. The walk's view of the torso.
//   torso  T   the NAO model's torso frame: same origin as B, x = robot's right,
//              y forward, z up (nao-model.md §1.1). Used by rc3d_nao (model,
//              kinematics) and by the joint angles. B and T differ only by a
//              rotation of 90° about z; to_model()/to_walk() convert.
//   hip    H   origin at the hip joint centre of one leg (where the three hip
//              axes meet), axes parallel to T. Only used inside leg IK.
//   ankle  A   origin on the ankle pitch axis of one leg, attached to the
//              shank side; only used inside leg IK.
//   sole   S   fixed to one foot, origin at the centre of the sole rectangle on
//              the ground contact face. In rc3d_nao its axes are parallel to T
//              at the zero pose; the walk uses the same origin with x forward,
//              y left (the foot's own forward axis). A footstep is the pose of
//              S on the ground, T_G_S, with zero roll and pitch.
//   support Sp the sole frame of the current support foot, projected on the
//              ground (x along the foot's forward axis). Footstep limits A..D
//              of the planner are expressed in it.
//   CoM    C   origin at the centre of mass, z vertical (parallel to G's z),
//              x along the torso heading. Active balance rotates the feet about
//              this frame (paper §2.3, eq. (11)).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace rc3d::walk {

/// R_T_B: walk body axes (x forward, y left, z up) expressed in the model torso
/// frame (x right, y forward, z up). p_T = R_T_B * p_B gives (-y_B, x_B, z_B).
inline Eigen::Matrix3d R_torso_body() {
  Eigen::Matrix3d r;
  r << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return r;
}

/// Converts a sole pose from the walk's convention (T_B_S, both frames x
/// forward) to the model's (T_T_S, both frames x right), for rc3d::nao::leg_ik.
inline Eigen::Isometry3d to_model(const Eigen::Isometry3d& T_body_sole_walk) {
  const Eigen::Matrix3d r = R_torso_body();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = r * T_body_sole_walk.linear() * r.transpose();
  out.translation() = r * T_body_sole_walk.translation();
  return out;
}

/// Inverse of to_model(): model T_T_S to the walk's T_B_S.
inline Eigen::Isometry3d to_walk(const Eigen::Isometry3d& T_torso_sole_model) {
  const Eigen::Matrix3d r = R_torso_body();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = r.transpose() * T_torso_sole_model.linear() * r;
  out.translation() = r.transpose() * T_torso_sole_model.translation();
  return out;
}

/// A point or vector of the model torso frame in walk body axes.
inline Eigen::Vector3d to_walk(const Eigen::Vector3d& p_torso) {
  return Eigen::Vector3d(p_torso.y(), -p_torso.x(), p_torso.z());
}

/// Trunk tilt as the agent's orientation filter reports it.
struct TrunkTilt {
  double roll_rad = 0.0;   ///< lean to the robot's right, rad
  double pitch_rad = 0.0;  ///< lean forward, rad
};

/// Tilt from the world up direction expressed in the model torso frame (for
/// example a normalised accelerometer reading at rest). Same definition as the
/// agent's filter: pitch = atan2(-up.y, up.z), roll = atan2(-up.x, up.z).
inline TrunkTilt tilt_from_up_in_torso(const Eigen::Vector3d& up_torso) {
  return {std::atan2(-up_torso.x(), up_torso.z()), std::atan2(-up_torso.y(), up_torso.z())};
}

/// The rotation of the body B relative to a yaw-aligned vertical frame that the
/// tilt describes: lean forward = rotation about B's y (left) axis by +pitch,
/// lean right = rotation about B's x (forward) axis by +roll.
inline Eigen::Matrix3d tilt_rotation(double roll_rad, double pitch_rad) {
  return (Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace rc3d::walk
