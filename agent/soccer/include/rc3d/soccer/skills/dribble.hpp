#pragma once
// Dribble the ball toward a target: line up behind it (approach_ball), then walk
// through it at speed, steering so that the ball stays in front of the feet and
// the heading points at the target. Lost (the ball too far or too wide): line up
// again.

#include "rc3d/nao/walk_command.hpp"
#include "rc3d/soccer/geometry.hpp"
#include "rc3d/soccer/skills/approach_ball.hpp"

namespace rc3d::soccer::skills {

class Dribble {
 public:
  struct Params {
    /// Lined up within 0.12 m of the ball-target line (the push's own sideways
    /// correction takes the rest) and pushing at the walk's 0.6 m/s: the ball's
    /// progress to the goal rose from 0.20 to 0.27 m/s unopposed, no falls
    /// (./run experiment dribble, docs/results/dribble.md).
    ApproachParams approach = loose_line_up();
    double speed_mps = 0.6;          ///< forward speed while dribbling
    double lateral_gain_per_s = 3.0; ///< sideways speed per metre of ball offset
    double heading_gain_per_s = 0.8; ///< yaw rate per rad toward the target (the walk turns with a lag)
    /// The ball rolls ahead of a dribble at speed: it is lost only farther than this
    /// ahead, or wider than lost_lateral_m (line up again).
    double lost_distance_m = 0.9;
    double lost_lateral_m = 0.22;
    double slow_lateral_m = 0.08;    ///< ball wider than this: slow down while stepping over
    double lost_yaw_rad = 0.7;       ///< target this far off the heading: line up again

    static ApproachParams loose_line_up() {
      ApproachParams a;
      a.aligned_lateral_m = 0.12;
      return a;
    }
  };
  struct Output {
    nao::WalkCommand walk;
    bool dribbling = false;  ///< pushing the ball (false: lining up)
  };

  Dribble() : Dribble(Params{}) {}
  explicit Dribble(const Params& params) : params_(params) {}

  Output update(const Pose2& pose, const Vec2& ball_m, const Vec2& target_m);
  void reset() { dribbling_ = false; }
  /// Pushing the ball (false: lining up behind it).
  bool dribbling() const { return dribbling_; }
  const Params& params() const { return params_; }

 private:
  Params params_;
  bool dribbling_ = false;
};

}  // namespace rc3d::soccer::skills
