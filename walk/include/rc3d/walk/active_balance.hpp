#pragma once
// Active balance (paper §2.3): a PID on the measured trunk pitch and roll whose
// output angles rotate the foot targets about the CoM frame C (z vertical,
// x along the heading), eq. (11) of that section:
//   T_C_foot' = R(roll_out, pitch_out)ᵀ · T_C_foot.
// With unit proportional gain and nothing else, a measured tilt is fully
// compensated: the feet stay flat on the ground and at their planned place
// below the CoM although the torso leans. Positions and orientations of both
// feet are rotated, so the feet stay parallel to the ground.

#include "rc3d/walk/param_spec.hpp"

namespace rc3d::walk {

struct ActiveBalanceParams {
  bool enabled = true;
  double kp_pitch = 0.5;  ///< rad of correction per rad of pitch error
  double ki_pitch = 0.0;  ///< per rad·s
  double kd_pitch = 0.0;  ///< per rad/s
  double kp_roll = 0.5;
  double ki_roll = 0.0;
  double kd_roll = 0.0;
  double integral_limit_rad_s = 0.1;  ///< |∫e dt| cap (anti wind-up), rad·s
  double output_limit_rad = 0.15;     ///< |correction| cap, rad

  static void fields(auto& p, auto&& visit) {
    visit(p.enabled, ParamSpec{"enabled", "", 0, 1, "use the trunk tilt"});
    visit(p.kp_pitch, ParamSpec{"kp_pitch", "1", 0.0, 2.0, "pitch P gain"});
    visit(p.ki_pitch, ParamSpec{"ki_pitch", "1/s", 0.0, 50.0, "pitch I gain"});
    visit(p.kd_pitch, ParamSpec{"kd_pitch", "s", 0.0, 1.0, "pitch D gain"});
    visit(p.kp_roll, ParamSpec{"kp_roll", "1", 0.0, 2.0, "roll P gain"});
    visit(p.ki_roll, ParamSpec{"ki_roll", "1/s", 0.0, 50.0, "roll I gain"});
    visit(p.kd_roll, ParamSpec{"kd_roll", "s", 0.0, 1.0, "roll D gain"});
    visit(p.integral_limit_rad_s,
          ParamSpec{"integral_limit_rad_s", "rad*s", 0.0, 1.0, "integral cap"});
    visit(p.output_limit_rad, ParamSpec{"output_limit_rad", "rad", 0.0, 0.5, "correction cap"});
  }
  ParamErrors validate(std::string_view section = "balance") const;
  bool operator==(const ActiveBalanceParams&) const = default;
};

class ActiveBalance {
 public:
  struct Input {
    double roll_rad = 0.0;   ///< measured lean to the right, rad (rc3d/nao/frames.hpp TrunkTilt)
    double pitch_rad = 0.0;  ///< measured lean forward, rad
    bool valid = false;      ///< false: hold the integrators, decay to zero correction
    double target_roll_rad = 0.0;
    double target_pitch_rad = 0.0;  ///< the walk's intended torso pitch
  };
  struct Output {
    double roll_correction_rad = 0.0;   ///< rotation of the feet about C's x, rad
    double pitch_correction_rad = 0.0;  ///< rotation of the feet about C's y, rad
    bool ok = true;
  };

  explicit ActiveBalance(const ActiveBalanceParams& params) : params_(params) {}

  Output update(const Input& input, double dt_s);
  void reset();
  /// New gains; the integrators and the last error carry over.
  void retune(const ActiveBalanceParams& params) { params_ = params; }

 private:
  struct Axis {
    double integral = 0.0;
    double last_error = 0.0;
    bool has_last = false;
  };
  static double step(Axis& a, double error, double kp, double ki, double kd, double limit_i,
                     double limit_out, double dt);

  ActiveBalanceParams params_;
  Axis roll_;
  Axis pitch_;
  Output out_;
};

}  // namespace rc3d::walk
