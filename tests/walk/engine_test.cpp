#include "rc3d/walk/walk_engine.hpp"

#include <gtest/gtest.h>

#include "rc3d/nao/frames.hpp"
#include "rc3d/walk/motion_sets.hpp"
#include "walk_test_util.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace rc3d::walk {
namespace {

using test::contact_at;
using test::make_engine;
using test::polygon_of;

constexpr double kDt = 0.02;
constexpr double kDeg = std::numbers::pi / 180.0;
// The sanitizer stage builds without optimisation, where one engine cycle costs
// milliseconds instead of microseconds: it runs the long random test shorter.
#ifdef NDEBUG
constexpr int kRandomChanges = 10000;
#else
constexpr int kRandomChanges = 1500;
#endif

/// Joints of the simulator as protocol.md §2.2/§6.1 describe them: the command
/// computed from a percept drives the physics step after the one in progress;
/// speeds are clamped to each joint's maximum.
struct LaggedJoints {
  nao::JointAngles q{};
  nao::JointAngles active{};
  const nao::RobotModel* model;
  explicit LaggedJoints(const nao::RobotModel& m) : model(&m) {}
  void step(const nao::JointAngles& command) {
    for (int j = 0; j < model->joint_count; ++j) {
      q[j] += active[j] * kDt;
      active[j] = std::clamp(command[j], -model->joints[j].max_speed_radps,
                             model->joints[j].max_speed_radps);
    }
  }
};

/// Checks every property the walk must keep in every cycle, accumulating.
struct Checker {
  const WalkEngine* engine;
  double sole_length, sole_width;
  bool have_last = false;
  WalkEngine::Output last;
  int cycles = 0, ticks_checked = 0, steps_checked = 0, ik_limited = 0;
  double min_zmp_ref_margin = 1e9;
  double min_zmp_model_margin = 1e9;
  double max_com_step = 0, max_foot_step = 0;

  explicit Checker(const WalkEngine& e) : engine(&e) {
    const nao::LegGeometry g = nao::make_leg_geometry(e.model());
    sole_length = g.sole_length_m;
    sole_width = g.sole_width_m;
  }

