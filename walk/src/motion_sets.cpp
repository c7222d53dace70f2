#include "rc3d/walk/motion_sets.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

namespace rc3d::walk {
namespace {

/// Every field of `p` as a number, in the fields() order of every section.
std::vector<double> flatten(const WalkParams& p) {
  std::vector<double> out;
  WalkParams::sections(p, [&](std::string_view, const auto& section) {
    std::decay_t<decltype(section)>::fields(section, [&](const auto& value, const ParamSpec&) {
      out.push_back(static_cast<double>(value));
    });
  });
  return out;
}

}  // namespace

WalkParams blend_params(std::span<const WalkParams> sets, std::span<const double> weights) {
  if (sets.empty()) return {};
  std::vector<double> w(sets.size(), 0.0);
  std::size_t heaviest = 0;
  double total = 0.0;
  for (std::size_t i = 0; i < sets.size() && i < weights.size(); ++i) {
    w[i] = std::isfinite(weights[i]) ? std::max(weights[i], 0.0) : 0.0;
    total += w[i];
    if (w[i] > w[heaviest]) heaviest = i;
  }
  if (!(total > 0.0)) return sets.front();
  WalkParams out = sets[heaviest];
  std::vector<double> mean(flatten(out).size(), 0.0);
  for (std::size_t i = 0; i < sets.size(); ++i) {
    if (w[i] == 0.0) continue;
    const std::vector<double> f = flatten(sets[i]);
    for (std::size_t k = 0; k < mean.size(); ++k) mean[k] += w[i] / total * f[k];
  }
  std::size_t k = 0;
  WalkParams::sections(out, [&](std::string_view, auto& section) {
    std::decay_t<decltype(section)>::fields(section, [&](auto& value, const ParamSpec&) {
      if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) value = mean[k];
      ++k;
    });
  });
  return out;
}

MotionSets::MotionSets(const std::array<WalkParams, kMotionCount>& sets,
                       const MotionSetsParams& params)
    : sets_(sets), params_(params) {
  reset();
}

void MotionSets::reset() {
  weights_ = {};
  weights_[static_cast<std::size_t>(Motion::kBase)] = 1.0;
  blended_weights_ = weights_;
  blended_ = set(Motion::kBase);
}

std::array<double, kMotionCount> MotionSets::target_weights(const WalkCommand& c) const {
  std::array<double, kMotionCount> w{};
  if (!c.is_finite()) return w;
  const auto share = [](double v, double top) { return top > 0.0 ? v / top : 0.0; };
  w[0] = share(std::max(c.vx_mps, 0.0), set(Motion::kForward).planner.max_vx_mps);
  w[1] = share(std::max(-c.vx_mps, 0.0), set(Motion::kBackward).planner.max_vx_back_mps);
  w[2] = share(std::abs(c.vy_mps), set(Motion::kSide).planner.max_vy_mps);
  w[3] = share(std::abs(c.omega_radps), set(Motion::kTurn).planner.max_omega_radps);
  double total = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    largest = std::max(largest, w[i]);
    total += (w[i] = w[i] * w[i]);
  }
  if (!(total > 0.0)) return {};
  const double span = std::max(params_.sprint_full_share - params_.sprint_from_share, 1e-9);
  const double sprint = std::clamp((largest - params_.sprint_from_share) / span, 0.0, 1.0);
  for (std::size_t i = 0; i < 4; ++i) w[i] *= sprint / total;
  w[static_cast<std::size_t>(Motion::kBase)] = 1.0 - sprint;
  return w;
}

MotionSets::Output MotionSets::update(const Input& in, double dt_s) {
  const std::array<double, kMotionCount> target = target_weights(in.command);
  double target_sum = 0.0;
  for (const double t : target) target_sum += t;
  const bool any = target_sum > 0.0;
  if (any && std::isfinite(dt_s) && dt_s > 0.0) {
    const double step = in.standing ? 1.0 : params_.blend_rate_per_s * dt_s;
    double total = 0.0;
    for (std::size_t i = 0; i < kMotionCount; ++i) {
      weights_[i] += std::clamp(target[i] - weights_[i], -step, step);
      total += weights_[i];
    }
    for (double& w : weights_) w /= total;
  }
  Output out;
  double moved = 0.0, off_target = 0.0;
  for (std::size_t i = 0; i < kMotionCount; ++i) {
    moved = std::max(moved, std::abs(weights_[i] - blended_weights_[i]));
    off_target = std::max(off_target, std::abs(weights_[i] - target[i]));
  }
  // Small steps: the torso height and the step timing move smoothly; the last
  // one lands exactly on the walk vector's weights.
  const bool settled = any && off_target < 1e-9;
  if (moved >= params_.retune_step || (moved > 1e-12 && settled)) {
    blended_weights_ = weights_;
    blended_ = blend_params(sets_, blended_weights_);
    out.changed = true;
  }
  out.weights = blended_weights_;
  out.params = &blended_;
  return out;
}

}  // namespace rc3d::walk
