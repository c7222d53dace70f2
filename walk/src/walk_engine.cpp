#include "rc3d/walk/walk_engine.hpp"

#include "rc3d/nao/frames.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rc3d::walk {
namespace {

using nao::Side;

nao::RobotModel model_for(const WalkParams& p) {
  return nao::make_robot_model(*nao::robot_type_from_int(p.engine.robot_type));
}

Eigen::Isometry3d sole_transform(const Eigen::Vector3d& p, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = p;
  return T;
}

Eigen::Isometry3d sole_transform(const Pose2& pose) {
  return sole_transform({pose.x_m, pose.y_m, 0.0}, pose.yaw_rad);
}

}  // namespace

ParamErrors validate(const WalkParams& p) {
  ParamErrors errors;
  check_ranges(p.engine, "engine", errors);
  if (!errors.empty()) return errors;  // the robot type is needed below
  const nao::RobotModel model = model_for(p);
  const nao::LegGeometry legs = nao::make_leg_geometry(model);
  auto append = [&errors](ParamErrors more) {
    errors.insert(errors.end(), more.begin(), more.end());
  };
  append(p.planner.validate("planner", model.hip_offset_x_m));
  append(p.zmp.validate("zmp", legs.sole_length_m, legs.sole_width_m));
  append(p.preview.validate("preview"));
  append(p.swing.validate("swing"));
  append(p.balance.validate("balance"));
  append(p.pose.validate("pose"));
  append(p.joint_control.validate("joint_control"));
  if (!errors.empty()) return errors;

  if (p.engine.max_dt_s < p.preview.dt_s)
    add_error(errors, "engine", "max_dt_s", "must be at least preview.dt_s");
  const double ticks_per_step = p.planner.step_period_s / p.preview.dt_s;
  if (ticks_per_step < 4) {
    std::ostringstream m;
    m << "one step must span at least 4 preview samples (step " << p.planner.step_period_s
      << " s, preview.dt_s " << p.preview.dt_s << " s)";
    add_error(errors, "planner", "step_period_s", m.str());
  }
  // The stand must be reachable by both legs.
  PoseSolver solver(p.pose, model);
  PoseSolver::Input standing;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const std::size_t si = static_cast<std::size_t>(nao::side_index(side));
    const double y =
        -nao::side_sign(side) * (model.hip_offset_x_m + p.planner.stance_width_extra_m);
    standing.T_ground_sole[si] = sole_transform({0.0, y, 0.0}, 0.0);
  }
  const PoseSolver::Output stand = solver.update(standing, 0.0);
  for (const nao::LegIkResult& r : stand.ik) {
    if (!r.reachable()) {
      std::ostringstream m;
      m << "the standing pose is not reachable (torso at "
        << model.standing_torso_height_m - p.pose.torso_drop_m << " m, leg IK status "
        << static_cast<int>(r.status) << ")";
      add_error(errors, "pose", "torso_drop_m", m.str());
      break;
    }
  }
  return errors;
}

std::variant<WalkEngine, ParamErrors> WalkEngine::create(const WalkParams& params) {
  ParamErrors errors = validate(params);
  if (!errors.empty()) return errors;
  return WalkEngine(params, compute_preview_gains(params.preview));
}

WalkEngine::WalkEngine(const WalkParams& p, PreviewGains gains)
    : params_(p),
      model_(model_for(p)),
      planner_(p.planner, model_.hip_offset_x_m, p.preview.dt_s, p.preview.horizon_samples()),
      zmp_(p.zmp, p.preview.horizon_samples()),
      preview_(p.preview, std::move(gains)),
      swing_(p.swing),
      balance_(p.balance),
      pose_(p.pose, model_),
      joints_(p.joint_control, model_),
      legs_(nao::make_leg_geometry(model_)) {
  reset();
}

ParamErrors WalkEngine::set_params(const WalkParams& params) {
  ParamErrors errors = validate(params);
  if (!errors.empty()) return errors;
  PreviewGains gains =
      params.preview == params_.preview ? preview_.gains() : compute_preview_gains(params.preview);
  *this = WalkEngine(params, std::move(gains));
  return {};
}

