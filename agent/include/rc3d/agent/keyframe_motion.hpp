#pragma once
// A keyframe motion: a fixed sequence of joint-angle targets, each reached over
// its duration along a smooth (half-cosine) ramp from the previous keyframe's
// targets, the joints driven there by the walk's latency-aware joint controller
// (hinge velocities within each joint's speed limit and range, nao-model.md §3).
// Used for the get-up motions and the induced falls (get_up_keyframes.hpp).

#include <string>
#include <vector>

#include "rc3d/agent/motion.hpp"
#include "rc3d/nao/joints.hpp"
#include "rc3d/nao/model.hpp"
#include "rc3d/walk/joint_controller.hpp"

namespace rc3d::agent {

struct JointTarget {
  nao::JointId joint;
  double angle_rad;
};

/// Targets reached at the end of `duration_s`; joints not listed keep the target
/// they had (or, before any keyframe names them, the angle measured at the start).
struct Keyframe {
  double duration_s = 0.2;
  std::vector<JointTarget> targets;
  /// > 0: at the end, hold the pose until |gyro| < Params::still_gyro_radps, at most this long, s.
  double hold_until_still_max_s = 0.0;
};

using KeyframeSequence = std::vector<Keyframe>;

/// Joint targets `t_s` seconds into `keyframes` started from `start_rad` (rad):
/// within keyframe k a listed joint moves from the target keyframe k-1 left it at
/// to its own along q(s) = q0 + (q1 - q0) (1 - cos(pi s)) / 2, s = time into k /
/// duration (zero velocity at both ends); unlisted joints hold. Before 0 the
/// start, after the end the last targets. Durations must be > 0.
nao::JointAngles keyframe_targets(const KeyframeSequence& keyframes,
                                  const nao::JointAngles& start_rad, double t_s);

class KeyframeMotion final : public Motion {
 public:
  struct Params {
    /// Gain, margin, speed share, latency cycles (walk/joint_controller.hpp).
    walk::JointControlParams joint_control{0.5, 0.02, 1.0, 1};
    double min_duration_s = 0.02;  ///< shorter keyframes are stretched to this
    double still_gyro_radps = 0.5;   ///< "still" for Keyframe::hold_until_still_max_s
  };

  KeyframeMotion(std::string name, KeyframeSequence keyframes, nao::RobotType type,
                 const Params& params);
  KeyframeMotion(std::string name, KeyframeSequence keyframes, nao::RobotType type)
      : KeyframeMotion(std::move(name), std::move(keyframes), type, Params{}) {}

  /// Hinge velocities of this cycle; the walk command is ignored. Needs
  /// input.world (zero velocities without it).
  MotionOutput update(const MotionInput& input, double dt_s) override;
  /// Start again from the first keyframe and the pose measured at the next update.
  void reset() override;
  std::string name() const override { return name_; }

  /// Every keyframe's duration has passed.
  bool finished() const { return started_ && index_ >= keyframes_.size(); }
  /// Time since the first update after reset(), s.
  double elapsed_s() const { return elapsed_s_; }
  /// Sum of the keyframe durations, s.
  double duration_s() const;

 private:
  /// Moves clock_s_ (and index_) on by dt_s unless a keyframe end holds.
  void advance_clock(const WorldState& w, double dt_s);

  std::string name_;
  KeyframeSequence keyframes_;
  Params params_;
  nao::RobotModel model_;
  walk::JointController control_;
  nao::JointAngles start_rad_{};  ///< measured at the first update
  bool started_ = false;
  std::size_t index_ = 0;  ///< keyframe running at clock_s_
  double elapsed_s_ = 0.0;  ///< since the start
  double clock_s_ = 0.0;    ///< along the keyframes (stops while holding)
  double held_s_ = 0.0;     ///< holding at the end of keyframe index_
};

}  // namespace rc3d::agent
