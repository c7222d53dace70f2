#pragma once
// Switches between the walk, the kicks and the keyframe motions of a fall: walk
// until the fall detector reports a fall (or a scenario `fall` entry tips the
// robot over on purpose), lie still, see from the accelerometer which side is
// down, get up from the front or the back (rolling off a side first), check the
// torso is upright, and walk again from a reset walk engine. A kick request
// stops the walk, plays the kick (kick_keyframes.hpp) once the walk stands, and
// walks again; a fall during it goes to the get-up. Each cycle reports which
// motion drove the joints (MotionOutput::active).

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "rc3d/agent/get_up_keyframes.hpp"
#include "rc3d/agent/keyframe_motion.hpp"
#include "rc3d/agent/kick_keyframes.hpp"
#include "rc3d/agent/motion.hpp"

namespace rc3d::agent {

class MotionSelector final : public Motion {
 public:
  struct Params {
    /// Lying at least GetUpParams::settle_min_s and until still, choose the get-up;
    /// choose anyway after this long.
    double settle_max_s = 3.0;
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
    /// A kick starts once the walk has stood in double support this long, ...
    double kick_stand_s = 0.3;
    /// ... and is dropped if the walk has not stopped after this long.
    double kick_stop_max_s = 3.0;
    /// Every kick with this shape instead of kick_params_for()'s (the kick optimiser's).
    std::optional<KickShape> kick_params;
    /// Both get-ups with this shape instead of the built-in get_up_front_params() and
    /// get_up_params() (the get-up optimiser's).
    std::optional<GetUpParams> get_up_shape;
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
  /// Kicks played to their end upright, and requests dropped (the walk did not stop), since reset.
  int kicks() const { return kicks_; }
  int dropped_kicks() const { return dropped_kicks_; }

 private:
  /// The get-ups with `front` and `back`; the lying wait is `back`'s.
  MotionSelector(std::unique_ptr<Motion> walk, nao::RobotType type, const Params& params,
                 const GetUpParams& front, const GetUpParams& back);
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
  /// A new kick request: kept while walking or waiting to kick, else dropped.
  void take_kick_request(const KickRequest& request);
  /// Waiting for the walk to stand: kick once it has, for Params::kick_stand_s.
  void kick_stop_cycle(const MotionOutput& walk_out, double dt_s);
  /// Kicking: down goes to lying, the end (held still) to the walk.
  void kick_cycle(const WorldState& w);

  std::unique_ptr<Motion> walk_;
  Params params_;
  KeyframeMotion fall_front_, fall_back_, lying_, get_up_front_, get_up_back_, roll_over_;
  nao::RobotType type_;
  std::optional<KickRequest> kick_request_;  ///< waiting for the walk to stop
  std::optional<KeyframeMotion> kick_;       ///< the kick being played
  double double_support_s_ = 0.0;            ///< in kKickStop: the walk in double support
  int kicks_ = 0, dropped_kicks_ = 0;
  scenario::FallDirection fall_direction_ = scenario::FallDirection::kFront;  ///< in kFall
  ActiveMotion state_ = ActiveMotion::kWalk;
  double in_state_s_ = 0.0;
  double settle_min_s_;  ///< GetUpParams::settle_min_s of the (back) get-up shape
  double stand_s_ = 0.0;  ///< in the final stand of a get-up
  double tilted_s_ = 0.0;
  Eigen::Vector3d acc_sum_ = Eigen::Vector3d::Zero();
  int get_ups_ = 0, failed_get_ups_ = 0;
  Pose2 odometry_base_;  ///< odometry when the walk was last reset (kept across get-ups)
  Pose2 odometry_;       ///< last odometry output
};

}  // namespace rc3d::agent