ParamErrors WalkEngine::retune(const WalkParams& params) {
  ParamErrors errors = validate(params);
  if (!errors.empty()) return errors;
  if (params.engine.robot_type != params_.engine.robot_type)
    add_error(errors, "engine", "robot_type", "cannot change while walking (use set_params)");
  if (params.preview.dt_s != params_.preview.dt_s)
    add_error(errors, "preview", "dt_s", "cannot change while walking (use set_params)");
  if (params.preview.horizon_samples() != params_.preview.horizon_samples())
    add_error(errors, "preview", "horizon_s", "cannot change while walking (use set_params)");
  if (!errors.empty()) return errors;
  if (!(params.preview == params_.preview))
    preview_.retune(params.preview, compute_preview_gains(params.preview));
  planner_.retune(params.planner);
  zmp_.retune(params.zmp);
  swing_.retune(params.swing);
  balance_.retune(params.balance);
  pose_.retune(params.pose);
  joints_.retune(params.joint_control, model_);
  params_ = params;
  return {};
}

void WalkEngine::reset() {
  planner_.reset();
  zmp_.reset();
  swing_.reset();
  balance_.reset();
  pose_.reset();
  joints_.reset();
  tick_ = 0;
  tick_remainder_s_ = 0.0;
  started_ = false;
  blend_elapsed_s_ = 0.0;
  have_yaw_ = false;
  yaw_offset_rad_ = 0.0;
  yaw_ref_rad_ = 0.0;
  have_plan_pose_ = false;
  have_anchor_ = false;
  anchor_side_ = Side::kLeft;
  anchor_sole_ = Pose2{};
  last_plan_pose_ = Pose2{};
  odometry_ = Pose2{};
  // Cart at rest over the standing ZMP.
  preview_.reset(zmp_.sample(planner_.plan(), 0));
  last_ = Output{};
  last_.joint_count = model_.joint_count;
}

Pose2 WalkEngine::legged_odometry(const MeasuredState& m, Support planned_support,
                                  const Pose2& heading_source) {
  // Each sole in the torso's yaw-aligned level frame (torso at the origin,
  // heading along x), from the measured leg angles and trunk tilt.
  const Eigen::Matrix3d R_level_body =
      m.trunk_valid && std::isfinite(m.trunk_roll_rad) && std::isfinite(m.trunk_pitch_rad)
          ? nao::tilt_rotation(m.trunk_roll_rad, m.trunk_pitch_rad)
          : Eigen::Matrix3d::Identity();
  auto sole_in_torso = [&](Side side) {
    const Eigen::Isometry3d T_body_sole =
        nao::to_walk(nao::leg_fk(legs_, side, nao::leg_angles(m.joint_angle_rad, side)));
    const Eigen::Vector3d p = R_level_body * T_body_sole.translation();
    const Eigen::Matrix3d R = R_level_body * T_body_sole.linear();
    return Pose2{p.x(), p.y(), std::atan2(R(1, 0), R(0, 0))};
  };
  // The torso heading: the measured one (heading_source carries it when the
  // yaw is valid), else the anchor sole's.
  const bool yaw_ok = m.yaw_valid && std::isfinite(m.trunk_yaw_rad);
  auto torso_from = [&](const Pose2& sole_world, const Pose2& sole_local) {
    const double yaw =
        yaw_ok ? heading_source.yaw_rad : wrap_angle(sole_world.yaw_rad - sole_local.yaw_rad);
    const Pose2 heading{0.0, 0.0, yaw};
    const Eigen::Vector2d p = heading.apply(sole_local.position());
    return Pose2{sole_world.x_m - p.x(), sole_world.y_m - p.y(), yaw};
  };
  if (!have_anchor_) {
    have_anchor_ = true;
    anchor_side_ = Side::kLeft;
    anchor_sole_ = heading_source.compose(sole_in_torso(anchor_side_));
  }
  Pose2 torso = torso_from(anchor_sole_, sole_in_torso(anchor_side_));
  // Hand over to the other sole once the anchor is off the ground and the other
  // one on it (FRP contacts; the planned support when the agent has none).
  const Side other = anchor_side_ == Side::kLeft ? Side::kRight : Side::kLeft;
  const std::optional<bool>& c_anchor =
      anchor_side_ == Side::kLeft ? m.left_foot_contact : m.right_foot_contact;
  const std::optional<bool>& c_other =
      anchor_side_ == Side::kLeft ? m.right_foot_contact : m.left_foot_contact;
  bool hand_over;
  if (c_anchor.has_value() && c_other.has_value()) {
    hand_over = !*c_anchor && *c_other;
  } else {
    const Support other_support = other == Side::kLeft ? Support::kLeft : Support::kRight;
    hand_over = planned_support == other_support;
  }
  if (hand_over) {
    const Pose2 local = sole_in_torso(other);
    const Pose2 heading{torso.x_m, torso.y_m, torso.yaw_rad};
    anchor_sole_ = heading.compose(local);
    anchor_side_ = other;
  }
  return torso;
}

