#include "rc3d/nao/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace rc3d::nao {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kDeg = std::numbers::pi / 180.0;

RobotModel model_of(int type) {
  return make_robot_model(*robot_type_from_int(type));
}

double rotation_error_rad(const Matrix3d& a, const Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

Matrix3d rpy(double roll_about_y, double pitch_about_x, double yaw_about_z) {
  // Torso-frame axes: y forward (roll), x right (pitch), z up (yaw).
  return (Eigen::AngleAxisd(yaw_about_z, Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_about_x, Vector3d::UnitX()) *
          Eigen::AngleAxisd(roll_about_y, Vector3d::UnitY()))
      .toRotationMatrix();
}

LegAngles random_leg_angles(const LegGeometry& g, Side side, std::mt19937& rng, double shrink) {
  LegAngles q{};
  const int si = side_index(side);
  for (int i = 0; i < kLegJointCount; ++i) {
    const double lo = g.min_rad[si][i], hi = g.max_rad[si][i];
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo) * shrink;
    q[i] = std::uniform_real_distribution<double>(mid - half, mid + half)(rng);
  }
  return q;
}

TEST(NaoKinematics, ZeroPoseBodyPosesAreTheModelPositions) {
  for (int t = 0; t < kRobotTypeCount; ++t) {
    const RobotModel m = model_of(t);
    const BodyPoses poses = body_poses(m, JointAngles{});
    for (int b = 0; b < m.body_count; ++b) {
      EXPECT_TRUE(poses[b].p_torso_m.isApprox(m.bodies[b].p_torso_m, 1e-12) ||
                  (poses[b].p_torso_m - m.bodies[b].p_torso_m).norm() < 1e-12)
          << "type " << t << " body " << m.bodies[b].name;
      EXPECT_TRUE(poses[b].R_torso_body.isIdentity(1e-12));
    }
  }
}

TEST(NaoKinematics, ZeroPoseSoleIsUnderTheFootCentre) {
  for (int t = 0; t < kRobotTypeCount; ++t) {
    const RobotModel m = model_of(t);
    const LegGeometry g = make_leg_geometry(m);
    for (Side side : {Side::kLeft, Side::kRight}) {
      const Isometry3d T = leg_fk(g, side, LegAngles{});
      EXPECT_NEAR(T.translation().x(), side_sign(side) * m.hip_offset_x_m, 1e-12);
      // Feet span y = -0.055 .. 0.105 for every type (nao-model.md §2, §4.1).
      EXPECT_NEAR(T.translation().y(), 0.025, 1e-12) << "type " << t;
      EXPECT_NEAR(T.translation().z(), -m.standing_torso_height_m, 1e-12);
      EXPECT_TRUE(T.linear().isIdentity(1e-12));
    }
    EXPECT_NEAR(g.sole_length_m, 0.16, 1e-12);
    EXPECT_NEAR(g.sole_width_m, 0.08, 1e-12);
  }
}

TEST(NaoKinematics, PositiveAnglesMoveTheWayTheModelDocumentSays) {
  // nao-model.md §3.1, checked on the right leg and arm through whole-body FK.
  const RobotModel m = model_of(0);
  const LegGeometry g = make_leg_geometry(m);
  const Vector3d sole0 = leg_fk(g, Side::kRight, LegAngles{}).translation();
  auto sole_with = [&](int joint, double angle) {
    LegAngles q{};
    q[joint] = angle;
    return leg_fk(g, Side::kRight, q);
  };
  EXPECT_GT(sole_with(kLegHipPitch, 0.3).translation().y(), sole0.y() + 0.05);    // thigh forward
  EXPECT_LT(sole_with(kLegKneePitch, -0.3).translation().y(), sole0.y() - 0.02);  // shank back
  EXPECT_LT(sole_with(kLegHipRoll, 0.2).translation().x(), sole0.x() - 0.03);     // to the left
  // Ankle pitch +: toes up, i.e. the sole's forward axis gains +z.
  EXPECT_GT((sole_with(kLegAnklePitch, 0.2).linear() * Vector3d::UnitY()).z(), 0.15);
  // Hip yaw-pitch -: toes outward (right foot's forward axis turns to +x, right).
  EXPECT_GT((sole_with(kLegHipYawPitch, -0.3).linear() * Vector3d::UnitY()).x(), 0.1);
  LegAngles ql{};
  ql[kLegHipYawPitch] = -0.3;
  EXPECT_LT((leg_fk(g, Side::kLeft, ql).linear() * Vector3d::UnitY()).x(), -0.1);
  // Shoulder pitch -90°: the arm hangs down; lower-arm centre = shoulder + Rx(-90°)(0, 0.14,
  // 0.009).
  JointAngles q{};
  q[index(JointId::kRShoulderPitch)] = -std::numbers::pi / 2;
  const BodyPoses poses = body_poses(m, q);
  EXPECT_TRUE((poses[index(BodyId::kRLowerArm)].p_torso_m - Vector3d(0.098, 0.009, -0.065)).norm() <
              1e-12);
}

