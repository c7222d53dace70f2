#pragma once
// Per-motion parameter sets and the blend the engine walks with (beyond the
// paper). UT Austin Villa's lesson (MacAlpine et al., AAAI 2012): a walk tuned
// for one task alone breaks in the others, so the forward and backward sprints,
// the side step and the turn each get their own set, tuned at its top speed, and
// a base set walks the slow speeds (a sprint set walks 0.2 m/s at half that).
// The walk moves between them smoothly as the walk vector changes direction and
// speed. This stage picks the weights from the walk vector and blends the sets;
// WalkEngine::retune() applies the blend while walking.

#include "rc3d/walk/walk_params.hpp"

#include <array>
#include <cstddef>
#include <span>

namespace rc3d::walk {

/// The motions a set is tuned for, in the order of MotionSets' arrays; kBase is
/// the all-round set of the slow speeds.
enum class Motion : std::size_t { kForward, kBackward, kSide, kTurn, kBase };
inline constexpr std::size_t kMotionCount = 5;

/// The weighted mean of parameter sets, field by field: real-valued fields are
/// interpolated; whole-number and yes/no fields come from the heaviest set.
/// `weights` are normalised (at least one must be > 0; else the first set).
WalkParams blend_params(std::span<const WalkParams> sets, std::span<const double> weights);

struct MotionSetsParams {
  /// How fast the weights move toward the walk vector's, per second (1 = a full
  /// switch in 1 s). Standing, they jump.
  double blend_rate_per_s = 2.0;
  /// The blend is recomputed (and the engine retuned) once a weight moved this much.
  double retune_step = 0.05;
  /// The sprint sets take over from the base set between these shares of the
  /// top speed (the largest share over the four directions), linearly.
  double sprint_from_share = 0.75;
  double sprint_full_share = 0.95;
};

class MotionSets {
 public:
  struct Input {
    WalkCommand command;    ///< the walk vector asked for, body frame B
    bool standing = false;  ///< the engine stands (no step under way)
  };
  struct Output {
    std::array<double, kMotionCount> weights{};  ///< of the current blend, sum 1
    const WalkParams* params = nullptr;          ///< the blend (valid until the next update)
    bool changed = false;                        ///< the blend changed this update
  };

  /// `sets` by Motion; each must be valid and of the same robot type.
  MotionSets(const std::array<WalkParams, kMotionCount>& sets, const MotionSetsParams& params);

  Output update(const Input& input, double dt_s);
  /// Back to the forward set.
  void reset();

  /// The weights the walk vector asks for (pure): the directions by their
  /// squared shares of each set's top speed (forward, backward, side, turn),
  /// together weighted by how near the largest share is to the top speed
  /// (sprint_from_share .. sprint_full_share), the rest on the base set; all zero
  /// for a zero or non-finite command.
  std::array<double, kMotionCount> target_weights(const WalkCommand& command) const;
  const WalkParams& set(Motion m) const { return sets_[static_cast<std::size_t>(m)]; }

 private:
  std::array<WalkParams, kMotionCount> sets_;
  MotionSetsParams params_;
  std::array<double, kMotionCount> weights_{};
  std::array<double, kMotionCount> blended_weights_{};
  WalkParams blended_;
};

}  // namespace rc3d::walk
