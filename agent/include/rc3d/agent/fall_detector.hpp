#pragma once
// Fall detection from the filtered trunk tilt, confirmed by the low-passed
// accelerometer (a robot lying on the ground reads g along a horizontal torso axis).

#include <Eigen/Core>

namespace rc3d::agent {

class FallDetector {
 public:
  struct Params {
    double fallen_tilt_rad = 0.87;     ///< 50 deg: fallen when both tilts exceed it ...
    double confirm_s = 0.1;            ///< ... for this long
    double certain_tilt_rad = 1.31;    ///< 75 deg: fallen at once on the filter alone
    double recovered_tilt_rad = 0.44;  ///< 25 deg: upright again when below ...
    double recover_s = 1.0;            ///< ... for this long
    double acc_lowpass_tau_s = 0.1;    ///< accelerometer low-pass time constant
    double falling_tilt_rad = 0.52;    ///< 30 deg: "falling" warning level
  };
  struct Input {
    double filter_tilt_rad = 0.0;          ///< from OrientationFilter
    Eigen::Vector3d acc_mps2{0, 0, 9.81};  ///< torso frame
  };
  enum class State { kUpright, kFalling, kFallen };
  struct Output {
    State state = State::kUpright;
    bool fell_now = false;    ///< true in the one cycle the fall is detected
    int falls = 0;            ///< falls since reset
    double acc_tilt_rad = 0;  ///< tilt of the low-passed accelerometer
  };

  FallDetector() : FallDetector(Params{}) {}
  explicit FallDetector(const Params& params) : params_(params) {}
  const Output& update(const Input& input, double dt_s);
  void reset();
  const Output& output() const { return out_; }

 private:
  Params params_;
  Output out_;
  Eigen::Vector3d acc_lp_{0, 0, 9.81};
  double over_s_ = 0.0;
  double under_s_ = 0.0;
};

}  // namespace rc3d::agent