TEST(NaoKinematics, LegFkAgreesWithWholeBodyFk) {
  std::mt19937 rng(7);
  for (int t = 0; t < kRobotTypeCount; ++t) {
    const RobotModel m = model_of(t);
    const LegGeometry g = make_leg_geometry(m);
    for (int n = 0; n < 200; ++n) {
      JointAngles q{};
      const LegAngles ql = random_leg_angles(g, Side::kLeft, rng, 1.0);
      const LegAngles qr = random_leg_angles(g, Side::kRight, rng, 1.0);
      set_leg_angles(q, Side::kLeft, ql);
      set_leg_angles(q, Side::kRight, qr);
      const BodyPoses poses = body_poses(m, q);
      for (Side side : {Side::kLeft, Side::kRight}) {
        const Isometry3d a = leg_fk(g, side, side == Side::kLeft ? ql : qr);
        const Isometry3d b = sole_pose(g, poses, side);
        ASSERT_LT((a.translation() - b.translation()).norm(), 1e-12) << "type " << t;
        ASSERT_LT(rotation_error_rad(a.linear(), b.linear()), 1e-12);
      }
    }
  }
}

TEST(NaoKinematics, IkOfFkReturnsTheSameAngles) {
  // Targets made by FK from angles well inside the limits are reachable by
  // construction; IK must report so and give back the same angles.
  std::mt19937 rng(11);
  for (int t = 0; t < kRobotTypeCount; ++t) {
    const LegGeometry g = make_leg_geometry(model_of(t));
    for (Side side : {Side::kLeft, Side::kRight}) {
      for (int n = 0; n < 2000; ++n) {
        LegAngles q = random_leg_angles(g, side, rng, 0.9);
        q[kLegKneePitch] = std::min(q[kLegKneePitch], -0.1);  // bent branch
        const Isometry3d target = leg_fk(g, side, q);
        const LegIkResult r = leg_ik(g, side, target);
        ASSERT_EQ(r.status, IkStatus::kReachable) << "type " << t << " n " << n;
        for (int i = 0; i < kLegJointCount; ++i) ASSERT_NEAR(r.angles[i], q[i], 1e-7) << i;
      }
    }
  }
}

