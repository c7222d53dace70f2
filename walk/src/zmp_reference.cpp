#include "rc3d/walk/zmp_reference.hpp"

#include <cmath>
#include <sstream>

namespace rc3d::walk {

ParamErrors ZmpParams::validate(std::string_view section, double sole_length_m,
                                double sole_width_m) const {
  ParamErrors errors;
  check_ranges(*this, section, errors);
  if (!errors.empty() || sole_length_m <= 0) return errors;
  // Keep the reference at least 1 cm inside the sole.
  constexpr double kMargin_m = 0.01;
  if (std::abs(offset_x_m) > sole_length_m / 2 - kMargin_m) {
    std::ostringstream m;
    m << offset_x_m << " m puts the ZMP within " << kMargin_m << " m of the toe or heel (sole "
      << sole_length_m << " m long)";
    add_error(errors, section, "offset_x_m", m.str());
  }
  if (std::abs(offset_inward_m) > sole_width_m / 2 - kMargin_m) {
    std::ostringstream m;
    m << offset_inward_m << " m puts the ZMP within " << kMargin_m << " m of the sole's edge (sole "
      << sole_width_m << " m wide)";
    add_error(errors, section, "offset_inward_m", m.str());
  }
  return errors;
}

ZmpReference::ZmpReference(const ZmpParams& params, int horizon_samples)
    : params_(params),
      n_(horizon_samples),
      size_(horizon_samples + 1),
      x_(static_cast<std::size_t>(2 * size_), 0.0),
      y_(static_cast<std::size_t>(2 * size_), 0.0) {}

void ZmpReference::reset() {
  initialised_ = false;
  head_ = 0;
}

Eigen::Vector2d ZmpReference::foot_centre(const Pose2& sole, nao::Side side) const {
  const double inward =
      side == nao::Side::kLeft ? -params_.offset_inward_m : params_.offset_inward_m;
  return sole.apply({params_.offset_x_m, inward});
}

Eigen::Vector2d ZmpReference::sample(const FootstepPlan& plan, std::int64_t tick) const {
  auto midpoint = [&](const Pose2& left, const Pose2& right) -> Eigen::Vector2d {
    return 0.5 * (foot_centre(left, nao::Side::kLeft) + foot_centre(right, nao::Side::kRight));
  };
  auto pair_midpoint = [&](const Footstep& s) -> Eigen::Vector2d {
    return s.support == nao::Side::kLeft ? midpoint(s.support_sole, s.swing_from)
                                         : midpoint(s.swing_from, s.support_sole);
  };
  const Footstep* s = plan.step_at(tick);
  if (s == nullptr) {
    if (plan.count == 0 || tick < plan.steps[0].start_tick)
      return midpoint(plan.left_sole, plan.right_sole);
    const Footstep& last = plan.steps[static_cast<std::size_t>(plan.count - 1)];
    return last.kind == StepKind::kStop ? pair_midpoint(last)
                                        : foot_centre(last.support_sole, last.support);
  }
  const Eigen::Vector2d to =
      s->kind == StepKind::kStop ? pair_midpoint(*s) : foot_centre(s->support_sole, s->support);
  if (tick >= s->lift_tick) return to;
  const Eigen::Vector2d from =
      s->from_standing ? pair_midpoint(*s) : foot_centre(s->swing_from, s->swing());
  const double a =
      static_cast<double>(tick - s->start_tick) / static_cast<double>(s->lift_tick - s->start_tick);
  return from + a * (to - from);
}

void ZmpReference::write(int logical, const Eigen::Vector2d& v) {
  const int i = (head_ + logical) % size_;
  x_[static_cast<std::size_t>(i)] = x_[static_cast<std::size_t>(i + size_)] = v.x();
  y_[static_cast<std::size_t>(i)] = y_[static_cast<std::size_t>(i + size_)] = v.y();
}

ZmpReference::Output ZmpReference::make_output(bool rewritten) const {
  Output out;
  out.x_m = std::span<const double>(x_.data() + head_, static_cast<std::size_t>(size_));
  out.y_m = std::span<const double>(y_.data() + head_, static_cast<std::size_t>(size_));
  out.current_m = {out.x_m[0], out.y_m[0]};
  out.rewritten = rewritten;
  return out;
}

ZmpReference::Output ZmpReference::update(const Input& in, double dt_s) {
  if (in.plan == nullptr || !(std::isfinite(dt_s) && dt_s >= 0.0)) {
    Output out = make_output(false);
    out.ok = false;
    return out;
  }
  const FootstepPlan& plan = *in.plan;
  const bool rewrite = !initialised_ || plan.revision != revision_ || in.tick < start_tick_ ||
                       in.tick - start_tick_ > n_;
  if (rewrite) {
    head_ = 0;
    for (int i = 0; i < size_; ++i) write(i, sample(plan, in.tick + i));
    start_tick_ = in.tick;
    revision_ = plan.revision;
    initialised_ = true;
    return make_output(true);
  }
  while (start_tick_ < in.tick) {
    // The oldest sample leaves at head_; the new last one takes its slot.
    const Eigen::Vector2d v = sample(plan, start_tick_ + size_);
    x_[static_cast<std::size_t>(head_)] = x_[static_cast<std::size_t>(head_ + size_)] = v.x();
    y_[static_cast<std::size_t>(head_)] = y_[static_cast<std::size_t>(head_ + size_)] = v.y();
    head_ = (head_ + 1) % size_;
    ++start_tick_;
  }
  return make_output(false);
}

}  // namespace rc3d::walk
