#pragma once
// Helpers shared by the walk tests.

#include <gtest/gtest.h>

#include "rc3d/walk/walk_engine.hpp"

#include <utility>
#include <variant>

namespace rc3d::walk::test {

inline WalkEngine make_engine(const WalkParams& params = {}) {
  auto made = WalkEngine::create(params);
  if (auto* errors = std::get_if<ParamErrors>(&made)) {
    for (const ParamError& e : *errors) ADD_FAILURE() << to_string(e);
  }
  return std::move(std::get<WalkEngine>(made));
}

/// Which soles are on the ground at `tick` according to `plan`, and where.
struct GroundContact {
  Pose2 a;
  Pose2 b;
  bool both = true;  ///< false: only `a` (single support)
};

inline GroundContact contact_at(const FootstepPlan& plan, std::int64_t tick) {
  const Footstep* s = plan.step_at(tick);
  if (s == nullptr) {
    if (plan.count == 0 || tick < plan.steps[0].start_tick)
      return {plan.left_sole, plan.right_sole};
    const Footstep& last = plan.steps[static_cast<std::size_t>(plan.count - 1)];
    return {last.support_sole, last.kind == StepKind::kWalk ? last.swing_to : last.swing_from};
  }
  if (tick < s->lift_tick || s->kind == StepKind::kStop) return {s->support_sole, s->swing_from};
  return {s->support_sole, s->support_sole, false};
}

inline ConvexPolygon polygon_of(const GroundContact& c, double length_m, double width_m) {
  return c.both ? support_polygon(c.a, c.b, length_m, width_m)
                : support_polygon(c.a, length_m, width_m);
}

}  // namespace rc3d::walk::test
