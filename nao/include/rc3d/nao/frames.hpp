#pragma once
// Every frame of the project, listed once, with its conventions, and the few
// conversions between them that more than one library needs. Every other
// header names its frames by the letters or words below and points here.
//
// Naming: T_a_b is the pose of frame b expressed in frame a, so
// T_a_b * T_b_c = T_a_c chains with matching inner letters; R_a_b is its
// rotation part; p_a (or p_a_m) is a point given in frame a; v_a a vector.
// Units: m, rad. Angles are counter-clockwise about +z seen from above unless a
// name says otherwise (roll and pitch below).
//
// On the field
//   world  W   the server's field frame (nao-model.md §1.2): origin at the centre
//              spot on the ground, x from the left goal (x = -15 m) to the right
//              one, y to F1L's side, z up. simserver-lite's physics, the ground
//              truth and rc3d/nao/world.hpp (goals, flags, lines) are in it.
//   field  F   the own team frame (protocol.md §7): beam, hear directions and
//              mypos are in it. The same as W for the left team; W turned by 180°
//              about z for the right team, so x always points at the opponent
//              goal. The agent's own pose (x, y, heading) and its localiser are
//              in F; the agent calls it "world".
//   ground G   the walk's odometry frame: on the ground (z = 0 is the sole
//              plane), fixed where the engine was reset: origin at the midpoint
//              of the soles then, x = the robot's forward direction then, y its
//              left, z up. Footsteps, ZMP, CoM and feet of the walk engine are in
//              G; the agent maps G into F with the beam pose.
//
// On the robot (nao-model.md §1.1; at the zero pose every body frame is
// parallel to the torso frame T)
//   torso  T   origin at the torso centre, x = robot's right, y = forward,
//              z = up. GYR and ACC are measured in it; rc3d/nao/model.hpp and
//              kinematics.hpp give every body, anchor and axis in it.
//   body   B   the walk's view of the torso (the agent's "robot frame"): same
//              origin as T, x = forward, y = robot's left, z = up, so
//              p_B = (y, -x, z)_T (to_walk / to_model below). Walk commands
//              (vx, vy, omega) and the trunk's roll and pitch are in B.
//   level  L   origin at the torso centre, z = world up, x = the robot's heading
//              (torso forward axis projected on the ground), y its left. The
//              camera's sightings are in L; a point of L becomes a point of F by
//              the robot's planar pose in F. The walk's legged odometry measures
//              the soles in it.
//   camera K   the head body frame: origin at the head centre, axes of T at the
//              zero pose (x right, y forward = the camera axis, z up). See's polar
//              coordinates are in it (protocol.md §5.8).
//   foot       each foot body (and toe, type 4) frame: origin at the body's box
//              centre, axes of T at the zero pose; FRP's force and centre of
//              pressure are in it.
//   hip    H   origin at the hip joint centre of one leg (where the three hip
//              axes meet), axes parallel to T. Only inside leg IK.
//   ankle  A   origin on the ankle pitch axis of one leg, attached to the shank
//              side. Only inside leg IK.
//   sole   S   fixed to one foot, origin at the centre of the sole rectangle on
//              the ground contact face. In kinematics.hpp its axes are those of
//              T at the zero pose (T_torso_sole); the walk uses the same origin
//              with x along the foot's forward axis, y left. A footstep is the
//              pose of S on the ground, T_G_S, with zero roll and pitch.
//   support Sp the sole frame of the current support foot, projected on the
//              ground (x along the foot's forward axis). The planner's footstep
//              limits A..D are in it.
//   CoM    C   origin at the centre of mass, z vertical (parallel to G's z), x
//              along the torso heading. Active balance rotates the feet about it
//              (paper §2.3, eq. (11)).
//
// Trunk tilt: roll = lean to the robot's right, pitch = lean forward (both rad,
// 0 upright); TrunkTilt below defines both from the world's up direction in T.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace rc3d::nao {

/// R_T_B: body axes (x forward, y left, z up) expressed in the torso frame
/// (x right, y forward, z up). p_T = R_T_B * p_B gives (-y_B, x_B, z_B).
inline Eigen::Matrix3d R_torso_body() {
  Eigen::Matrix3d r;
  r << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return r;
}

/// A sole pose in body axes (T_B_S, both frames x forward) as the model's
/// T_T_S (both frames x right), for leg_ik.
inline Eigen::Isometry3d to_model(const Eigen::Isometry3d& T_body_sole_walk) {
  const Eigen::Matrix3d r = R_torso_body();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = r * T_body_sole_walk.linear() * r.transpose();
  out.translation() = r * T_body_sole_walk.translation();
  return out;
}

/// Inverse of to_model(): the model's T_T_S as T_B_S.
inline Eigen::Isometry3d to_walk(const Eigen::Isometry3d& T_torso_sole_model) {
  const Eigen::Matrix3d r = R_torso_body();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = r.transpose() * T_torso_sole_model.linear() * r;
  out.translation() = r.transpose() * T_torso_sole_model.translation();
  return out;
}

/// A point or vector of the torso frame T in body axes B.
inline Eigen::Vector3d to_walk(const Eigen::Vector3d& p_torso) {
  return Eigen::Vector3d(p_torso.y(), -p_torso.x(), p_torso.z());
}

/// Trunk tilt in body axes, rad.
struct TrunkTilt {
  double roll_rad = 0.0;   ///< lean to the robot's right
  double pitch_rad = 0.0;  ///< lean forward
};

/// The tilt from the world's up direction expressed in T (the orientation
/// filter's estimate, or a normalised accelerometer reading at rest):
/// pitch = atan2(-up.y, up.z), roll = atan2(-up.x, up.z).
inline TrunkTilt tilt_from_up_in_torso(const Eigen::Vector3d& up_torso) {
  return {std::atan2(-up_torso.x(), up_torso.z()), std::atan2(-up_torso.y(), up_torso.z())};
}

/// The rotation of B relative to the yaw-aligned vertical frame L that a tilt
/// describes: lean forward = rotation about B's y (left) axis by +pitch, lean
/// right = rotation about B's x (forward) axis by +roll.
inline Eigen::Matrix3d tilt_rotation(double roll_rad, double pitch_rad) {
  return (Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Heading of the torso's forward axis (T's y) in a z-up frame (F or W), rad,
/// counter-clockwise from that frame's +x.
inline double heading_of(const Eigen::Quaterniond& q_world_torso) {
  const Eigen::Vector3d forward_world = q_world_torso * Eigen::Vector3d::UnitY();
  return std::atan2(forward_world.y(), forward_world.x());
}

}  // namespace rc3d::nao
