#pragma once
// Switches between the walk and the keyframe motions of a fall: walk until the
// fall detector reports a fall (or a scenario `fall` entry tips the robot over
// on purpose), lie still, see from the accelerometer which side is down, get up
// from the front or the back (rolling off a side first), check the torso is
// upright, and walk again from a reset walk engine. Each cycle reports which
// motion drove the joints (MotionOutput::active).

#include <Eigen/Core>
#include <memory>

#include "rc3d/agent/keyframe_motion.hpp"
#include "rc3d/agent/motion.hpp"

namespace rc3d::agent {

class MotionSelector final : public Motion {
 public:
  struct Params {
    double settle_min_s = 0.4;         ///< lie at least this long before choosing a get-up
    double settle_max_s = 3.0;         ///< ... and choose anyway after this long
    double still_gyro_radps = 0.6;     ///< "lying still": |gyro| below this
    /// A torso axis this close to vertical (cosine) says which side is down.
    double side_down_cos = 0.7;
    double upright_cos = 0.9;          ///< got up: torso z axis within 25.8 deg of vertical
    /// At the end of a get-up, walk once the tilt is below this and |gyro| below
    /// still_gyro_radps (a walk started while the robot still swayed fell), ...
    double stand_tilt_rad = 0.17;
    double stand_wait_max_s = 1.5;     ///< ... or after this long in the stand if upright
    double fell_tilt_rad = 1.0;        ///< while walking: fallen when the tilt stays above ...
    double fell_confirm_s = 0.3;       ///< ... for this long (besides the fall detector's edge)
    double fall_timeout_s = 2.5;       ///< an induced fall that tips nothing over ends after this
  };

  /// Owns `walk` (the walk engine, or any Motion to use while upright).
  MotionSelector(std::unique_ptr<Motion> walk, nao::RobotType type, const Params& params);
  MotionSelector(std::unique_ptr<Motion> walk, nao::RobotType type)
      : MotionSelector(std::move(walk), type, Params{}) {}

  MotionOutput update(const MotionInput& input, double dt_s) override;
  void reset() override;
  std::string name() const override;
  bool write_preview_gains(const std::string& path) const override {
    return walk_->write_preview_gains(path);
  }

  ActiveMotion active() const { return state_; }
  /// Get-ups that ended upright, and those that did not (retried), since reset.
  int get_ups() const { return get_ups_; }
  int failed_get_ups() const { return failed_get_ups_; }

 private:
  void enter(ActiveMotion next);
  KeyframeMotion& keyframes(ActiveMotion m);
  /// Mean accelerometer direction over the lying period (torso frame, unit).
  Eigen::Vector3d up_torso() const;
  MotionOutput walk_cycle(const MotionInput& in, double dt_s);
  /// The state change of this cycle, if any (before the active motion runs).
  void transition(const MotionInput& in, double dt_s);
  /// Lying: once still, pick the get-up from the mean accelerometer direction.
  void lying_cycle(const WorldState& w);
  /// After the get-up keyframes: walk once settled, or lie down again.
  void get_up_cycle(const WorldState& w, double dt_s);

  std::unique_ptr<Motion> walk_;
  Params params_;
  KeyframeMotion fall_front_, fall_back_, lying_, get_up_front_, get_up_back_, roll_over_;
  scenario::FallDirection fall_direction_ = scenario::FallDirection::kFront;  ///< in kFall
  ActiveMotion state_ = ActiveMotion::kWalk;
  double in_state_s_ = 0.0;
  double stand_s_ = 0.0;  ///< in the final stand of a get-up
  double tilted_s_ = 0.0;
  Eigen::Vector3d acc_sum_ = Eigen::Vector3d::Zero();
  int get_ups_ = 0, failed_get_ups_ = 0;
  Pose2 odometry_base_;  ///< odometry when the walk was last reset (kept across get-ups)
  Pose2 odometry_;       ///< last odometry output
};

}  // namespace rc3d::agent
