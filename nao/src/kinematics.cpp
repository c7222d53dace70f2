#include "rc3d/nao/kinematics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace rc3d::nao {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

Matrix3d rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

Matrix3d rot_axis(const Vector3d& unit_axis, double a) {
  return Eigen::AngleAxisd(a, unit_axis).toRotationMatrix();
}

double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a;
}

/// Angle of a vector in the y-z plane, measured from +y towards +z (rot_x adds to it).
double angle_yz(const Vector3d& v) {
  return std::atan2(v.z(), v.y());
}

/// How far `q` lies outside [lo, hi], rad (0 inside).
double violation(double q, double lo, double hi) {
  return std::max({0.0, lo - q, q - hi});
}

// Numerical noise below this is not reported as a clamp.
constexpr double kLimitTolerance_rad = 1e-9;

}  // namespace

LegGeometry make_leg_geometry(const RobotModel& m) {
  LegGeometry g{};
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int si = side_index(side);
    const JointSpec& yaw_pitch = m.joint(leg_joint_id(side, kLegHipYawPitch));
    g.hip_torso_m[si] = yaw_pitch.anchor_torso_m;
    g.hip_yaw_pitch_axis[si] = yaw_pitch.axis_torso;
    for (int i = 0; i < kLegJointCount; ++i) {
      const JointSpec& j = m.joint(leg_joint_id(side, i));
      g.min_rad[si][i] = j.min_rad;
      g.max_rad[si][i] = j.max_rad;
    }
    // IK relies on this structure of the chain (nao-model.md §3).
    assert((m.joint(leg_joint_id(side, kLegHipRoll)).anchor_torso_m - g.hip_torso_m[si]).norm() <
           1e-12);
    assert((m.joint(leg_joint_id(side, kLegHipPitch)).anchor_torso_m - g.hip_torso_m[si]).norm() <
           1e-12);
    assert(m.joint(leg_joint_id(side, kLegHipRoll)).axis_torso.isApprox(Vector3d::UnitY()));
    assert(m.joint(leg_joint_id(side, kLegHipPitch)).axis_torso.isApprox(Vector3d::UnitX()));
    assert(m.joint(leg_joint_id(side, kLegKneePitch)).axis_torso.isApprox(Vector3d::UnitX()));
    assert(m.joint(leg_joint_id(side, kLegAnklePitch)).axis_torso.isApprox(Vector3d::UnitX()));
    assert(m.joint(leg_joint_id(side, kLegAnkleRoll)).axis_torso.isApprox(Vector3d::UnitY()));
  }

  // Chain vectors from the right leg (the left one is its mirror image).
  const Vector3d hip = m.joint(JointId::kRHipYawPitch).anchor_torso_m;
  const Vector3d knee = m.joint(JointId::kRKneePitch).anchor_torso_m;
  const Vector3d ankle = m.joint(JointId::kRAnklePitch).anchor_torso_m;
  const Vector3d roll = m.joint(JointId::kRAnkleRoll).anchor_torso_m;
  assert(std::abs(knee.x() - hip.x()) < 1e-12 && std::abs(ankle.x() - hip.x()) < 1e-12);
  assert(std::abs(roll.x() - hip.x()) < 1e-12);
  g.knee_from_hip_m = Vector3d(0, knee.y() - hip.y(), knee.z() - hip.z());
  g.ankle_from_knee_m = Vector3d(0, ankle.y() - knee.y(), ankle.z() - knee.z());
  // The pitch axis runs along x at (y_ankle, z_ankle), the roll axis along y at
  // (x_roll, z_roll): their common perpendicular is vertical at (x_roll, y_ankle).
  const Vector3d roll_point(roll.x(), ankle.y(), roll.z());
  g.roll_from_ankle_m = Vector3d(0, 0, roll.z() - ankle.z());

  const BodySpec& foot = m.body(BodyId::kRFoot);
  double y_back = foot.p_torso_m.y() - foot.size_m.y() / 2;
  double y_front = foot.p_torso_m.y() + foot.size_m.y() / 2;
  if (m.has(BodyId::kRToe)) {
    const BodySpec& toe = m.body(BodyId::kRToe);
    y_front = std::max(y_front, toe.p_torso_m.y() + toe.size_m.y() / 2);
  }
  const Vector3d sole_centre(foot.p_torso_m.x(), (y_back + y_front) / 2,
                             foot.p_torso_m.z() - foot.size_m.z() / 2);
  g.sole_from_roll_m = sole_centre - roll_point;
  g.sole_from_foot_body_m = sole_centre - foot.p_torso_m;
  g.sole_length_m = y_front - y_back;
  g.sole_width_m = foot.size_m.x();

  const double a = g.ankle_from_knee_m.norm();
  const double b = g.knee_from_hip_m.norm();
  g.max_hip_to_ankle_m = a + b;
  g.min_hip_to_ankle_m = std::abs(a - b);
  return g;
}