TEST(NaoKinematics, IkThenFkReturnsTheTargetOverAWalkingGrid) {
  // A grid of sole poses relative to the hip that a walk needs: torso 0.035 to
  // 0.07 m lower than standing straight, feet 0.05 m back to 0.08 m forward,
  // 0.01 m in to 0.06 m out, toes out 3° to 20°, sole tilted ±5° in roll and
  // pitch together. The hip yaw-pitch range [-90°, 1°] allows no toe-in (and
  // roll with pitch has a small yaw), hence toes out by at least 3°.
  int checked = 0;
  for (int t = 0; t < kRobotTypeCount; ++t) {
    const RobotModel m = model_of(t);
    const LegGeometry g = make_leg_geometry(m);
    for (Side side : {Side::kLeft, Side::kRight}) {
      const double s = side_sign(side);
      const Vector3d hip = g.hip_torso_m[side_index(side)];
      for (double drop : {0.035, 0.05, 0.07})
        for (double fwd : {-0.05, -0.025, 0.0, 0.04, 0.08})
          for (double out : {-0.01, 0.0, 0.03, 0.06})
            for (double toes_out_deg : {3.0, 10.0, 20.0})
              for (double tilt_deg : {-5.0, 0.0, 5.0}) {
                Isometry3d target = Isometry3d::Identity();
                target.translation() =
                    Vector3d(hip.x() + s * out, 0.025 + fwd, -(m.standing_torso_height_m - drop));
                // Toes out: the right foot turns clockwise seen from above (negative z).
                target.linear() =
                    rpy(s * tilt_deg * kDeg, tilt_deg * kDeg, -s * toes_out_deg * kDeg);
                const LegIkResult r = leg_ik(g, side, target);
                ASSERT_EQ(r.status, IkStatus::kReachable)
                    << "type " << t << " side " << s << " drop " << drop << " fwd " << fwd
                    << " out " << out << " toes " << toes_out_deg << " tilt " << tilt_deg;
                const Isometry3d back = leg_fk(g, side, r.angles);
                ASSERT_LT((back.translation() - target.translation()).norm(), 1e-6);
                ASSERT_LT(rotation_error_rad(back.linear(), target.linear()), 1e-6);
                ++checked;
              }
    }
  }
  EXPECT_EQ(checked, 5 * 2 * 3 * 5 * 4 * 3 * 3);
}

TEST(NaoKinematics, TooFarIsOutOfReachAndStretchesTowardsTheTarget) {
  const RobotModel m = model_of(0);
  const LegGeometry g = make_leg_geometry(m);
  Isometry3d target = Isometry3d::Identity();
  target.translation() = Vector3d(0.055, 0.025, -m.standing_torso_height_m - 0.05);
  const LegIkResult r = leg_ik(g, Side::kRight, target);
  EXPECT_EQ(r.status, IkStatus::kOutOfReach);
  EXPECT_NEAR(r.reach_error_m, 0.05, 2e-3);
  EXPECT_FALSE(r.reachable());
  for (int i = 0; i < kLegJointCount; ++i) {
    EXPECT_GE(r.angles[i], g.min_rad[1][i]);
    EXPECT_LE(r.angles[i], g.max_rad[1][i]);
  }
  // Leg points straight down: the sole ends up right above the target.
  const Isometry3d back = leg_fk(g, Side::kRight, r.angles);
  EXPECT_NEAR(back.translation().x(), target.translation().x(), 2e-3);
  EXPECT_LT(back.translation().z(), -m.standing_torso_height_m + 1e-3);
}

TEST(NaoKinematics, TargetsBeyondAJointLimitSayWhichJointAndWhichEnd) {
  const RobotModel m = model_of(0);
  const LegGeometry g = make_leg_geometry(m);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const double s = side_sign(side);
    const int si = side_index(side);
    Isometry3d target = Isometry3d::Identity();
    target.translation() = Vector3d(s * 0.055, 0.025, -0.34);
    // Toes in by 30°: the hip yaw-pitch joint would need a positive angle (max 1°).
    target.linear() = rpy(0, 0, s * 30 * kDeg);
    LegIkResult r = leg_ik(g, side, target);
    EXPECT_EQ(r.status, IkStatus::kJointLimit);
    EXPECT_TRUE(r.above_max_mask & (1U << kLegHipYawPitch)) << s;
    EXPECT_DOUBLE_EQ(r.angles[kLegHipYawPitch], g.max_rad[si][kLegHipYawPitch]);
    // Sole rolled 60° outward: beyond the ankle roll range on both sides.
    target.linear() = rpy(s * 60 * kDeg, 0, 0);
    r = leg_ik(g, side, target);
    EXPECT_EQ(r.status, IkStatus::kJointLimit);
    EXPECT_TRUE(r.clamped(kLegAnkleRoll)) << s;
    EXPECT_FALSE(r.clamped(kLegKneePitch));
  }
}

