#include "rc3d/walk/active_balance.hpp"
#include "rc3d/walk/foot_planner.hpp"
#include "rc3d/nao/frames.hpp"
#include "rc3d/walk/joint_controller.hpp"
#include "rc3d/walk/pose_solver.hpp"
#include "rc3d/walk/swing_foot.hpp"
#include "rc3d/walk/zmp_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace rc3d::walk {
namespace {

using nao::JointId;
using nao::Side;

constexpr double kTick = 0.002;
constexpr int kHorizon = 500;

// ---------------------------------------------------------------- ZMP reference

TEST(ZmpReference, SupportCentreInSingleSupportLinearInDoubleSupport) {
  FootPlanner planner(FootPlannerParams{}, 0.055, kTick, kHorizon);
  ZmpReference zmp(ZmpParams{}, kHorizon);
  planner.update({{0.4, 0.1, 0.3}, 0}, 0.02);
  for (int c = 1; c < 40; ++c) planner.update({{0.4, 0.1, 0.3}, 10 * c}, 0.02);
  const FootstepPlan& plan = planner.plan();
  ASSERT_GT(plan.count, 4);
  for (int i = 1; i < plan.count; ++i) {
    const Footstep& s = plan.steps[i];
    const Eigen::Vector2d from = zmp.foot_centre(s.swing_from, s.swing());
    const Eigen::Vector2d to = zmp.foot_centre(s.support_sole, s.support);
    EXPECT_LT((zmp.sample(plan, s.start_tick) - from).norm(), 1e-12);
    const std::int64_t mid = (s.start_tick + s.lift_tick) / 2;
    const double a = double(mid - s.start_tick) / double(s.lift_tick - s.start_tick);
    EXPECT_LT((zmp.sample(plan, mid) - (from + a * (to - from))).norm(), 1e-12);
    for (std::int64_t t = s.lift_tick; t < s.end_tick; t += 7)
      EXPECT_LT((zmp.sample(plan, t) - to).norm(), 1e-12);
  }
}

TEST(ZmpReference, IncrementalWindowEqualsFreshSamplingOfThePlan) {
  FootPlanner planner(FootPlannerParams{}, 0.055, kTick, kHorizon);
  ZmpReference zmp(ZmpParams{0.01, 0.005}, kHorizon);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::int64_t tick = 0;
  int rewrites = 0, pushes = 0;
  WalkCommand cmd{0.3, 0, 0};
  for (int c = 0; c < 400; ++c) {
    if (c % 25 == 0) cmd = {0.5 * u(rng), 0.3 * u(rng), u(rng)};
    if (c % 60 == 0) cmd = {};
    const FootPlanner::Output plan = planner.update({cmd, tick}, 0.02);
    for (int i = 0; i < 10; ++i, ++tick) {
      const ZmpReference::Output w = zmp.update({plan.plan, tick}, kTick);
      (w.rewritten ? rewrites : pushes)++;
      ASSERT_EQ(w.x_m.size(), static_cast<std::size_t>(kHorizon + 1));
      if (tick % 13 != 0) continue;
      for (int k = 0; k <= kHorizon; ++k) {
        const Eigen::Vector2d s = zmp.sample(*plan.plan, tick + k);
        ASSERT_NEAR(w.x_m[k], s.x(), 1e-12) << "tick " << tick << " k " << k;
        ASSERT_NEAR(w.y_m[k], s.y(), 1e-12);
      }
    }
  }
  EXPECT_GT(rewrites, 10);
  EXPECT_GT(pushes, 10 * rewrites);  // the window is not resampled every tick
}

TEST(ZmpReference, OffsetsMoveTheTargetForwardAndInwardOnBothFeet) {
  ZmpReference zmp(ZmpParams{0.02, 0.01}, kHorizon);
  const Pose2 left{1.0, 0.055, std::numbers::pi / 2};  // facing +y: forward is +y
  const Eigen::Vector2d c = zmp.foot_centre(left, Side::kLeft);
  EXPECT_NEAR(c.x(), 1.0 + 0.01, 1e-12);  // inward for the left foot = its right = +x here
  EXPECT_NEAR(c.y(), 0.055 + 0.02, 1e-12);
  const Eigen::Vector2d r = zmp.foot_centre({0, -0.055, 0}, Side::kRight);
  EXPECT_NEAR(r.y(), -0.055 + 0.01, 1e-12);
}

TEST(ZmpParams, OffsetsOutsideTheSoleAreRejected) {
  EXPECT_TRUE(ZmpParams{}.validate("zmp", 0.16, 0.08).empty());
  const ParamErrors e = ZmpParams{0.075, 0.0}.validate("zmp", 0.16, 0.08);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "zmp.offset_x_m");
  const ParamErrors r = ZmpParams{0.0, 0.5}.validate("zmp", 0.16, 0.08);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NE(r[0].message.find("[-0.03, 0.03]"), std::string::npos) << r[0].message;
}

