#pragma once
// Foot planner (paper §2.1): from the walk vector and the current feet, the
// footsteps over the whole preview horizon, with their timing.
//
// One step = a double-support phase (the ZMP moves from the previous support
// foot to the new one) followed by a single-support phase (the other foot
// swings to its target). Targets follow the paper: next CoM pose = current
// reference pose ⊕ step duration × walk vector; the reference point is half the
// foot spacing (the model's hip offset) at 90° from the support foot; the target
// is rotated about the CoM frame. Then the reachability / self-collision limits
// A < Δx < B, C < Δy < D are enforced in the support-foot frame (frame "support"
// of rc3d/nao/frames.hpp), so they hold while turning.
//
// Refinement over the paper (documented choice): the lateral and turning parts
// of the walk vector are taken by the leading leg only (a left step takes 2·vy·T
// when vy > 0, the following right step closes to the neutral spacing). The
// paper's symmetric rule makes every second step cross the feet by vy·T, which
// the C limit then has to cut, losing side speed; and the hip yaw-pitch range
// [-90°, 1°] allows toes out only, which the leading-leg rule respects.

#include <Eigen/Core>

#include "rc3d/nao/joints.hpp"
#include "rc3d/nao/walk_command.hpp"
#include "rc3d/walk/geometry.hpp"
#include "rc3d/walk/param_spec.hpp"

#include <array>
#include <cstdint>

namespace rc3d::walk {

/// The walk vector, body frame B: the kernel's type, named here because every
/// stage of the walk takes it.
using nao::WalkCommand;

struct FootPlannerParams {
  double step_period_s = 0.2;          ///< one step (double + single support), s (Table 1)
  double double_support_ratio = 0.15;  ///< DSP share of a step (Table 1: 15 %)
  double start_delay_s = 0.2;  ///< from the first non-zero walk vector to the first weight shift, s
                               ///< (gives the preview controller time to see it coming)
  double start_shift_s = 0.2;  ///< double support of the first step from standing, s
  double commit_lead_s = 0.3;  ///< steps starting within this time are no longer re-planned, s
                               ///< (keeps the near ZMP reference fixed for the preview)
  double stop_shift_s = 0.2;   ///< ZMP back to the feet's midpoint when stopping, s
  double stance_width_extra_m = 0.0;  ///< added to the model's half foot spacing, m
  // Limits of a target footstep in the support-foot frame (x forward, y towards
  // the swing side, yaw CCW for a left swing / CW for a right swing).
  double min_step_x_m = -0.12;             ///< A: most backward, m
  double max_step_x_m = 0.15;              ///< B: most forward, m
  double min_step_y_m = 0.09;              ///< C: least lateral spacing of the sole centres, m
  double max_step_y_m = 0.30;              ///< D: most lateral spacing, m
  double max_step_turn_rad = 0.9;          ///< toes-out turn of one step, rad
  double max_step_turn_in_rad = 0.0;       ///< toes-in turn allowed (hip yaw-pitch max is 1°), rad
  double min_y_per_turn_m_per_rad = 0.03;  ///< C grows by this per rad of turn (heels), m/rad
  // The walk vector accepted and how fast it may change.
  double max_vx_mps = 0.8;
  double max_vx_back_mps = 0.7;
  double max_vy_mps = 0.5;
  double max_omega_radps = 2.5;
  double max_accel_x_mps2 = 1.5;
  double max_accel_y_mps2 = 1.5;
  double max_accel_omega_radps2 = 6.0;