TEST(NaoKinematics, MirroredAnglesKeepTheCentreOfMassOnTheMidPlane) {
  // Mirror image of a pose (nao-model.md §3.1: FC Portugal negates rlj2, rlj6,
  // raj2 and the arm twists): lj1, lj3-lj5 and aj1 equal, lj2, lj6, aj2-aj4 opposite.
  const RobotModel m = model_of(0);
  std::mt19937 rng(3);
  for (int n = 0; n < 50; ++n) {
    auto u = [&](double lo, double hi) {
      return std::uniform_real_distribution<double>(lo, hi)(rng);
    };
    JointAngles q{};
    const double yaw = u(-0.5, 0), roll = u(-0.3, 0.2), pitch = u(-0.2, 0.8), knee = u(-1.5, 0);
    const double ankle = u(-0.5, 0.5), aroll = u(-0.3, 0.3);
    q[index(JointId::kLHipYawPitch)] = q[index(JointId::kRHipYawPitch)] = yaw;
    q[index(JointId::kLHipRoll)] = roll;
    q[index(JointId::kRHipRoll)] = -roll;
    q[index(JointId::kLHipPitch)] = q[index(JointId::kRHipPitch)] = pitch;
    q[index(JointId::kLKneePitch)] = q[index(JointId::kRKneePitch)] = knee;
    q[index(JointId::kLAnklePitch)] = q[index(JointId::kRAnklePitch)] = ankle;
    q[index(JointId::kLAnkleRoll)] = aroll;
    q[index(JointId::kRAnkleRoll)] = -aroll;
    const double sp = u(-2, 2), sr = u(0, 1.5), ey = u(-1, 1), er = u(-1.5, 0);
    q[index(JointId::kLShoulderPitch)] = q[index(JointId::kRShoulderPitch)] = sp;
    q[index(JointId::kLShoulderRoll)] = sr;
    q[index(JointId::kRShoulderRoll)] = -sr;
    q[index(JointId::kLElbowYaw)] = ey;
    q[index(JointId::kRElbowYaw)] = -ey;
    q[index(JointId::kLElbowRoll)] = er;
    q[index(JointId::kRElbowRoll)] = -er;
    EXPECT_NEAR(com_torso(m, q).x(), 0.0, 1e-12);
    // And the feet are mirror images.
    const LegGeometry g = make_leg_geometry(m);
    const Isometry3d l = leg_fk(g, Side::kLeft, leg_angles(q, Side::kLeft));
    const Isometry3d r = leg_fk(g, Side::kRight, leg_angles(q, Side::kRight));
    EXPECT_NEAR(l.translation().x(), -r.translation().x(), 1e-12);
    EXPECT_NEAR(l.translation().y(), r.translation().y(), 1e-12);
    EXPECT_NEAR(l.translation().z(), r.translation().z(), 1e-12);
  }
}

TEST(NaoKinematics, CentreOfMassFollowsTheBodies) {
  const RobotModel m = model_of(0);
  const Vector3d c0 = com_torso(m, JointAngles{});
  EXPECT_NEAR(c0.y(), 0.0163, 5e-5);
  EXPECT_NEAR(c0.z(), -0.0788, 5e-5);
  // Rotating one body chain moves the CoM by that chain's mass times its displacement.
  JointAngles q{};
  q[index(JointId::kRShoulderPitch)] = -std::numbers::pi / 2;
  const BodyPoses p0 = body_poses(m, JointAngles{});
  const BodyPoses p1 = body_poses(m, q);
  Vector3d moment = Vector3d::Zero();
  for (BodyId b : {BodyId::kRShoulder, BodyId::kRUpperArm, BodyId::kRElbow, BodyId::kRLowerArm})
    moment += m.body(b).mass_kg * (p1[index(b)].p_torso_m - p0[index(b)].p_torso_m);
  EXPECT_LT((com_torso(m, q) - c0 - moment / kTotalMass_kg).norm(), 1e-12);
  EXPECT_LT(com_torso(m, q).z(), c0.z() - 0.005);
}

}  // namespace
}  // namespace rc3d::nao