// ------------------------------------------------------------------- swing foot

TEST(SwingFoot, StartsAndEndsOnTheGroundAtTheFootstepsAndReachesTheStepHeight) {
  SwingParams sp;
  sp.step_height_m = 0.025;
  const SwingFoot swing(sp);
  const Pose2 from{0.1, 0.05, 0.2}, to{0.3, 0.09, 0.6};
  const SwingFoot::Output a = swing.update({from, to, 0.0, 0.17}, 0.02);
  const SwingFoot::Output b = swing.update({from, to, 1.0, 0.17}, 0.02);
  EXPECT_LT((a.p_ground_m - Eigen::Vector3d(0.1, 0.05, 0)).norm(), 1e-15);
  EXPECT_LT((b.p_ground_m - Eigen::Vector3d(0.3, 0.09, 0)).norm(), 1e-15);
  EXPECT_NEAR(a.yaw_rad, 0.2, 1e-15);
  EXPECT_NEAR(b.yaw_rad, 0.6, 1e-15);
  EXPECT_LT(a.v_ground_mps.norm(), 1e-12);  // lifts off and lands without speed
  EXPECT_LT(b.v_ground_mps.norm(), 1e-12);
  EXPECT_NEAR(swing.update({from, to, 0.5, 0.17}, 0.02).p_ground_m.z(), 0.025, 1e-15);
  double top = 0, last_progress = -1;
  for (int i = 0; i <= 1000; ++i) {
    const SwingFoot::Output o = swing.update({from, to, i / 1000.0, 0.17}, 0.02);
    EXPECT_GE(o.p_ground_m.z(), 0.0);
    top = std::max(top, o.p_ground_m.z());
    const double progress = (o.p_ground_m.x() - 0.1) / 0.2;
    EXPECT_GE(progress, last_progress);
    last_progress = progress;
  }
  EXPECT_NEAR(top, 0.025, 1e-12);
  // Out-of-range phases are clamped to the ends.
  EXPECT_LT((swing.update({from, to, 1.7, 0.17}, 0.02).p_ground_m - b.p_ground_m).norm(), 1e-15);
}

TEST(SwingFoot, DerivativeAndVelocityMatchFiniteDifferences) {
  const SwingFoot swing(SwingParams{});
  const Pose2 from{0, 0, 0}, to{0.2, -0.1, -0.4};
  const double duration = 0.17, h = 1e-6;
  for (double s : {0.1, 0.33, 0.5, 0.8}) {
    const SwingFoot::Output o = swing.update({from, to, s, duration}, 0.02);
    const Eigen::Vector3d p1 = swing.update({from, to, s + h, duration}, 0.02).p_ground_m;
    const Eigen::Vector3d p0 = swing.update({from, to, s - h, duration}, 0.02).p_ground_m;
    EXPECT_LT((o.v_ground_mps - (p1 - p0) / (2 * h * duration)).norm(), 1e-6);
    const double y1 = swing.update({from, to, s + h, duration}, 0.02).yaw_rad;
    const double y0 = swing.update({from, to, s - h, duration}, 0.02).yaw_rad;
    EXPECT_NEAR(o.yaw_rate_radps, (y1 - y0) / (2 * h * duration), 1e-5);
  }
}