  void check(const WalkEngine::Output& out) {
    const WalkDebug& d = out.debug;
    ASSERT_FALSE(out.dt_rejected);
    for (int j = 0; j < out.joint_count; ++j) {
      ASSERT_TRUE(std::isfinite(out.velocity_radps[j])) << j;
      ASSERT_TRUE(std::isfinite(out.target_rad[j])) << j;
    }
    ASSERT_TRUE(d.com_m.allFinite() && d.zmp_ref_m.allFinite() && d.zmp_model_m.allFinite());
    ASSERT_TRUE(d.T_ground_sole[0].matrix().allFinite() && d.T_ground_sole[1].matrix().allFinite());
    if (out.ik_limited) ++ik_limited;
    // Every planned footstep within A/B/C/D, in the support-foot frame.
    const FootPlanner& planner = engine->planner();
    for (int i = 0; i < d.plan.count; ++i) {
      const Footstep& s = d.plan.steps[i];
      if (s.kind != StepKind::kWalk) continue;
      ASSERT_TRUE(planner.within_limits(s.support, s.support_sole, s.swing_to))
          << "cycle " << cycles << " step " << i;
      ++steps_checked;
    }
    // The ZMP reference of every tick of this cycle inside its support polygon.
    const std::int64_t first = have_last ? last.debug.tick : 0;
    for (std::int64_t t = first; t < d.tick; ++t) {
      const Eigen::Vector2d z = engine->zmp_reference().sample(d.plan, t);
      const double margin =
          polygon_of(contact_at(d.plan, t), sole_length, sole_width).signed_distance(z);
      ASSERT_GE(margin, -1e-9) << "tick " << t;
      min_zmp_ref_margin = std::min(min_zmp_ref_margin, margin);
      ++ticks_checked;
    }
    if (d.tick > 0) {
      const double m = polygon_of(contact_at(d.plan, d.tick - 1), sole_length, sole_width)
                           .signed_distance(d.zmp_model_m);
      min_zmp_model_margin = std::min(min_zmp_model_margin, m);
    }
    // Continuity: the CoM and the feet move no faster than a walk can.
    if (have_last) {
      const double com_step = (d.com_m - last.debug.com_m).norm();
      max_com_step = std::max(max_com_step, com_step);
      ASSERT_LT(com_step, 1.5 * kDt) << "cycle " << cycles;  // under 1.5 m/s
      for (int s = 0; s < 2; ++s) {
        const double foot =
            (d.T_ground_sole[s].translation() - last.debug.T_ground_sole[s].translation()).norm();
        max_foot_step = std::max(max_foot_step, foot);
        ASSERT_LT(foot, 4.0 * kDt) << "cycle " << cycles;  // under 4 m/s
      }
      // A support foot never slides.
      const Support sup = out.support;
      if (sup != Support::kDouble && sup == last.support) {
        const int s = sup == Support::kLeft ? 0 : 1;
        ASSERT_LT(
            (d.T_ground_sole[s].translation() - last.debug.T_ground_sole[s].translation()).norm(),
            1e-12);
      }
    }
    last = out;
    have_last = true;
    ++cycles;
  }
};

struct Segment {
  double duration_s;
  WalkCommand command;
};

WalkEngine::Output run(WalkEngine& engine, Checker& checker, const std::vector<Segment>& timeline) {
  WalkEngine::Output out;
  for (const Segment& seg : timeline) {
    for (int c = 0; c < static_cast<int>(std::lround(seg.duration_s / kDt)); ++c) {
      out = engine.update(seg.command, MeasuredState{}, kDt);
      checker.check(out);
      if (::testing::Test::HasFatalFailure()) return out;
    }
  }
  return out;
}

TEST(WalkEngine, RejectsBadDtAndClampsHugeOnes) {
  WalkEngine e = make_engine();
  WalkEngine::Output ok = e.update({}, MeasuredState{}, kDt);
  ASSERT_FALSE(ok.dt_rejected);
  for (double dt : {0.0, -0.02, std::nan(""), -std::numeric_limits<double>::infinity()}) {
    const WalkEngine::Output out = e.update({0.3, 0, 0}, MeasuredState{}, dt);
    EXPECT_TRUE(out.dt_rejected) << dt;
    EXPECT_EQ(out.debug.tick, ok.debug.tick);  // nothing advanced
    for (double v : out.velocity_radps) EXPECT_EQ(v, 0.0);
  }
  const WalkEngine::Output big = e.update({}, MeasuredState{}, 1e6);
  EXPECT_TRUE(big.dt_clamped);
  EXPECT_FALSE(big.dt_rejected);
  const double max_dt = e.params().engine.max_dt_s;
  EXPECT_EQ(big.debug.tick - ok.debug.tick, std::llround(max_dt / e.tick_s()));
  const WalkEngine::Output inf =
      e.update({}, MeasuredState{}, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(inf.dt_rejected);
}

TEST(WalkEngine, NonFiniteCommandsAreTreatedAsStand) {
  WalkEngine e = make_engine();
  WalkEngine::Output out;
  for (int c = 0; c < 100; ++c) out = e.update({0.4, 0, 0}, MeasuredState{}, kDt);
  ASSERT_GT(out.debug.walk_vector.vx_mps, 0.3);
  out = e.update({std::nan(""), 0, 0}, MeasuredState{}, kDt);
  EXPECT_TRUE(out.command_rejected);
  EXPECT_LT(out.debug.walk_vector.vx_mps, 0.4);
}

TEST(WalkEngine, StartsFromTheMeasuredPoseAndStandsInDoubleSupport) {
  WalkEngine e = make_engine();
  LaggedJoints sim(e.model());  // zero pose, as after beam
  MeasuredState m;
  m.joints_valid = true;
  WalkEngine::Output out;
  Checker checker(e);
  for (int c = 0; c < 150; ++c) {
    m.joint_angle_rad = sim.q;
    out = e.update({}, m, kDt);
    checker.check(out);
    if (c == 0) {
      // The first targets are close to the measured zero pose: no jump.
      for (int j = 0; j < out.joint_count; ++j) EXPECT_LT(std::abs(out.target_rad[j]), 0.05) << j;
      EXPECT_EQ(out.phase, WalkPhase::kInitialising);
    }
    sim.step(out.velocity_radps);
  }
  EXPECT_EQ(out.phase, WalkPhase::kStanding);
  EXPECT_EQ(out.support, Support::kDouble);
  EXPECT_EQ(out.debug.plan.count, 0);
  // The CoM is over the midpoint of the soles, at rest; the knees are bent.
  const Eigen::Vector2d mid = 0.5 * (out.debug.T_ground_sole[0].translation().head<2>() +
                                     out.debug.T_ground_sole[1].translation().head<2>());
  EXPECT_LT((out.debug.com_m - mid).norm(), 1e-6);
  EXPECT_LT((out.debug.com_pose_m.head<2>() - mid).norm(), 1e-4);
  EXPECT_LT(sim.q[nao::index(nao::JointId::kLKneePitch)], -0.5);
  for (int j = 0; j < out.joint_count; ++j) EXPECT_LT(std::abs(out.velocity_radps[j]), 1e-6) << j;
  EXPECT_NEAR(sim.q[nao::index(nao::JointId::kRShoulderPitch)], e.params().pose.shoulder_pitch_rad,
              1e-6);
}

TEST(WalkEngine, PaperScenarioOneRunsWithoutAnyViolation) {
  // Forward 0.5 m/s 10 s, side 0.3 m/s 10 s, diagonal back (-0.5, -0.3) m/s 10 s, stop.
  WalkEngine e = make_engine();
  Checker checker(e);
  WalkEngine::Output out = run(e, checker, {{1.0, {}}});
  const Pose2 p0 = out.debug.odometry;
  out = run(e, checker, {{10.0, {0.5, 0, 0}}});
  const Pose2 p1 = out.debug.odometry;
  EXPECT_NE(out.phase, WalkPhase::kStanding);
  out = run(e, checker, {{10.0, {0, 0.3, 0}}});
  const Pose2 p2 = out.debug.odometry;
  EXPECT_NE(out.phase, WalkPhase::kStanding);  // changed direction without stopping
  out = run(e, checker, {{10.0, {-0.5, -0.3, 0}}, {4.0, {}}});
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_EQ(checker.ik_limited, 0);
  EXPECT_GT(checker.min_zmp_model_margin, 0.0);  // even the cart-table ZMP stays inside
  EXPECT_GT(checker.steps_checked, 1000);
  // The walk goes where it is told: about 5 m, then 3 m to the left, then back.
  EXPECT_NEAR(p1.x_m - p0.x_m, 5.0, 0.35);
  EXPECT_NEAR(p2.y_m - p1.y_m, 3.0, 0.25);
  EXPECT_NEAR(out.debug.odometry.x_m, p0.x_m, 0.5);
  EXPECT_NEAR(out.debug.odometry.y_m, p0.y_m, 0.5);
  EXPECT_NEAR(out.debug.odometry.yaw_rad, 0.0, 1e-9);
  // Stopped in double support with the feet side by side and the CoM between them.
  EXPECT_EQ(out.phase, WalkPhase::kStanding);
  EXPECT_EQ(out.support, Support::kDouble);
  const Eigen::Vector3d l = out.debug.T_ground_sole[0].translation();
  const Eigen::Vector3d r = out.debug.T_ground_sole[1].translation();
  EXPECT_NEAR((l - r).norm(), 2 * e.model().hip_offset_x_m, 1e-9);
  EXPECT_LT((out.debug.com_m - 0.5 * (l + r).head<2>()).norm(), 2e-3);
}

TEST(WalkEngine, CurvedWalkTurnsSixDegreesPerStep) {
  // Fig. 8: 0.2 m/s with 30 deg/s.
  WalkEngine e = make_engine();
  Checker checker(e);
  run(e, checker, {{1.0, {}}});
  WalkEngine::Output out = run(e, checker, {{2.0, {0.2, 0, 30 * kDeg}}});
  double yaw0 = out.debug.odometry.yaw_rad;
  double turned = 0;
  for (int c = 0; c < 500 && !HasFatalFailure(); ++c) {
    out = e.update({0.2, 0, 30 * kDeg}, MeasuredState{}, kDt);
    checker.check(out);
    turned += wrap_angle(out.debug.odometry.yaw_rad - yaw0);
    yaw0 = out.debug.odometry.yaw_rad;
  }
  EXPECT_NEAR(turned, 30 * kDeg * 10.0, 3 * kDeg);
  // Each planned step of the leading (left) foot turns by 2·ω·T = 12°, the right one closes.
  const FootstepPlan& plan = e.planner().plan();
  int turning_steps = 0;
  for (int i = 0; i < plan.count; ++i) {
    const Footstep& s = plan.steps[i];
    if (s.kind != StepKind::kWalk || s.from_standing) continue;
    const double dyaw = s.support_sole.relative(s.swing_to).yaw_rad;
    EXPECT_NEAR(dyaw, s.swing() == nao::Side::kLeft ? 12 * kDeg : 0.0, 1e-9);
    ++turning_steps;
  }
  EXPECT_GT(turning_steps, 3);
  run(e, checker, {{3.0, {}}});
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_EQ(checker.ik_limited, 0);
  EXPECT_GT(checker.min_zmp_model_margin, 0.0);
}

TEST(WalkEngine, TenThousandRandomWalkVectorChangesKeepEveryInvariant) {
  WalkEngine e = make_engine();
  Checker checker(e);
  std::mt19937 rng(2013);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int change = 0; change < 10000 && !HasFatalFailure(); ++change) {
    WalkCommand c{0.8 * u(rng), 0.5 * u(rng), 2.5 * u(rng)};
    if (rng() % 8 == 0) c = WalkCommand{};
    const int hold = 1 + static_cast<int>(rng() % 2);
    for (int k = 0; k < hold && !HasFatalFailure(); ++k)
      checker.check(e.update(c, MeasuredState{}, kDt));
  }
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_GT(checker.cycles, 10000);
  EXPECT_GT(checker.ticks_checked, 100000);
  EXPECT_GE(checker.min_zmp_ref_margin, 0.0);
  // Random commands reach the limits, where leg targets may clamp; report, do not hide.
  EXPECT_LT(checker.ik_limited, checker.cycles / 20);
}

TEST(WalkEngine, JointCommandsDriveALaggedSimulatorOntoTheTargets) {
  // With the simulator's one cycle of action latency, each target is met one
  // cycle after the command that aims at it, wherever speeds allow.
  WalkEngine e = make_engine();
  LaggedJoints sim(e.model());
  MeasuredState m;
  m.joints_valid = true;
  std::vector<nao::JointAngles> targets;
  int compared = 0, met = 0;
  for (int c = 0; c < 600; ++c) {
    m.joint_angle_rad = sim.q;
    const WalkCommand cmd =
        c < 100 ? WalkCommand{} : (c < 400 ? WalkCommand{0.2, 0, 0} : WalkCommand{});
    const WalkEngine::Output out = e.update(cmd, m, kDt);
    targets.push_back(out.target_rad);
    sim.step(out.velocity_radps);
    // After this step the simulator finished the step driven by command c-1.
    if (c < 50) continue;
    for (int j = 0; j < e.model().joint_count; ++j) {
      ++compared;
      if (std::abs(sim.q[j] - targets[c - 1][j]) < 1e-6) ++met;
    }
  }
  EXPECT_GT(met, 0.97 * compared);
}

TEST(WalkEngine, SetParamsKeepsGainsUnlessThePreviewChanged) {
  WalkEngine e = make_engine();
  const double gi = e.gains().G_i;
  WalkParams p = e.params();
  p.swing.step_height_m = 0.03;
  EXPECT_TRUE(e.set_params(p).empty());
  EXPECT_EQ(e.gains().G_i, gi);
  EXPECT_EQ(e.params().swing.step_height_m, 0.03);
  p.preview.com_height_m = 0.26;
  EXPECT_TRUE(e.set_params(p).empty());
  EXPECT_NE(e.gains().G_i, gi);
  p.preview.horizon_s = -1;
  const ParamErrors errors = e.set_params(p);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].key, "preview.horizon_s");
  EXPECT_EQ(e.params().preview.com_height_m, 0.26);  // unchanged on error
}