  static void fields(auto& p, auto&& visit) {
    visit(p.step_period_s,
          ParamSpec{"step_period_s", "s", 0.05, 1.0, "one step: double + single support"});
    visit(p.double_support_ratio,
          ParamSpec{"double_support_ratio", "1", 0.0, 0.6, "double-support share of a step"});
    visit(p.start_delay_s,
          ParamSpec{"start_delay_s", "s", 0.0, 2.0, "first walk vector to first weight shift"});
    visit(p.start_shift_s,
          ParamSpec{"start_shift_s", "s", 0.0, 2.0, "double support of the first step"});
    visit(p.commit_lead_s,
          ParamSpec{"commit_lead_s", "s", 0.0, 1.0, "steps starting this soon are not re-planned"});
    visit(p.stop_shift_s,
          ParamSpec{"stop_shift_s", "s", 0.02, 2.0, "ZMP back to the midpoint when stopping"});
    visit(p.stance_width_extra_m,
          ParamSpec{"stance_width_extra_m", "m", -0.02, 0.1, "added to the model hip offset"});
    visit(p.min_step_x_m,
          ParamSpec{"min_step_x_m", "m", -0.3, 0.0, "A: most backward step, support frame"});
    visit(p.max_step_x_m,
          ParamSpec{"max_step_x_m", "m", 0.0, 0.3, "B: most forward step, support frame"});
    visit(p.min_step_y_m,
          ParamSpec{"min_step_y_m", "m", 0.0, 0.4, "C: least sole spacing, support frame"});
    visit(p.max_step_y_m,
          ParamSpec{"max_step_y_m", "m", 0.05, 0.5, "D: most sole spacing, support frame"});
    visit(p.max_step_turn_rad,
          ParamSpec{"max_step_turn_rad", "rad", 0.0, 1.5, "toes-out turn of one step"});
    visit(p.max_step_turn_in_rad,
          ParamSpec{"max_step_turn_in_rad", "rad", 0.0, 0.3, "toes-in turn of one step"});
    visit(p.min_y_per_turn_m_per_rad,
          ParamSpec{"min_y_per_turn_m_per_rad", "m/rad", 0.0, 0.3, "C grows with the turn"});
    visit(p.max_vx_mps, ParamSpec{"max_vx_mps", "m/s", 0.0, 3.0, "walk vector clamp, forward"});
    visit(p.max_vx_back_mps,
          ParamSpec{"max_vx_back_mps", "m/s", 0.0, 3.0, "walk vector clamp, backward"});
    visit(p.max_vy_mps, ParamSpec{"max_vy_mps", "m/s", 0.0, 3.0, "walk vector clamp, sideways"});
    visit(p.max_omega_radps,
          ParamSpec{"max_omega_radps", "rad/s", 0.0, 10.0, "walk vector clamp, turn"});
    visit(p.max_accel_x_mps2,
          ParamSpec{"max_accel_x_mps2", "m/s^2", 0.01, 50.0, "walk vector rate limit, x"});
    visit(p.max_accel_y_mps2,
          ParamSpec{"max_accel_y_mps2", "m/s^2", 0.01, 50.0, "walk vector rate limit, y"});
    visit(p.max_accel_omega_radps2, ParamSpec{"max_accel_omega_radps2", "rad/s^2", 0.01, 200.0,
                                              "walk vector rate limit, turn"});
  }
  /// Range checks and A < B, C < D. `half_spacing_m` (model hip offset) is
  /// checked against C and D when > 0.
  ParamErrors validate(std::string_view section = "planner", double half_spacing_m = 0.0) const;
  bool operator==(const FootPlannerParams&) const = default;
};

enum class StepKind : std::uint8_t {
  kWalk,  ///< double support, then the other foot swings to `swing_to`
  kStop,  ///< double support only: the ZMP returns to the feet's midpoint, then stand
};

/// One planned step. Poses are sole frames on the ground, frame G.
struct Footstep {
  StepKind kind = StepKind::kWalk;
  nao::Side support = nao::Side::kRight;  ///< foot carrying the weight after the DSP
  Pose2 support_sole;                     ///< where the support foot is (fixed for the whole step)
  Pose2 swing_from;             ///< the other foot at the start (the previous support foot)
  Pose2 swing_to;               ///< where it lands (== swing_from for kStop)
  bool from_standing = false;   ///< the DSP starts from the midpoint of the feet
  std::int64_t start_tick = 0;  ///< preview tick at which the DSP starts
  std::int64_t lift_tick = 0;   ///< end of the DSP: the swing foot lifts off
  std::int64_t end_tick = 0;    ///< touchdown (start of the next step)
  WalkCommand velocity;         ///< walk vector the step was planned with