TEST(SwingFoot, InnerControlRatioSetsThePeakSpeed) {
  // Peak horizontal speed relative to the mean: 15/8 for a = 0 (10s³-15s⁴+6s⁵),
  // 5/3·(1 - 2/16) = 35/24 for evenly spaced control points (a = 1/3).
  const Pose2 from{0, 0, 0}, to{0.2, 0, 0};
  const double duration = 0.17, mean = 0.2 / duration;
  for (const auto& [a, expected] :
       {std::pair{0.0, 15.0 / 8.0}, std::pair{1.0 / 3.0, 35.0 / 24.0}}) {
    SwingParams sp;
    sp.inner_control_ratio = a;
    const SwingFoot swing(sp);
    double peak = 0;
    for (int i = 0; i <= 1000; ++i)
      peak = std::max(
          peak, swing.update({from, to, i / 1000.0, duration}, 0.02).v_ground_mps.head<2>().norm());
    EXPECT_NEAR(peak / mean, expected, 1e-6) << a;
  }
}

TEST(SwingFoot, YawTurnsTheShortWayAcrossPi) {
  const SwingFoot swing(SwingParams{});
  const Pose2 from{0, 0, 3.0}, to{0, 0, -3.0};
  const double mid = swing.update({from, to, 0.5, 0.17}, 0.02).yaw_rad;
  EXPECT_NEAR(std::abs(mid), std::numbers::pi, 1e-9);
}

TEST(SwingFoot, BadInputKeepsTheFootAtLiftOff) {
  const SwingFoot swing(SwingParams{});
  const SwingFoot::Output o =
      swing.update({{0.1, 0.2, 0}, {0.3, 0.2, 0}, std::nan(""), 0.17}, 0.02);
  EXPECT_FALSE(o.ok);
  EXPECT_DOUBLE_EQ(o.p_ground_m.x(), 0.1);
  EXPECT_FALSE(swing.update({{0, 0, 0}, {0.3, 0.2, 0}, 0.5, 0.17}, -1.0).ok);
}

// --------------------------------------------------------------- active balance

TEST(ActiveBalance, ProportionalCorrectionHasTheSignOfTheTilt) {
  ActiveBalanceParams p;
  ActiveBalance b(p);
  const ActiveBalance::Output o = b.update({0.04, 0.1, true, 0.0, 0.02}, 0.02);
  EXPECT_NEAR(o.pitch_correction_rad, p.kp_pitch * (0.1 - 0.02), 1e-12);
  EXPECT_NEAR(o.roll_correction_rad, p.kp_roll * 0.04, 1e-12);
}

TEST(ActiveBalance, OutputAndIntegralAreCapped) {
  ActiveBalanceParams p;
  p.ki_pitch = 10.0;
  p.integral_limit_rad_s = 0.01;
  p.output_limit_rad = 0.2;
  ActiveBalance b(p);
  ActiveBalance::Output o;
  for (int i = 0; i < 500; ++i) o = b.update({0, 0.05, true, 0, 0}, 0.02);
  EXPECT_NEAR(o.pitch_correction_rad, p.kp_pitch * 0.05 + 10.0 * 0.01, 1e-12);
  o = b.update({0, 2.0, true, 0, 0}, 0.02);
  EXPECT_DOUBLE_EQ(o.pitch_correction_rad, 0.2);
}

TEST(ActiveBalance, DerivativeActsOnTheChangeOfTheError) {
  ActiveBalanceParams p;
  p.kp_roll = 0;
  p.kd_roll = 0.1;
  ActiveBalance b(p);
  b.update({0.0, 0, true, 0, 0}, 0.02);
  EXPECT_NEAR(b.update({0.01, 0, true, 0, 0}, 0.02).roll_correction_rad, 0.1 * 0.01 / 0.02, 1e-12);
}

