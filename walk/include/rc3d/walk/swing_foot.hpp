#pragma once
// Swing foot trajectory (paper §1, §2): a Bézier position curve from lift-off
// to the planned footstep with the step height as apex, the sole kept parallel
// to the ground, the yaw interpolated to the target.
//
// The curve is of degree 5. On the ground plane its control points are
// (P0, P0, P0 + a·(P3-P0), P3 - a·(P3-P0), P3, P3) with a = inner_control_ratio,
// heights (0, 0, c, c, 0, 0) with c = 1.6 h: zero velocity at lift-off and
// touchdown in all three axes, apex exactly h at mid-swing. a = 1/3 spaces the
// control points evenly, so the foot travels at a nearly uniform speed (peak
// 1.46× the mean); a = 0 gives the smoother 10s³-15s⁴+6s⁵ profile (peak 1.875×).
// The peak matters: mid-swing is when the foot passes under the hip, where the
// simulator's 6.14 rad/s joint speed limit binds first.

#include <Eigen/Core>

#include "rc3d/walk/geometry.hpp"
#include "rc3d/walk/param_spec.hpp"

#include <array>

namespace rc3d::walk {

struct SwingParams {
  double step_height_m = 0.02;             ///< apex of the swing foot above the ground, m (Table 1)
  double inner_control_ratio = 1.0 / 3.0;  ///< a of the horizontal control points (see above)

  static void fields(auto& p, auto&& visit) {
    visit(p.step_height_m, ParamSpec{"step_height_m", "m", 0.0, 0.12, "swing apex height"});
    visit(p.inner_control_ratio,
          ParamSpec{"inner_control_ratio", "1", 0.0, 0.5, "horizontal Bezier shape"});
  }
  ParamErrors validate(std::string_view section = "swing") const;
  bool operator==(const SwingParams&) const = default;
};

/// A Bézier curve of degree 5 in 3D, evaluated by de Casteljau.
struct Bezier5 {
  std::array<Eigen::Vector3d, 6> control;

  Eigen::Vector3d point(double t) const;
  /// dB/dt.
  Eigen::Vector3d derivative(double t) const;
};

class SwingFoot {
 public:
  struct Input {
    Pose2 from;                ///< sole at lift-off, G
    Pose2 to;                  ///< planned footstep, G
    double phase = 0.0;        ///< 0 at lift-off .. 1 at touchdown (clamped)
    double duration_s = 0.17;  ///< single-support time, s (for velocities)
  };
  struct Output {
    Eigen::Vector3d p_ground_m = Eigen::Vector3d::Zero();    ///< sole centre, G, m
    Eigen::Vector3d v_ground_mps = Eigen::Vector3d::Zero();  ///< G, m/s
    double yaw_rad = 0.0;                                    ///< sole heading, G; roll = pitch = 0
    double yaw_rate_radps = 0.0;
    bool ok = true;
  };

  explicit SwingFoot(const SwingParams& params) : params_(params) {}

  /// Stateless: the pose at `phase`. dt_s is only guarded.
  Output update(const Input& input, double dt_s) const;
  void reset() {}
  /// New apex and shape, from the next update on.
  void retune(const SwingParams& params) { params_ = params; }

  Bezier5 curve(const Pose2& from, const Pose2& to) const;
  /// Horizontal progress 0..1 along the step at phase s (also used for the yaw).
  double progress(double s) const;
  double progress_rate(double s) const;

 private:
  SwingParams params_;
};

}  // namespace rc3d::walk
