#pragma once
// Private to rc3d_sim_world: the stock server's single-precision arithmetic. SimSpark's
// physics interface takes float, and salt (its maths library) computes in float
// Vector3f / Matrix; simserver-lite reproduces each rounding and each product and sum
// in salt's order, so that its numbers are the stock server's bit for bit.
//
// Where a double -> float -> double round trip must survive, the float goes through a
// volatile: GCC 12's -O2 full redundancy elimination (-ftree-fre) drops such round
// trips otherwise (the ODE trace showed 0.8 where the stock server passes 0.8f).

#include <ode/ode.h>

#include <Eigen/Core>

#include <array>

namespace rc3d::sim::detail {

/// A number as SimSpark hands it to ODE: its physics interface (World, RigidBody,
/// Joint, ContactJointHandler, effectors) takes float, so every parameter and
/// command reaches ODE rounded to single precision.
double as_float(double x);

/// An ODE vector as salt's Vector3f.
inline std::array<float, 3> float_vector(const dReal* v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

/// salt's gDegToRad<float>: float(float(deg) · (π/180)).
double deg_to_rad_float(double deg);

/// HingeJoint::SetAnchor: the rsg's anchor, given relative to the joint's first body
/// (its child), is turned into world coordinates by that body's float world
/// transform (identity rotation at creation): float(body position) + float(local
/// anchor), summed in float.
Eigen::Vector3d float_anchor(const Eigen::Vector3d& body_world_m, const Eigen::Vector3d& local_m);

/// A hinge axis as the rsg writes it and HingeJoint::SetAxis hands it to ODE (which
/// normalises it): components to 4 decimals (the hip yaw-pitch's 1/√2 is 0.7071 in
/// naoleg.rsg; every other axis is a unit vector of the frame), in float.
Eigen::Vector3d rsg_axis(const Eigen::Vector3d& unit);

/// SimSpark's DragController: force −k_lin·v and torque −k_ang·ω, from the body's
/// velocities at the time it runs, in float (Vector3f(velocity) · float(k) · −1).
void add_drag(dBodyID b, double k_lin, double k_ang);

/// SimSpark's SoccerBase::MoveAndRotateAgent (init and beam), with its arithmetic:
/// salt's single-precision Vector3f / Matrix. Every body pose is read into floats,
/// turned by mat = Rz(angle) · R_torso⁻¹ about the torso and written back, so a
/// placement rounds every body position (≈ 5e-7 m at x = −5 m) and rotation to
/// float: the joints of a robot beamed every cycle see that rounding every cycle
/// (which stock recording beam_repeat shows, e.g. when a joint at its stop starts a
/// step just inside or just outside it). The products and sums are in salt's order
/// (Matrix::operator*, Matrix::Rotate) so that the rounding is the same.
class SinglePrecisionMove {
 public:
  using M3 = std::array<std::array<float, 3>, 3>;
  using V3 = std::array<float, 3>;

  /// The move that puts `torso` at `p_new_m` (world frame), turned to `angle_deg`.
  SinglePrecisionMove(dBodyID torso, const Eigen::Vector3d& p_new_m, double angle_deg);
  /// Move one body of the robot: position and rotation written to ODE.
  void apply(dBodyID b) const;

 private:
  V3 agent_pos_{};
  V3 pos_{};
  M3 mat_{};
};

/// A body's salt Matrix (ODE's 3x4 rotation, `pos` as its translation) after
/// InvertRotationMatrix: the transpose, translation −Rotate(pos); every product and sum
/// left to right in float, as salt's Matrix::Rotate and Matrix · Vector3f.
class SaltInverse {
 public:
  SaltInverse(dBodyID body, const std::array<float, 3>& pos);
  /// The perceptors' matrix: ODE's zero padding (R[3], R[7], R[11]) as translation.
  /// It matters for the sign of zero: a frozen robot's ω = +0 prints "0.00".
  static SaltInverse of_rotation(dBodyID body);
  /// Matrix::Rotate: the inverse rotation only.
  std::array<float, 3> rotate(const std::array<float, 3>& v) const;
  /// Matrix · Vector3f: the inverse rotation, then the translation.
  std::array<float, 3> transform(const std::array<float, 3>& v) const;

 private:
  std::array<std::array<float, 3>, 3> inv_{};
  std::array<float, 3> t_{};
};

}  // namespace rc3d::sim::detail