TEST(WalkEngine, CreateReportsEveryBadParameter) {
  WalkParams p;
  p.planner.step_period_s = 0.0;
  p.preview.r = -1;
  p.pose.torso_drop_m = 0.5;
  auto made = WalkEngine::create(p);
  ASSERT_TRUE(std::holds_alternative<ParamErrors>(made));
  const ParamErrors& errors = std::get<ParamErrors>(made);
  std::vector<std::string> keys;
  for (const ParamError& err : errors) keys.push_back(err.key);
  EXPECT_NE(std::find(keys.begin(), keys.end(), "planner.step_period_s"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "preview.r"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "pose.torso_drop_m"), keys.end());
  WalkParams bad_type;
  bad_type.engine.robot_type = 7;
  auto made2 = WalkEngine::create(bad_type);
  ASSERT_TRUE(std::holds_alternative<ParamErrors>(made2));
  EXPECT_EQ(std::get<ParamErrors>(made2)[0].key, "engine.robot_type");
}

TEST(WalkEngine, EveryRobotTypeWalksAndStops) {
  for (int type = 0; type < nao::kRobotTypeCount; ++type) {
    WalkParams p;
    p.engine.robot_type = type;
    WalkEngine e = make_engine(p);
    Checker checker(e);
    const WalkEngine::Output out = run(e, checker, {{1.0, {}}, {3.0, {0.3, 0.1, 0.3}}, {3.0, {}}});
    ASSERT_FALSE(HasFatalFailure()) << "type " << type;
    EXPECT_EQ(checker.ik_limited, 0) << "type " << type;
    EXPECT_EQ(out.phase, WalkPhase::kStanding) << "type " << type;
    EXPECT_EQ(out.joint_count, nao::joint_count(*nao::robot_type_from_int(type)));
  }
}

