#pragma once
// Trunk orientation from the torso gyroscope and accelerometer: a Mahony
// complementary filter on SO(3) (Mahony, Hamel, Pflimlin, IEEE TAC 2008) with
// gyro-bias estimation. The accelerometer corrects roll and pitch only; yaw is
// gyro-integrated and starts at the beam heading.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace rc3d::agent {

class OrientationFilter {
 public:
  struct Params {
    double gravity_mps2 = 9.81;
    /// Proportional gain on the gravity-direction error, rad/s per unit error.
    /// 1/kp is roughly the time constant with which tilt follows the accelerometer.
    double kp_radps = 1.0;
    /// Integral gain (gyro bias estimation), rad/s^2 per unit error.
    double ki_radps2 = 0.05;
    /// Gain used until `startup_s` has elapsed (fast initial convergence).
    double kp_startup_radps = 10.0;
    double startup_s = 0.3;
    /// Accelerometer readings whose norm differs from g by more than this
    /// fraction are ignored (impacts, beams); the weight falls linearly to 0 there.
    double acc_norm_tolerance = 0.5;
    /// The bias integrator runs only while |error| (sine of the tilt error) is below this.
    double bias_learning_max_error = 0.09;
    /// Largest bias magnitude the integrator may reach, rad/s.
    double max_bias_radps = 0.2;
  };

  struct Input {
    /// Torso angular velocity, rad/s, torso frame (GYR of this cycle).
    std::optional<Eigen::Vector3d> gyro_radps;
    /// Specific force, m/s^2, torso frame. Reads +g z when upright at rest.
    /// The server samples it one physics step before GYR (protocol.md §5.5):
    /// it is compared with the estimate before this cycle's gyro step.
    std::optional<Eigen::Vector3d> acc_mps2;
  };

  struct Output {
    Eigen::Quaterniond q_world_torso = Eigen::Quaterniond::Identity();  ///< torso -> world rotation
    /// World up (+z) expressed in the torso frame, unit.
    Eigen::Vector3d up_torso = Eigen::Vector3d::UnitZ();
    /// Lean forward, rad (robot frame pitch: atan2(-up_torso.y, up_torso.z)).
    double pitch_rad = 0.0;
    /// Lean to the robot's right, rad (robot frame roll: atan2(-up_torso.x, up_torso.z)).
    double roll_rad = 0.0;
    /// Heading of the robot's forward axis in the world frame, rad, CCW from +x.
    double yaw_rad = 0.0;
    /// Angle between the torso z axis and the vertical, rad.
    double tilt_rad = 0.0;
    Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();  ///< torso frame
    bool initialised = false;  ///< an accelerometer reading has been seen
  };

  OrientationFilter() : OrientationFilter(Params{}) {}
  explicit OrientationFilter(const Params& params);

  /// One step. dt_s outside (0, 1] s is ignored (no integration) and the
  /// previous output is returned.
  const Output& update(const Input& input, double dt_s);

  /// Upright, bias zero, heading `yaw_rad`; the next accelerometer reading
  /// initialises the tilt directly.
  void reset(double yaw_rad = 0.0);

  /// Set the heading (e.g. after a beam), keeping the tilt.
  void set_yaw(double yaw_rad);

  const Output& output() const { return out_; }

 private:
  void refresh_output();

  Params params_;
  Output out_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();  ///< torso -> world
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  double elapsed_s_ = 0.0;
  double initial_yaw_rad_ = 0.0;
};

/// Tilt angles of a specific-force (accelerometer) reading alone, rad, robot frame.
struct AccelerometerTilt {
  double pitch_rad;  ///< lean forward
  double roll_rad;   ///< lean right
  double tilt_rad;   ///< from the vertical
};
AccelerometerTilt tilt_from_accelerometer(const Eigen::Vector3d& acc_torso_mps2);

}  // namespace rc3d::agent