TEST(ActiveBalance, WithoutAValidTiltTheCorrectionFadesAndDisabledGivesNone) {
  ActiveBalance b(ActiveBalanceParams{});
  const double start = b.update({0, 0.2, true, 0, 0}, 0.02).pitch_correction_rad;
  const double next = b.update({0, 0.0, false, 0, 0}, 0.02).pitch_correction_rad;
  EXPECT_GT(next, 0.0);
  EXPECT_LT(next, start);
  double later = next;
  for (int i = 0; i < 100; ++i) later = b.update({0, 0.0, false, 0, 0}, 0.02).pitch_correction_rad;
  EXPECT_LT(later, 1e-6);
  ActiveBalanceParams off;
  off.enabled = false;
  ActiveBalance d(off);
  EXPECT_EQ(d.update({0.3, 0.3, true, 0, 0}, 0.02).pitch_correction_rad, 0.0);
  EXPECT_FALSE(d.update({0.3, 0.3, true, 0, 0}, 0.0).ok);
}

// ------------------------------------------------------------------ pose solver

/// Feet of joint angles q with the torso at T_ground_body, walk axes.
Eigen::Isometry3d fk_sole_ground(const nao::LegGeometry& g, const Eigen::Isometry3d& T_ground_body,
                                 const nao::JointAngles& q, Side side) {
  return T_ground_body * nao::to_walk(nao::leg_fk(g, side, nao::leg_angles(q, side)));
}