Eigen::Isometry3d leg_fk(const LegGeometry& g, Side side, const LegAngles& q) {
  const int si = side_index(side);
  const Matrix3d R_thigh = rot_axis(g.hip_yaw_pitch_axis[si], q[kLegHipYawPitch]) *
                           rot_y(q[kLegHipRoll]) * rot_x(q[kLegHipPitch]);
  const Vector3d p_knee = g.hip_torso_m[si] + R_thigh * g.knee_from_hip_m;
  const Matrix3d R_shank = R_thigh * rot_x(q[kLegKneePitch]);
  const Vector3d p_ankle = p_knee + R_shank * g.ankle_from_knee_m;
  const Matrix3d R_ankle = R_shank * rot_x(q[kLegAnklePitch]);
  const Vector3d p_roll = p_ankle + R_ankle * g.roll_from_ankle_m;
  const Matrix3d R_foot = R_ankle * rot_y(q[kLegAnkleRoll]);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_foot;
  T.translation() = p_roll + R_foot * g.sole_from_roll_m;
  return T;
}

namespace {

/// One branch of the leg IK: `roll_flip` picks the ankle-roll solution whose
/// hip lies on the negative z side of the ankle (deeply folded legs).
struct IkBranch {
  LegAngles q{};
  double reach_error_m = 0.0;
  double violation_rad = 0.0;
};

IkBranch solve_branch(const LegGeometry& g, int si, const Matrix3d& R, const Vector3d& u,
                      bool roll_flip) {
  IkBranch br;
  LegAngles& q = br.q;
  const double sign = roll_flip ? -1.0 : 1.0;
  q[kLegAnkleRoll] = std::atan2(-sign * u.x(), sign * u.z());
  const Vector3d w(0, u.y(), sign * std::hypot(u.x(), u.z()));
  const Vector3d n = w + g.roll_from_ankle_m;  // = Rx(-q5) m, hip seen from the ankle pitch axis

  // Knee from the hip-ankle distance: |m|^2 = |a|^2 + |b|^2 + 2 a·Rx(-q4) b.
  const Vector3d a = -g.ankle_from_knee_m;
  const Vector3d b = -g.knee_from_hip_m;
  const double dot = a.y() * b.y() + a.z() * b.z();
  const double cross = a.z() * b.y() - a.y() * b.z();
  const double k = std::hypot(dot, cross);
  const double beta = std::atan2(cross, dot);
  double d = (n.squaredNorm() - a.squaredNorm() - b.squaredNorm()) / (2.0 * k);
  if (d > 1.0) {
    br.reach_error_m = n.norm() - g.max_hip_to_ankle_m;
    d = 1.0;
  } else if (d < -1.0) {
    br.reach_error_m = n.norm() - g.min_hip_to_ankle_m;
    d = -1.0;
  }
  q[kLegKneePitch] = -beta - std::acos(d);  // the bent (negative) branch
  const Vector3d m_vec = a + rot_x(-q[kLegKneePitch]) * b;
  q[kLegAnklePitch] = wrap_pi(angle_yz(m_vec) - angle_yz(n));

  // Hip: R_thigh = Rot(axis, q1) Ry(q2) Rx(q3), a Davenport decomposition
  // (axis ⟂ y and y ⟂ x). The thigh x axis v = Rot(axis, q1) Ry(q2) e_x has no y
  // component once rotated back by -q1; q1 and q1 + pi both satisfy that.
  const Matrix3d R_thigh =
      R * rot_y(-q[kLegAnkleRoll]) * rot_x(-(q[kLegKneePitch] + q[kLegAnklePitch]));
  const Vector3d& axis = g.hip_yaw_pitch_axis[si];
  const Vector3d v = R_thigh.col(0);
  const Vector3d axv = axis.cross(v);
  // Thigh x axis along the yaw-pitch axis: any q1 works (outside the roll limits).
  const double q1_first =
      (std::abs(v.y()) < 1e-14 && std::abs(axv.y()) < 1e-14) ? 0.0 : std::atan2(v.y(), axv.y());
  double best = std::numeric_limits<double>::infinity();
  for (double q1 : {q1_first, wrap_pi(q1_first + std::numbers::pi)}) {
    const Matrix3d back = rot_axis(axis, -q1);
    const Vector3d v1 = back * v;
    const double q2 = std::atan2(-v1.z(), v1.x());
    const Matrix3d nrm = rot_y(-q2) * back * R_thigh;
    const double q3 = std::atan2(nrm(2, 1), nrm(1, 1));
    const double score =
        violation(q1, g.min_rad[si][kLegHipYawPitch], g.max_rad[si][kLegHipYawPitch]) +
        violation(q2, g.min_rad[si][kLegHipRoll], g.max_rad[si][kLegHipRoll]) +
        violation(q3, g.min_rad[si][kLegHipPitch], g.max_rad[si][kLegHipPitch]);
    if (score < best) {
      best = score;
      q[kLegHipYawPitch] = q1;
      q[kLegHipRoll] = q2;
      q[kLegHipPitch] = q3;
    }
  }
  for (int i = 0; i < kLegJointCount; ++i)
    br.violation_rad += violation(q[i], g.min_rad[si][i], g.max_rad[si][i]);
  return br;
}

}  // namespace