  nao::Side swing() const {
    return support == nao::Side::kLeft ? nao::Side::kRight : nao::Side::kLeft;
  }
};

/// The plan: the current step (steps[0], if any) and the future ones.
struct FootstepPlan {
  static constexpr int kCapacity = 24;
  std::array<Footstep, kCapacity> steps{};
  int count = 0;
  /// Where both feet are at the start of steps[0] (or now, when standing), G.
  Pose2 left_sole;
  Pose2 right_sole;
  /// The last step is kStop: the robot stands afterwards.
  bool ends_standing = true;
  /// Incremented whenever an already planned future step changed (not for
  /// steps appended at the end or steps retired at the front).
  std::uint64_t revision = 0;
  /// The rate-limited walk vector the future steps use.
  WalkCommand velocity;

  const Footstep* step_at(std::int64_t tick) const;
  bool standing_at(std::int64_t tick) const { return step_at(tick) == nullptr; }
};

/// Keeps the footstep plan. Each update (once per agent cycle) rate-limits the
/// walk vector, retires finished steps and, only if the walk vector changed,
/// re-plans the steps that start later than commit_lead_s from now; otherwise it
/// only appends steps so the plan keeps covering the preview horizon.
class FootPlanner {
 public:
  struct Input {
    WalkCommand command;        ///< desired walk vector, body frame B
    std::int64_t now_tick = 0;  ///< current preview tick (ticks of PreviewParams::dt_s)
  };
  struct Output {
    const FootstepPlan* plan = nullptr;  ///< valid until the next update/reset
    WalkCommand velocity;                ///< the rate-limited walk vector
    bool command_rejected = false;       ///< non-finite command: treated as zero
    bool dt_rejected = false;            ///< bad dt: nothing advanced
  };

  /// `half_spacing_m`: the model's hip offset (0.055 m for type 0); `tick_s`:
  /// the preview period; `horizon_ticks`: ticks the plan must cover ahead.
  FootPlanner(const FootPlannerParams& params, double half_spacing_m, double tick_s,
              int horizon_ticks);

  Output update(const Input& input, double dt_s);
  /// Standing in double support, feet neutral about the origin of G, heading 0.
  void reset();
  /// New parameters while walking: steps within the commit lead keep their
  /// shape and timing, the next update re-plans every later one with `params`.
  void retune(const FootPlannerParams& params);

  const FootstepPlan& plan() const { return plan_; }
  const FootPlannerParams& params() const { return params_; }
  /// Half the lateral spacing of the sole centres when standing, m.
  double half_spacing_m() const { return half_spacing_m_; }

  /// The target of a swing from the support foot for walk vector `v`, limits
  /// applied (exposed for tests).
  Pose2 target(nao::Side support, const Pose2& support_sole, const WalkCommand& v) const;
  /// Whether `target` relative to `support_sole` satisfies A/B/C/D and the turn limits.
  bool within_limits(nao::Side support, const Pose2& support_sole, const Pose2& target,
                     double tolerance = 1e-9) const;

 private:
  void replan(std::int64_t now_tick);
  bool append_step(std::int64_t now_tick);
  std::int64_t ticks(double seconds) const;
  void derive_ticks();

  FootPlannerParams params_;
  double model_half_spacing_m_;
  double half_spacing_m_;
  double tick_s_;
  int horizon_ticks_;
  std::int64_t step_ticks_;
  std::int64_t dsp_ticks_;
  std::int64_t start_delay_ticks_;
  std::int64_t start_shift_ticks_;
  std::int64_t commit_lead_ticks_;
  std::int64_t stop_shift_ticks_;
  std::int64_t coverage_ticks_;
  FootstepPlan plan_;
  WalkCommand planned_with_;
  std::int64_t pending_start_tick_ = -1;
  bool replan_due_ = false;  ///< retune(): re-plan at the next update
};

}  // namespace rc3d::walk