/// Heading of the commanded torso pose, G.
double planned_yaw(const WalkEngine::Output& out) {
  const Eigen::Matrix3d R = out.debug.T_ground_body.linear();
  return std::atan2(R(1, 0), R(0, 0));
}

/// A robot whose feet slip `slip_radps` of yaw while walking: its real heading is
/// the planned one minus the slip so far, reported in a field frame offset by 1 rad.
double walk_with_yaw_slip(double heading_gain, double slip_radps, double* odometry_error) {
  WalkParams p;
  p.engine.heading_gain_per_s = heading_gain;
  WalkEngine e = make_engine(p);
  MeasuredState m;
  m.yaw_valid = true;
  constexpr double kFieldOffset = 1.0;
  double slipped = 0.0, real = 0.0;
  WalkEngine::Output out;
  *odometry_error = 0.0;
  for (int c = 0; c < 600; ++c) {  // 1 s standing, then 11 s at 0.3 m/s
    const WalkCommand cmd = c < 50 ? WalkCommand{} : WalkCommand{0.3, 0, 0};
    if (!cmd.is_zero()) slipped += slip_radps * kDt;
    m.trunk_yaw_rad = wrap_angle(kFieldOffset + real);
    out = e.update(cmd, m, kDt);
    // The odometry heading is the measured one (this cycle's input), not the plan's.
    *odometry_error =
        std::max(*odometry_error, std::abs(wrap_angle(out.debug.odometry.yaw_rad - real)));
    real = wrap_angle(planned_yaw(out) - slipped);
  }
  EXPECT_EQ(out.phase, WalkPhase::kWalking);
  return real;
}

