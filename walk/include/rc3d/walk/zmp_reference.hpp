#pragma once
// ZMP reference (paper §2.1, §3): at the support foot's centre during single
// support, moving linearly to the next support foot during double support,
// sampled at the preview period over the whole horizon. Kept as a window of
// N_L + 1 samples that advances one sample per preview tick and is rewritten
// only when the foot planner changed an already planned step.

#include <Eigen/Core>

#include "rc3d/walk/foot_planner.hpp"
#include "rc3d/walk/param_spec.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace rc3d::walk {

struct ZmpParams {
  double offset_x_m = 0.0;       ///< ZMP ahead of the sole centre, sole frame, m
  double offset_inward_m = 0.0;  ///< ZMP towards the other foot, sole frame, m

  static void fields(auto& p, auto&& visit) {
    visit(p.offset_x_m, ParamSpec{"offset_x_m", "m", -0.06, 0.06, "ZMP ahead of sole centre"});
    visit(p.offset_inward_m,
          ParamSpec{"offset_inward_m", "m", -0.03, 0.03, "ZMP towards the other foot"});
  }
  /// Ranges, and the ZMP target must stay 1 cm inside a sole of the given size (when > 0).
  ParamErrors validate(std::string_view section = "zmp", double sole_length_m = 0.0,
                       double sole_width_m = 0.0) const;
  bool operator==(const ZmpParams&) const = default;
};

class ZmpReference {
 public:
  struct Input {
    const FootstepPlan* plan = nullptr;
    std::int64_t tick = 0;  ///< the window starts at this preview tick
  };
  struct Output {
    std::span<const double> x_m;  ///< P^d(tick) .. P^d(tick + N_L), G frame, m
    std::span<const double> y_m;
    Eigen::Vector2d current_m = Eigen::Vector2d::Zero();  ///< P^d(tick)
    bool rewritten = false;  ///< the whole window was resampled this update
    bool ok = true;
  };

  ZmpReference(const ZmpParams& params, int horizon_samples);

  /// Moves the window to start at input.tick (dt_s is only guarded: the tick is
  /// authoritative).
  Output update(const Input& input, double dt_s);
  void reset();
  /// New offsets: samples entering the window from now on use them (the window
  /// is resampled whole at the next plan revision).
  void retune(const ZmpParams& params) { params_ = params; }

  /// The reference at one tick; a pure function of the plan.
  Eigen::Vector2d sample(const FootstepPlan& plan, std::int64_t tick) const;
  /// ZMP target of one foot, G frame.
  Eigen::Vector2d foot_centre(const Pose2& sole, nao::Side side) const;

  int horizon_samples() const { return n_; }

 private:
  void write(int logical, const Eigen::Vector2d& v);
  Output make_output(bool rewritten) const;

  ZmpParams params_;
  int n_;                  ///< N_L
  int size_;               ///< N_L + 1
  std::vector<double> x_;  ///< mirrored ring: 2 (N_L + 1) samples
  std::vector<double> y_;
  int head_ = 0;
  std::int64_t start_tick_ = 0;
  std::uint64_t revision_ = 0;
  bool initialised_ = false;
};

}  // namespace rc3d::walk
