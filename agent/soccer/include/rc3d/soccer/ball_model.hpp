#pragma once
// The ball on the own team field frame: a Kalman filter on (x, y, vx, vy) whose
// prediction is the roll (the velocity decays by the ball's drag, nao-model.md
// §5.5: F = -c v on a 26 g ball, plus the rolling loss on the grass), corrected by
// the own sightings (See's B, through the camera's pose and the localiser's pose).
// A teammate's report takes over when the own sighting is stale.

#include <Eigen/Core>
#include <optional>

#include "rc3d/soccer/geometry.hpp"

namespace rc3d::soccer {

class BallModel {
 public:
  struct Params {
    /// Velocity decay rate of the rolling ball, 1/s (drag 0.01 N s/m over 0.026 kg
    /// is 0.38/s; the contact's rolling loss adds to it).
    double decay_per_s = 0.6;
    /// Random acceleration of the ball (touches we do not see), m/s^2 per sqrt(s).
    double accel_sigma_mps2 = 1.5;
    /// Sighting noise: floor plus a fraction of the distance, m.
    double sight_sigma_m = 0.04;
    double sight_sigma_frac = 0.03;
    /// Mahalanobis gate (chi-square, 2 dof) of a sighting; this many rejected in a
    /// row re-start the filter at the sighting (the ball was kicked or placed).
    double gate_chi2 = 16.0;
    int restart_after_rejects = 3;
    double init_sigma_v_mps = 0.5;  ///< velocity sigma of a (re)start
    /// Own sightings older than this are stale: a fresher teammate report is used.
    double stale_s = 1.0;
    /// Heard reports are this uncertain (the speaker's pose error and the delay), m.
    double heard_sigma_m = 0.3;
  };
  /// One cycle's evidence.
  struct Input {
    double t_s = 0.0;  ///< server time, s
    /// The own pose and its (x, y, yaw) covariance; no sighting is used without it.
    std::optional<Pose2> pose;
    Eigen::Matrix3d pose_covariance = Eigen::Matrix3d::Zero();
    /// The ball seen this cycle, robot frame (the level frame's ground plane), m.
    std::optional<Vec2> seen_robot_m;
    /// A teammate's ball: field position and the server time it was seen at.
    std::optional<Vec2> heard_field_m;
    double heard_seen_at_s = 0.0;
  };
  struct Output {
    bool known = false;  ///< seen or heard at least once since the reset
    Vec2 position_m = Vec2::Zero();
    Vec2 velocity_mps = Vec2::Zero();
    Eigen::Matrix2d position_covariance = Eigen::Matrix2d::Identity();
    double seen_at_s = -1e9;  ///< server time of the last own sighting that was used
    double age_s = 1e9;       ///< since the last sighting (own or, when used, heard), s
    bool from_teammate = false;  ///< the estimate comes from a heard report
    int rejected = 0;            ///< sightings rejected in a row by the gate
  };

  BallModel() : BallModel(Params{}) {}
  explicit BallModel(const Params& params) : params_(params) {}

  const Output& update(const Input& input);
  void reset() { *this = BallModel(params_); }
  const Output& output() const { return out_; }

  /// Where the ball will be after `dt_s` of rolling (no touch), field frame, m.
  Vec2 predict_position(double dt_s) const;
  /// Where the rolling ball stops, field frame, m.
  Vec2 rest_position() const;

 private:
  void predict(double dt_s);
  /// Start again at `p_field` with position covariance `r`, at rest.
  void restart(const Vec2& p_field, const Eigen::Matrix2d& r);
  void correct(const Vec2& z_field, const Eigen::Matrix2d& r);

  Params params_;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d p_ = Eigen::Matrix4d::Identity() * 100.0;
  double t_s_ = 0.0;
  double last_evidence_s_ = -1e9;  ///< own or heard, the time it was seen at
  Output out_;
};

}  // namespace rc3d::soccer
