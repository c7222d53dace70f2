#pragma once
// The head motion that keeps landmarks in view while walking: the neck pans
// from side to side (a sine on hj1) at a fixed tilt (hj2), so that the 120 deg
// camera sweeps about 120 deg + 2 x amplitude around the heading and sees the
// goal posts, flags and lines on either side. Output: hinge velocities for the
// two neck joints, rad/s (a feed-forward of the sine plus a P term).

#include "rc3d/agent/world_model.hpp"

namespace rc3d::agent {

class HeadScan {
 public:
  struct Params {
    double pan_amplitude_rad = 0.7;  ///< hj1 swings +-40 deg
    double pan_period_s = 4.0;
    double tilt_rad = -0.25;           ///< hj2, negative = looking down
    double gain_per_s = 10.0;          ///< P gain on the angle error
    double max_speed_radps = 3.0;      ///< below the neck's limit
  };
  struct Input {
    double t_s = 0.0;  ///< any running clock, s
    double yaw_rad = 0.0;    ///< measured hj1
    double pitch_rad = 0.0;  ///< measured hj2
  };
  struct Output {
    double yaw_velocity_radps = 0.0;
    double pitch_velocity_radps = 0.0;
    double yaw_target_rad = 0.0;
    double pitch_target_rad = 0.0;
  };

  HeadScan() : HeadScan(Params{}) {}
  explicit HeadScan(const Params& params) : params_(params) {}

  Output update(const Input& input) const;

 private:
  Params params_;
};

}  // namespace rc3d::agent