LegIkResult leg_ik(const LegGeometry& g, Side side, const Eigen::Isometry3d& T_torso_sole) {
  const int si = side_index(side);
  const Matrix3d R = T_torso_sole.linear();
  const Vector3d p = T_torso_sole.translation();

  // Hip centre seen from the ankle roll axis point, in the sole frame:
  //   u = Ry(-q6) [ -roll_from_ankle + Rx(-q5) ( -ankle_from_knee + Rx(-q4) (-knee_from_hip) ) ]
  // The bracket has no x component, so u fixes the ankle roll (up to pi).
  const Vector3d u = R.transpose() * (g.hip_torso_m[si] - p) + g.sole_from_roll_m;
  IkBranch br = solve_branch(g, si, R, u, false);
  if (br.violation_rad > 0.0) {
    const IkBranch flipped = solve_branch(g, si, R, u, true);
    const bool flipped_better =
        std::abs(flipped.reach_error_m) <= std::abs(br.reach_error_m) + 1e-12 &&
        flipped.violation_rad < br.violation_rad;
    if (flipped_better) br = flipped;
  }

  LegIkResult out;
  out.reach_error_m = br.reach_error_m;
  for (int i = 0; i < kLegJointCount; ++i) {
    const double lo = g.min_rad[si][i], hi = g.max_rad[si][i];
    const double qi = br.q[i];
    if (qi < lo - kLimitTolerance_rad) out.below_min_mask |= static_cast<std::uint8_t>(1U << i);
    if (qi > hi + kLimitTolerance_rad) out.above_max_mask |= static_cast<std::uint8_t>(1U << i);
    out.angles[i] = std::clamp(qi, lo, hi);
  }
  if (out.reach_error_m != 0.0) {
    out.status = IkStatus::kOutOfReach;
  } else if (out.below_min_mask != 0 || out.above_max_mask != 0) {
    out.status = IkStatus::kJointLimit;
  }
  return out;
}

BodyPoses body_poses(const RobotModel& m, const JointAngles& q) {
  BodyPoses poses{};
  // Joints are ordered so that every parent body is placed before its children.
  for (int j = 0; j < m.joint_count; ++j) {
    const JointSpec& spec = m.joints[static_cast<std::size_t>(j)];
    const BodyPose& parent = poses[static_cast<std::size_t>(index(spec.parent))];
    BodyPose& child = poses[static_cast<std::size_t>(index(spec.child))];
    child.R_torso_body =
        parent.R_torso_body * rot_axis(spec.axis_torso, q[static_cast<std::size_t>(j)]);
    // The anchor is fixed in both bodies.
    const Vector3d p0_parent = m.body(spec.parent).p_torso_m;
    const Vector3d p0_child = m.body(spec.child).p_torso_m;
    child.p_torso_m = parent.p_torso_m + parent.R_torso_body * (spec.anchor_torso_m - p0_parent) -
                      child.R_torso_body * (spec.anchor_torso_m - p0_child);
  }
  return poses;
}

Eigen::Vector3d com_torso(const RobotModel& m, const BodyPoses& poses) {
  Vector3d sum = Vector3d::Zero();
  double mass = 0.0;
  for (int b = 0; b < m.body_count; ++b) {
    const double mb = m.bodies[static_cast<std::size_t>(b)].mass_kg;
    sum += mb * poses[static_cast<std::size_t>(b)].p_torso_m;
    mass += mb;
  }
  return sum / mass;
}

Eigen::Vector3d com_torso(const RobotModel& m, const JointAngles& q) {
  return com_torso(m, body_poses(m, q));
}

Eigen::Isometry3d sole_pose(const LegGeometry& g, const BodyPoses& poses, Side side) {
  const BodyPose& foot =
      poses[static_cast<std::size_t>(index(side == Side::kLeft ? BodyId::kLFoot : BodyId::kRFoot))];
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = foot.R_torso_body;
  T.translation() = foot.p_torso_m + foot.R_torso_body * g.sole_from_foot_body_m;
  return T;
}

LegAngles leg_angles(const JointAngles& q, Side side) {
  LegAngles leg{};
  for (int i = 0; i < kLegJointCount; ++i)
    leg[static_cast<std::size_t>(i)] = q[static_cast<std::size_t>(index(leg_joint_id(side, i)))];
  return leg;
}

void set_leg_angles(JointAngles& q, Side side, const LegAngles& leg) {
  for (int i = 0; i < kLegJointCount; ++i)
    q[static_cast<std::size_t>(index(leg_joint_id(side, i)))] = leg[static_cast<std::size_t>(i)];
}

}  // namespace rc3d::nao