TEST(WalkEngine, HeadingHoldCancelsTheYawTheFeetSlip) {
  constexpr double kSlip = 1.0 * kDeg;  // per second, as measured walking straight on ODE
  double odometry_error = 0.0;
  // Without the hold the robot turns away by the slip: about 11 s x 1 deg/s.
  const double open_loop = walk_with_yaw_slip(0.0, kSlip, &odometry_error);
  EXPECT_LT(open_loop, -9.0 * kDeg);
  EXPECT_LT(odometry_error, 1e-9);
  // With it the heading stays within the P error slip / gain plus the quantum.
  const double held = walk_with_yaw_slip(2.0, kSlip, &odometry_error);
  EXPECT_LT(std::abs(held), 1.5 * kDeg);
  EXPECT_LT(odometry_error, 1e-9);
}

TEST(WalkEngine, LeggedOdometryFollowsTheMeasuredLegs) {
  // Two engines see the same lagged simulator; one replays its plan as odometry,
  // the other measures the torso through the legs from the sole on the ground.
  WalkParams p;
  WalkEngine plan_odo = make_engine(p);
  p.engine.kinematic_odometry = true;
  WalkEngine legged = make_engine(p);
  LaggedJoints sim(plan_odo.model());
  MeasuredState m;
  m.joints_valid = true;
  WalkEngine::Output a, b;
  double x_plan_walking = 0.0, x_legged_walking = 0.0;
  for (int c = 0; c < 500; ++c) {
    m.joint_angle_rad = sim.q;
    const WalkCommand cmd = c < 50 || c >= 400 ? WalkCommand{} : WalkCommand{0.2, 0.05, 0};
    a = plan_odo.update(cmd, m, kDt);
    b = legged.update(cmd, m, kDt);
    for (int j = 0; j < a.joint_count; ++j) ASSERT_EQ(a.velocity_radps[j], b.velocity_radps[j]);
    sim.step(a.velocity_radps);
    if (c == 300) {
      x_plan_walking = a.debug.odometry.x_m;
      x_legged_walking = b.debug.odometry.x_m;
    }
  }
  // Joints that track the plan: both agree (the legged one within the tracking
  // lag), and the walk covered about 0.2 m/s x 7 s.
  EXPECT_GT(a.debug.odometry.x_m, 1.0);
  EXPECT_NEAR(b.debug.odometry.x_m, a.debug.odometry.x_m, 0.03);
  EXPECT_NEAR(b.debug.odometry.y_m, a.debug.odometry.y_m, 0.03);
  EXPECT_NEAR(b.debug.odometry.yaw_rad, a.debug.odometry.yaw_rad, 0.01);
  // While walking too (mid-step, the torso between the feet).
  EXPECT_NEAR(x_legged_walking, x_plan_walking, 0.05);
}

}  // namespace
}  // namespace rc3d::walk