WalkEngine::Output WalkEngine::update(const Input& in, double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) return rejected_dt();
  Output out;
  out.joint_count = model_.joint_count;
  if (dt_s > params_.engine.max_dt_s) {
    dt_s = params_.engine.max_dt_s;
    out.dt_clamped = true;
  }
  const MeasuredState& m = in.measured;
  if (!started_) {
    started_ = true;
    blend_from_ = m.joints_valid ? m.joint_angle_rad : nao::JointAngles{};
    blend_elapsed_s_ = 0.0;
  }
  const bool initialising = blend_elapsed_s_ < params_.engine.init_blend_s;
  if (!in.command.is_finite()) out.command_rejected = true;
  const WalkCommand command = initialising || out.command_rejected ? WalkCommand{} : in.command;

  // The pipeline of the paper (§2), with the heading hold in front of it.
  const HeadingHold heading = hold_heading(command, m, dt_s);
  const FootPlanner::Output planned = planner_.update({heading.planner_command, tick_}, dt_s);
  const FootstepPlan& plan = *planned.plan;
  const PreviewController::Output& cart = run_preview(plan, dt_s);
  const FeetAtTick feet = feet_at_tick(plan, initialising, dt_s);
  out.phase = feet.phase;
  out.support = feet.support;
  const ActiveBalance::Output bal = balance_.update(  // §2.3, on the measured trunk tilt
      {m.trunk_roll_rad, m.trunk_pitch_rad, m.trunk_valid, 0.0, pose_.torso_pitch_rad()},
      dt_s);
  const PoseSolver::Output pose = solve_pose(cart, feet, bal, dt_s);
  nao::JointAngles target = pose.q_rad;
  if (initialising) blend_from_measured(target, dt_s);
  const JointController::Output cmd =
      joints_.update({target, m.joint_angle_rad, m.joints_valid}, dt_s);
  out.velocity_radps = cmd.velocity_radps;
  out.target_rad = cmd.target_rad;
  out.ik_limited = !pose.ik[0].reachable() || !pose.ik[1].reachable();
  track_odometry(m, pose.T_ground_body, feet.torso_yaw_rad, out.support, initialising);

  WalkDebug& d = out.debug;
  d.tick = tick_;
  d.time_s = static_cast<double>(tick_) * params_.preview.dt_s;
  d.walk_vector = planned.velocity;
  d.zmp_ref_m = cart.zmp_ref_m;
  d.zmp_model_m = cart.zmp_model_m;
  d.com_m = cart.com_m;
  d.com_vel_mps = cart.com_vel_mps;
  d.com_pose_m = pose.com_m;
  d.T_ground_sole = feet.T_ground_sole;
  d.T_ground_body = pose.T_ground_body;
  d.odometry = odometry_;
  d.heading_error_rad = heading.error_rad;
  d.heading_correction_radps = heading.correction_radps;
  d.balance = bal;
  d.ik = pose.ik;
  d.plan = plan;
  last_ = out;
  return out;
}

