#include "rc3d/walk/foot_planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rc3d::walk {
namespace {

double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

double swing_sign(nao::Side support) {
  return support == nao::Side::kRight ? 1.0 : -1.0;
}

}  // namespace

ParamErrors FootPlannerParams::validate(std::string_view section, double half_spacing_m) const {
  ParamErrors errors;
  check_ranges(*this, section, errors);
  if (!errors.empty()) return errors;
  if (!(min_step_x_m < max_step_x_m))
    add_error(errors, section, "min_step_x_m", "must be below max_step_x_m (A < B)");
  if (!(min_step_y_m + min_y_per_turn_m_per_rad * max_step_turn_rad <= max_step_y_m)) {
    std::ostringstream m;
    m << "min_step_y_m + min_y_per_turn_m_per_rad * max_step_turn_rad = "
      << min_step_y_m + min_y_per_turn_m_per_rad * max_step_turn_rad
      << " m must not exceed max_step_y_m = " << max_step_y_m << " m (C < D at every turn)";
    add_error(errors, section, "min_step_y_m", m.str());
  }
  if (half_spacing_m > 0) {
    const double neutral = 2.0 * (half_spacing_m + stance_width_extra_m);
    if (neutral < min_step_y_m || neutral > max_step_y_m) {
      std::ostringstream m;
      m << "the neutral foot spacing " << neutral << " m (robot hip offset " << half_spacing_m
        << " m + stance_width_extra_m) must lie in [min_step_y_m, max_step_y_m] = [" << min_step_y_m
        << ", " << max_step_y_m << "] m";
      add_error(errors, section, "stance_width_extra_m", m.str());
    }
    if (neutral <= 0) add_error(errors, section, "stance_width_extra_m", "feet would cross");
  }
  return errors;
}

const Footstep* FootstepPlan::step_at(std::int64_t tick) const {
  for (int i = 0; i < count; ++i) {
    const Footstep& s = steps[static_cast<std::size_t>(i)];
    if (tick < s.start_tick) return nullptr;
    if (tick < s.end_tick) return &s;
  }
  return nullptr;
}

FootPlanner::FootPlanner(const FootPlannerParams& params, double half_spacing_m, double tick_s,
                         int horizon_ticks)
    : params_(params),
      model_half_spacing_m_(half_spacing_m),
      half_spacing_m_(half_spacing_m + params.stance_width_extra_m),
      tick_s_(tick_s),
      horizon_ticks_(horizon_ticks) {
  derive_ticks();
  reset();
}

void FootPlanner::retune(const FootPlannerParams& params) {
  params_ = params;
  half_spacing_m_ = model_half_spacing_m_ + params.stance_width_extra_m;
  derive_ticks();
  replan_due_ = true;
}

void FootPlanner::derive_ticks() {
  step_ticks_ = std::max<std::int64_t>(2, ticks(params_.step_period_s));
  dsp_ticks_ = std::clamp<std::int64_t>(
      std::llround(params_.double_support_ratio * static_cast<double>(step_ticks_)), 0,
      step_ticks_ - 1);
  start_delay_ticks_ = ticks(params_.start_delay_s);
  start_shift_ticks_ = std::max(dsp_ticks_, ticks(params_.start_shift_s));
  commit_lead_ticks_ = ticks(params_.commit_lead_s);
  stop_shift_ticks_ = std::max<std::int64_t>(1, ticks(params_.stop_shift_s));
  // Cover the horizon plus what one engine update (up to 0.1 s) consumes and a step.
  coverage_ticks_ = horizon_ticks_ + 2 * step_ticks_ + ticks(0.1) + 2;
}

std::int64_t FootPlanner::ticks(double seconds) const {
  return std::llround(seconds / tick_s_);
}

void FootPlanner::reset() {
  const std::uint64_t revision = plan_.revision + 1;
  plan_ = FootstepPlan{};
  plan_.revision = revision;
  plan_.left_sole = {0.0, half_spacing_m_, 0.0};
  plan_.right_sole = {0.0, -half_spacing_m_, 0.0};
  plan_.ends_standing = true;
  planned_with_ = WalkCommand{};
  replan_due_ = false;
}