Eigen::Isometry3d sole(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

TEST(PoseSolver, PutsTheFeetWhereAskedAndTheCentreOfMassOverTheTarget) {
  for (int type = 0; type < nao::kRobotTypeCount; ++type) {
    const nao::RobotModel m = nao::make_robot_model(*nao::robot_type_from_int(type));
    PoseParams pp;
    pp.torso_pitch_rad = 0.05;
    PoseSolver solver(pp, m);
    PoseSolver::Input in;
    const double d = m.hip_offset_x_m;
    in.T_ground_sole = {sole(0.55, 0.3 + d, 0.0, 0.1), sole(0.62, 0.3 - d, 0.015, -0.05)};
    in.com_m = {0.6, 0.31};
    in.torso_yaw_rad = 0.025;
    PoseSolver::Output out;
    for (int i = 0; i < 5; ++i) out = solver.update(in, 0.02);  // warm start converges
    ASSERT_TRUE(out.ok);
    for (Side side : {Side::kLeft, Side::kRight}) {
      const std::size_t si = static_cast<std::size_t>(nao::side_index(side));
      EXPECT_EQ(out.ik[si].status, nao::IkStatus::kReachable) << "type " << type;
      const Eigen::Isometry3d got =
          fk_sole_ground(solver.leg_geometry(), out.T_ground_body, out.q_rad, side);
      EXPECT_LT((got.translation() - in.T_ground_sole[si].translation()).norm(), 1e-9);
      EXPECT_LT(Eigen::AngleAxisd(got.linear().transpose() * in.T_ground_sole[si].linear()).angle(),
                1e-9);
    }
    // CoM of the returned joint angles, from whole-body FK, is over the target.
    const Eigen::Vector3d com = out.T_ground_body * nao::to_walk(nao::com_torso(m, out.q_rad));
    EXPECT_LT((com.head<2>() - in.com_m).norm(), 1e-5) << "type " << type;
    EXPECT_NEAR(out.T_ground_body.translation().z(), m.standing_torso_height_m - pp.torso_drop_m,
                1e-12);
    // Arms hang down, mirrored.
    EXPECT_NEAR(out.q_rad[nao::index(JointId::kLShoulderPitch)], pp.shoulder_pitch_rad, 1e-12);
    EXPECT_NEAR(out.q_rad[nao::index(JointId::kLShoulderRoll)],
                -out.q_rad[nao::index(JointId::kRShoulderRoll)], 1e-12);
  }
}

TEST(PoseSolver, BalanceRotationKeepsTheFeetPlannedWhenTheTorsoLeansByIt) {
  // With correction = the actual lean about the CoM, the feet of the leaning
  // robot land exactly on the plan, flat (paper §2.3, eq. (11)).
  const nao::RobotModel m = nao::make_robot_model(nao::RobotType::kType0);
  PoseSolver solver(PoseParams{}, m);
  PoseSolver::Input in;
  in.T_ground_sole = {sole(0.0, 0.055, 0.0, 0.0), sole(0.03, -0.055, 0.01, 0.0)};
  in.com_m = {0.01, -0.01};
  in.balance_roll_rad = 0.06;
  in.balance_pitch_rad = -0.08;
  PoseSolver::Output out;
  for (int i = 0; i < 5; ++i) out = solver.update(in, 0.02);
  Eigen::Isometry3d T_ground_com = Eigen::Isometry3d::Identity();
  T_ground_com.translation() = out.com_m;
  Eigen::Isometry3d lean = Eigen::Isometry3d::Identity();
  lean.linear() = nao::tilt_rotation(in.balance_roll_rad, in.balance_pitch_rad);
  const Eigen::Isometry3d T_actual =
      T_ground_com * lean * T_ground_com.inverse() * out.T_ground_body;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const std::size_t si = static_cast<std::size_t>(nao::side_index(side));
    const Eigen::Isometry3d got = fk_sole_ground(solver.leg_geometry(), T_actual, out.q_rad, side);
    EXPECT_LT((got.translation() - in.T_ground_sole[si].translation()).norm(), 1e-8);
    EXPECT_LT(Eigen::AngleAxisd(got.linear().transpose() * in.T_ground_sole[si].linear()).angle(),
              1e-8);
  }
  // And the leaning torso sees its feet rotated: not the unbalanced solution.
  PoseSolver plain(PoseParams{}, m);
  PoseSolver::Input no_balance = in;
  no_balance.balance_roll_rad = no_balance.balance_pitch_rad = 0;
  const PoseSolver::Output flat = plain.update(no_balance, 0.02);
  // (a rotation of the legs about the CoM, close to the hips, shows in the hip angles)
  EXPECT_GT(std::abs(flat.q_rad[nao::index(JointId::kLHipPitch)] -
                     out.q_rad[nao::index(JointId::kLHipPitch)]),
            0.05);
  EXPECT_GT(std::abs(flat.q_rad[nao::index(JointId::kLHipRoll)] -
                     out.q_rad[nao::index(JointId::kLHipRoll)]),
            0.03);
}

// ------------------------------------------------------------- joint controller

/// rcssserver3d's hinge as protocol.md §2.2/§6.1 describe it: the command read
/// in a cycle drives the physics step after the one in progress.
struct LaggedHinge {
  double angle = 0.0;
  double active_velocity = 0.0;  // drives the step in progress
  double max_speed = 6.1395;
  /// Returns the percept, then integrates one step with the command that was active.
  double percept() const { return angle; }
  void step(double new_command, double dt) {
    angle += active_velocity * dt;
    active_velocity = std::clamp(new_command, -max_speed, max_speed);
  }
};