WalkEngine::Output WalkEngine::rejected_dt() const {
  Output out = last_;
  out.velocity_radps.fill(0.0);  // hold every joint where it is
  out.dt_rejected = true;
  out.dt_clamped = false;
  return out;
}

WalkEngine::HeadingHold WalkEngine::hold_heading(const WalkCommand& command,
                                                 const MeasuredState& m, double dt_s) {
  // Beyond the paper: the measured heading follows the integral of the
  // commanded turn rate; the yaw the feet slip is turned back.
  HeadingHold hold{command, 0.0, 0.0};
  const bool yaw_usable = m.yaw_valid && std::isfinite(m.trunk_yaw_rad) && have_yaw_;
  if (!yaw_usable) return hold;
  const double measured_yaw = wrap_angle(m.trunk_yaw_rad - yaw_offset_rad_);
  if (command.is_zero()) {
    yaw_ref_rad_ = measured_yaw;  // standing: hold nothing
    return hold;
  }
  yaw_ref_rad_ = wrap_angle(yaw_ref_rad_ + command.omega_radps * dt_s);
  hold.error_rad = wrap_angle(yaw_ref_rad_ - measured_yaw);
  const double cap = params_.engine.heading_max_radps;
  // Quantised so that the planner re-plans only when the correction moved.
  constexpr double kQuantum_radps = 0.02;
  hold.correction_radps =
      kQuantum_radps *
      std::round(std::clamp(params_.engine.heading_gain_per_s * hold.error_rad, -cap, cap) /
                 kQuantum_radps);
  hold.planner_command.omega_radps += hold.correction_radps;
  return hold;
}

const PreviewController::Output& WalkEngine::run_preview(const FootstepPlan& plan, double dt_s) {
  // The ZMP reference window (§2.2) and the cart-table preview controller
  // (§2.2.1, eqs. (4)-(11)) run at the preview rate, several ticks per cycle.
  const double tick_s = params_.preview.dt_s;
  tick_remainder_s_ += dt_s;
  const auto n = static_cast<std::int64_t>(std::floor(tick_remainder_s_ / tick_s + 1e-6));
  tick_remainder_s_ = std::max(0.0, tick_remainder_s_ - static_cast<double>(n) * tick_s);
  for (std::int64_t i = 0; i < n; ++i) {
    const ZmpReference::Output window = zmp_.update({&plan, tick_}, tick_s);
    preview_.update({window.x_m, window.y_m}, tick_s);
    ++tick_;
  }
  return preview_.output();
}

WalkEngine::FeetAtTick WalkEngine::feet_at_tick(const FootstepPlan& plan, bool initialising,
                                                double dt_s) {
  const Footstep* step = plan.step_at(tick_);
  if (step == nullptr) return standing_feet(plan, tick_, initialising);
  // Stepping: the support sole fixed, the other one still in double support
  // or on its swing Bézier.
  FeetAtTick feet;
  const std::size_t sup = static_cast<std::size_t>(nao::side_index(step->support));
  const std::size_t oth = 1 - sup;
  feet.T_ground_sole[sup] = sole_transform(step->support_sole);
  double other_yaw = step->swing_from.yaw_rad;
  if (tick_ < step->lift_tick || step->kind == StepKind::kStop) {
    feet.T_ground_sole[oth] = sole_transform(step->swing_from);
    feet.support = Support::kDouble;
  } else {
    const double ssp = static_cast<double>(step->end_tick - step->lift_tick);
    const SwingFoot::Output sw =
        swing_.update({step->swing_from, step->swing_to,
                       static_cast<double>(tick_ - step->lift_tick) / ssp,
                       ssp * params_.preview.dt_s},
                      dt_s);
    feet.T_ground_sole[oth] = sole_transform(sw.p_ground_m, sw.yaw_rad);
    other_yaw = sw.yaw_rad;
    feet.support = step->support == Side::kLeft ? Support::kLeft : Support::kRight;
  }
  feet.torso_yaw_rad =
      step->support_sole.yaw_rad + 0.5 * wrap_angle(other_yaw - step->support_sole.yaw_rad);
  feet.phase = step->kind == StepKind::kStop ? WalkPhase::kStopping : WalkPhase::kWalking;
  return feet;
}