Pose2 FootPlanner::target(nao::Side support, const Pose2& support_sole,
                          const WalkCommand& v) const {
  const double sigma = swing_sign(support);
  const double d = half_spacing_m_;
  const double T = params_.step_period_s;
  // Reference point at half the foot spacing, 90° from the support foot (§2.1).
  const Pose2 reference = support_sole.compose({0.0, sigma * d, 0.0});
  // Leading leg takes the lateral and turning parts (see the header).
  const double vy = v.vy_mps * sigma > 0 ? 2.0 * v.vy_mps : 0.0;
  const double omega = v.omega_radps * sigma > 0 ? 2.0 * v.omega_radps : 0.0;
  // Next CoM pose = reference ⊕ T·v; the footstep is rotated about that frame.
  const Pose2 com_next = reference.compose({v.vx_mps * T, vy * T, omega * T});
  const Pose2 wanted = com_next.compose({0.0, sigma * d, 0.0});

  Pose2 delta = support_sole.relative(wanted);
  const double turn =
      std::clamp(sigma * delta.yaw_rad, -params_.max_step_turn_in_rad, params_.max_step_turn_rad);
  delta.yaw_rad = sigma * turn;
  delta.x_m = std::clamp(delta.x_m, params_.min_step_x_m, params_.max_step_x_m);
  const double min_lateral =
      params_.min_step_y_m + params_.min_y_per_turn_m_per_rad * std::abs(turn);
  delta.y_m = sigma * std::clamp(sigma * delta.y_m, min_lateral, params_.max_step_y_m);
  return support_sole.compose(delta);
}

bool FootPlanner::within_limits(nao::Side support, const Pose2& support_sole, const Pose2& target,
                                double tol) const {
  const double sigma = swing_sign(support);
  const Pose2 delta = support_sole.relative(target);
  const double turn = sigma * delta.yaw_rad;
  const double lateral = sigma * delta.y_m;
  const double min_lateral =
      params_.min_step_y_m + params_.min_y_per_turn_m_per_rad * std::abs(turn);
  return delta.x_m >= params_.min_step_x_m - tol && delta.x_m <= params_.max_step_x_m + tol &&
         lateral >= min_lateral - tol && lateral <= params_.max_step_y_m + tol &&
         turn >= -params_.max_step_turn_in_rad - tol && turn <= params_.max_step_turn_rad + tol;
}

FootPlanner::Output FootPlanner::update(const Input& in, double dt_s) {
  Output out;
  out.plan = &plan_;
  if (!(std::isfinite(dt_s) && dt_s > 0.0 && dt_s <= 1.0)) {
    out.dt_rejected = true;
    out.velocity = plan_.velocity;
    return out;
  }
  WalkCommand cmd = in.command;
  if (!cmd.is_finite()) {
    cmd = WalkCommand{};
    out.command_rejected = true;
  }
  cmd.vx_mps = std::clamp(cmd.vx_mps, -params_.max_vx_back_mps, params_.max_vx_mps);
  cmd.vy_mps = std::clamp(cmd.vy_mps, -params_.max_vy_mps, params_.max_vy_mps);
  cmd.omega_radps = std::clamp(cmd.omega_radps, -params_.max_omega_radps, params_.max_omega_radps);
  WalkCommand& v = plan_.velocity;
  v.vx_mps = approach(v.vx_mps, cmd.vx_mps, params_.max_accel_x_mps2 * dt_s);
  v.vy_mps = approach(v.vy_mps, cmd.vy_mps, params_.max_accel_y_mps2 * dt_s);
  v.omega_radps = approach(v.omega_radps, cmd.omega_radps, params_.max_accel_omega_radps2 * dt_s);

  // Retire finished steps; the feet are where those steps put them.
  int retired = 0;
  while (retired < plan_.count &&
         plan_.steps[static_cast<std::size_t>(retired)].end_tick <= in.now_tick) {
    const Footstep& s = plan_.steps[static_cast<std::size_t>(retired)];
    if (s.kind == StepKind::kWalk) {
      (s.swing() == nao::Side::kLeft ? plan_.left_sole : plan_.right_sole) = s.swing_to;
    }
    ++retired;
  }
  if (retired > 0) {
    std::copy(plan_.steps.begin() + retired, plan_.steps.begin() + plan_.count,
              plan_.steps.begin());
    plan_.count -= retired;
    if (plan_.count == 0) plan_.ends_standing = true;
  }

  if (replan_due_ || !(v == planned_with_) || (plan_.count == 0 && !v.is_zero())) {
    replan_due_ = false;
    replan(in.now_tick);
  } else {
    while (!plan_.ends_standing &&
           plan_.steps[static_cast<std::size_t>(plan_.count - 1)].end_tick <
               in.now_tick + coverage_ticks_ &&
           append_step(in.now_tick)) {
    }
  }
  out.velocity = v;
  return out;
}