TEST(JointController, DeadBeatOnAServerWithOneCycleOfLatency) {
  const nao::RobotModel m = nao::make_robot_model(nao::RobotType::kType0);
  JointController ctrl(JointControlParams{}, m);
  const std::size_t knee = nao::index(JointId::kLKneePitch);
  const double dt = 0.02;
  auto ref = [](double t) { return -0.8 + 0.3 * std::sin(2 * std::numbers::pi * 1.5 * t); };
  LaggedHinge hinge;
  hinge.angle = ref(0.0);
  std::vector<double> targets;
  for (int k = 0; k < 200; ++k) {
    JointController::Input in;
    in.target_rad.fill(0.0);
    // The target is for the end of the step this command drives: two cycles on.
    in.target_rad[knee] = ref((k + 2) * dt);
    in.measured_rad[knee] = hinge.percept();
    in.measured_valid = true;
    const JointController::Output out = ctrl.update(in, dt);
    targets.push_back(out.target_rad[knee]);
    hinge.step(out.velocity_radps[knee], dt);
    // After step k the hinge is where target k-1 asked (each target lands one
    // step after its command was sent).
    if (k >= 3) {
      ASSERT_NEAR(hinge.angle, targets[k - 1], 1e-12) << k;
    }
  }
}

TEST(JointController, WithoutLatencyCompensationTheSameHingeLags) {
  const nao::RobotModel m = nao::make_robot_model(nao::RobotType::kType0);
  JointControlParams naive;
  naive.latency_cycles = 0;
  JointController ctrl(naive, m);
  const std::size_t knee = nao::index(JointId::kLKneePitch);
  LaggedHinge hinge;
  hinge.angle = -0.8;
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    JointController::Input in;
    in.target_rad[knee] = -0.8 + 0.3 * std::sin(2 * std::numbers::pi * 1.5 * (k + 2) * 0.02);
    in.measured_rad[knee] = hinge.percept();
    in.measured_valid = true;
    const JointController::Output out = ctrl.update(in, 0.02);
    hinge.step(out.velocity_radps[knee], 0.02);
    if (k > 20) worst = std::max(worst, std::abs(hinge.angle - out.target_rad[knee]));
  }
  EXPECT_GT(worst, 0.01);  // the model matters: assuming no latency overshoots
}

TEST(JointController, ClampsSpeedsPerJointAndKeepsTargetsInsideTheLimits) {
  const nao::RobotModel m = nao::make_robot_model(nao::RobotType::kType2);
  JointControlParams p;
  p.speed_fraction = 0.9;
  JointController ctrl(p, m);
  JointController::Input in;
  in.measured_valid = true;
  for (int j = 0; j < m.joint_count; ++j) {
    in.measured_rad[j] = m.joints[j].min_rad + p.limit_margin_rad;
    in.target_rad[j] = m.joints[j].max_rad + 1.0;
  }
  const JointController::Output out = ctrl.update(in, 0.02);
  for (int j = 0; j < m.joint_count; ++j) {
    EXPECT_NEAR(out.velocity_radps[j], 0.9 * m.joints[j].max_speed_radps, 1e-12) << j;
    EXPECT_NEAR(out.target_rad[j], m.joints[j].max_rad - p.limit_margin_rad, 1e-12) << j;
  }
  EXPECT_NEAR(out.velocity_radps[nao::index(JointId::kLAnklePitch)], 0.9 * 8.80667, 1e-9);
  EXPECT_NEAR(out.velocity_radps[nao::index(JointId::kLAnkleRoll)], 0.9 * 3.47234, 1e-9);
  EXPECT_EQ(out.joint_count, 22);
}

TEST(JointController, BadInputHoldsInsteadOfSendingGarbage) {
  const nao::RobotModel m = nao::make_robot_model(nao::RobotType::kType0);
  JointController ctrl(JointControlParams{}, m);
  JointController::Input in;
  in.target_rad.fill(-0.3);
  in.measured_rad.fill(-0.3);
  in.measured_valid = true;
  ctrl.update(in, 0.02);
  in.target_rad[3] = std::nan("");
  in.measured_rad[3] = std::nan("");
  const JointController::Output out = ctrl.update(in, 0.02);
  for (double v : out.velocity_radps) EXPECT_TRUE(std::isfinite(v));
  EXPECT_NEAR(out.velocity_radps[3], 0.0, 1e-12);
  EXPECT_FALSE(ctrl.update(in, 0.0).ok);
  for (double v : ctrl.update(in, -1.0).velocity_radps) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace rc3d::walk