namespace rc3d::walk {
namespace {

WalkParams quick_set() {
  WalkParams p;
  p.planner.step_period_s = 0.16;
  p.planner.max_step_x_m = 0.2;
  p.swing.step_height_m = 0.04;
  p.preview.com_height_m = 0.25;
  p.pose.torso_drop_m = 0.06;
  p.balance.kp_pitch = 0.3;
  return p;
}

TEST(WalkEngine, RetuneWithTheSameParametersChangesNothing) {
  WalkEngine a = make_engine(), b = make_engine();
  for (int c = 0; c < 300; ++c) {
    const WalkCommand cmd = c < 20 ? WalkCommand{} : WalkCommand{0.3, 0.05, 0.2};
    if (c % 7 == 0) {
      ASSERT_TRUE(b.retune(b.params()).empty());
    }
    const auto oa = a.update(cmd, MeasuredState{}, kDt);
    const auto ob = b.update(cmd, MeasuredState{}, kDt);
    for (int j = 0; j < oa.joint_count; ++j) ASSERT_EQ(oa.target_rad[j], ob.target_rad[j]) << c;
  }
}

TEST(WalkEngine, RetuneWhileWalkingKeepsEveryInvariantAndTakesTheNewTiming) {
  // Walking at 0.3 m/s, the parameters move in 20 small steps to another set
  // (shorter steps, higher cart, deeper crouch), as a blend between per-motion
  // sets does: the walk stays continuous and valid, and the steps planned after
  // the commit lead take the new period.
  const WalkParams from = WalkParams{}, to = quick_set();
  WalkEngine e = make_engine(from);
  Checker checker(e);
  run(e, checker, {{1.0, {}}, {2.0, {0.3, 0, 0}}});
  ASSERT_FALSE(HasFatalFailure());
  const std::array<WalkParams, 2> sets{from, to};
  for (int k = 1; k <= 20; ++k) {
    const std::array<double, 2> w{1.0 - k / 20.0, k / 20.0};
    ASSERT_TRUE(e.retune(blend_params(sets, w)).empty());
    run(e, checker, {{0.05, {0.3, 0, 0}}});
    ASSERT_FALSE(HasFatalFailure());
  }
  run(e, checker, {{1.0, {0.3, 0, 0}}, {2.0, {}}});
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_EQ(e.params().planner.step_period_s, 0.16);
  EXPECT_NEAR(e.gains().G_i, compute_preview_gains(to.preview).G_i, 1e-12);
  EXPECT_GE(checker.min_zmp_ref_margin, 0.0);
  // The plan made after the retune: every walking step lasts the new period.
  WalkEngine f = make_engine(from);
  Checker again(f);
  run(f, again, {{1.0, {}}, {2.0, {0.3, 0, 0}}});
  ASSERT_TRUE(f.retune(to).empty());
  run(f, again, {{0.5, {0.3, 0, 0}}});
  ASSERT_FALSE(HasFatalFailure());
  const FootstepPlan& plan = f.planner().plan();
  const std::int64_t period = std::llround(0.16 / to.preview.dt_s);
  int checked = 0;
  for (int i = 1; i < plan.count; ++i) {
    if (plan.steps[i].kind != StepKind::kWalk) continue;
    EXPECT_EQ(plan.steps[i].end_tick - plan.steps[i].start_tick, period) << i;
    ++checked;
  }
  EXPECT_GT(checked, 3);
}

TEST(WalkEngine, RetuneRefusesWhatOnlyAResetMayChange) {
  WalkEngine e = make_engine();
  WalkParams p = e.params();
  p.engine.robot_type = 3;
  ParamErrors errors = e.retune(p);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].key, "engine.robot_type");
  p = e.params();
  p.preview.horizon_s = 1.5;
  errors = e.retune(p);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].key, "preview.horizon_s");
  p = e.params();
  p.planner.step_period_s = 7;
  EXPECT_FALSE(e.retune(p).empty());
  EXPECT_EQ(e.params().planner.step_period_s, WalkParams{}.planner.step_period_s);
}

}  // namespace
}  // namespace rc3d::walk