void FootPlanner::replan(std::int64_t now_tick) {
  // Steps that start within the commit lead are kept; everything after them is
  // redone. A start from standing that is still waiting keeps its start tick.
  int keep = 0;
  while (keep < plan_.count &&
         plan_.steps[static_cast<std::size_t>(keep)].start_tick <= now_tick + commit_lead_ticks_)
    ++keep;
  pending_start_tick_ = (keep == 0 && plan_.count > 0 && plan_.steps[0].from_standing)
                            ? plan_.steps[0].start_tick
                            : -1;
  plan_.count = keep;
  plan_.ends_standing =
      keep > 0 && plan_.steps[static_cast<std::size_t>(keep - 1)].kind == StepKind::kStop;
  while (!plan_.ends_standing &&
         (plan_.count == 0 || plan_.steps[static_cast<std::size_t>(plan_.count - 1)].end_tick <
                                  now_tick + coverage_ticks_) &&
         append_step(now_tick)) {
  }
  if (plan_.count == 0) plan_.ends_standing = true;
  ++plan_.revision;
  planned_with_ = plan_.velocity;
}

bool FootPlanner::append_step(std::int64_t now_tick) {
  if (plan_.count >= FootstepPlan::kCapacity) return false;
  const WalkCommand& v = plan_.velocity;
  Footstep s;
  s.velocity = v;
  if (plan_.count == 0) {
    if (v.is_zero()) return false;  // keep standing
    // The leading foot swings first.
    const bool swing_left = v.vy_mps > 0 || (v.vy_mps == 0 && v.omega_radps >= 0);
    s.support = swing_left ? nao::Side::kRight : nao::Side::kLeft;
    s.support_sole = swing_left ? plan_.right_sole : plan_.left_sole;
    s.swing_from = swing_left ? plan_.left_sole : plan_.right_sole;
    s.from_standing = true;
    s.start_tick = pending_start_tick_ >= 0 ? pending_start_tick_ : now_tick + start_delay_ticks_;
  } else {
    const Footstep& last = plan_.steps[static_cast<std::size_t>(plan_.count - 1)];
    if (last.kind == StepKind::kStop) {
      plan_.ends_standing = true;
      return false;
    }
    s.support = last.swing();
    s.support_sole = last.swing_to;
    s.swing_from = last.support_sole;
    s.start_tick = last.end_tick;
    if (v.is_zero()) {
      const Pose2 neutral = target(s.support, s.support_sole, WalkCommand{});
      const Pose2 d = neutral.relative(s.swing_from);
      if (std::hypot(d.x_m, d.y_m) < 1e-6 && std::abs(d.yaw_rad) < 1e-6) {
        s.kind = StepKind::kStop;
        s.swing_to = s.swing_from;
        s.lift_tick = s.end_tick = s.start_tick + stop_shift_ticks_;
        plan_.steps[static_cast<std::size_t>(plan_.count++)] = s;
        plan_.ends_standing = true;
        return false;
      }
    }
  }
  s.kind = StepKind::kWalk;
  s.swing_to = target(s.support, s.support_sole, v);
  s.lift_tick = s.start_tick + (s.from_standing ? start_shift_ticks_ : dsp_ticks_);
  s.end_tick = s.lift_tick + (step_ticks_ - dsp_ticks_);
  plan_.steps[static_cast<std::size_t>(plan_.count++)] = s;
  plan_.ends_standing = false;
  return true;
}

}  // namespace rc3d::walk