WalkEngine::FeetAtTick WalkEngine::standing_feet(const FootstepPlan& plan, std::int64_t tick,
                                                 bool initialising) {
  // The plan's feet, or where the last planned step left them once the plan
  // has started.
  Pose2 left = plan.left_sole, right = plan.right_sole;
  if (plan.count > 0 && tick >= plan.steps[0].start_tick) {
    const Footstep& last = plan.steps[static_cast<std::size_t>(plan.count - 1)];
    const Pose2 landed = last.kind == StepKind::kWalk ? last.swing_to : last.swing_from;
    (last.support == Side::kLeft ? left : right) = last.support_sole;
    (last.support == Side::kLeft ? right : left) = landed;
  }
  FeetAtTick feet;
  feet.T_ground_sole[0] = sole_transform(left);
  feet.T_ground_sole[1] = sole_transform(right);
  feet.torso_yaw_rad = left.yaw_rad + 0.5 * wrap_angle(right.yaw_rad - left.yaw_rad);
  feet.phase = initialising ? WalkPhase::kInitialising : WalkPhase::kStanding;
  feet.support = Support::kDouble;
  return feet;
}

PoseSolver::Output WalkEngine::solve_pose(const PreviewController::Output& cart,
                                          const FeetAtTick& feet, const ActiveBalance::Output& bal,
                                          double dt_s) {
  // The whole-body pose that puts the CoM where the cart is, the soles where
  // the planner wants them, turned by active balance (§2.3), and its leg IK.
  PoseSolver::Input pin;
  pin.com_m = cart.com_m;
  pin.T_ground_sole = feet.T_ground_sole;
  pin.torso_yaw_rad = feet.torso_yaw_rad;
  pin.balance_roll_rad = bal.roll_correction_rad;
  pin.balance_pitch_rad = bal.pitch_correction_rad;
  return pose_.update(pin, dt_s);
}

void WalkEngine::blend_from_measured(nao::JointAngles& target, double dt_s) {
  // After a reset: from the joints measured at the first update to the stand,
  // along a smoothstep over engine.init_blend_s.
  blend_elapsed_s_ += dt_s;
  const double a =
      std::clamp(blend_elapsed_s_ / std::max(params_.engine.init_blend_s, 1e-9), 0.0, 1.0);
  const double s = a * a * (3.0 - 2.0 * a);
  for (int j = 0; j < model_.joint_count; ++j) {
    const std::size_t i = static_cast<std::size_t>(j);
    target[i] = blend_from_[i] + s * (target[i] - blend_from_[i]);
  }
}

void WalkEngine::track_odometry(const MeasuredState& m, const Eigen::Isometry3d& T_ground_body,
                                double torso_yaw_rad, Support support, bool initialising) {
  // The planned torso motion of this cycle, in the torso's frame, composed
  // onto the measured heading when there is one.
  const Pose2 plan_pose{T_ground_body.translation().x(), T_ground_body.translation().y(),
                        wrap_angle(torso_yaw_rad)};
  if (!have_plan_pose_) {
    odometry_ = plan_pose;
    have_plan_pose_ = true;
  } else {
    odometry_ = odometry_.compose(last_plan_pose_.relative(plan_pose));
  }
  last_plan_pose_ = plan_pose;
  if (m.yaw_valid && std::isfinite(m.trunk_yaw_rad)) {
    if (!have_yaw_) {
      have_yaw_ = true;
      yaw_offset_rad_ = wrap_angle(m.trunk_yaw_rad - odometry_.yaw_rad);
      yaw_ref_rad_ = odometry_.yaw_rad;
    }
    odometry_.yaw_rad = wrap_angle(m.trunk_yaw_rad - yaw_offset_rad_);
  }
  if (params_.engine.kinematic_odometry && m.joints_valid && !initialising)
    odometry_ = legged_odometry(m, support, odometry_);
}

}  // namespace rc3d::walk
