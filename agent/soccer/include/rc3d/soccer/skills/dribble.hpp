#pragma once
// Dribble the ball toward a target without stopping: once lined up behind the ball
// (approach_ball), the robot walks at the point Params::lead_m past the ball on the
// ball-target line at the walk's top speed, facing along that line. The walk's
// translation, not the heading, keeps the robot on the line (the walk turns with a
// lag, and a push goes wherever the robot points), so each touch sends the ball
// toward the target and the next one follows on the move: a ball rolled ahead is
// chased, not lined up for again. Lost (the robot level with or past the ball, the
// ball off the line by more than lost_angle_rad, or farther than lost_distance_m):
// line up again.

#include "rc3d/nao/walk_command.hpp"
#include "rc3d/soccer/geometry.hpp"
#include "rc3d/soccer/skills/approach_ball.hpp"

namespace rc3d::soccer::skills {

class Dribble {
 public:
  struct Params {
    /// Lining up: the walk turns with a lag and overshoots (a yaw rate of 0.2
    /// rad/s asked for a second turned it 20-30 deg), so the heading gains are low:
    /// 0.5 here and 0.2 while pushing raised the ball's progress from 0.27 to 0.35
    /// m/s (./run experiment dribble, seeds 1-3).
    ApproachParams approach = slow_turning_approach();
    double speed_mps = 0.6;           ///< translation speed while pushing
    double lead_m = 0.1;              ///< the aim point past the ball on its line
    double heading_gain_per_s = 0.2;  ///< yaw rate per rad toward the line's direction
    double heading_deadband_rad = 0.05;
    /// The bearing robot->ball against the ball-target line: a lined-up robot
    /// pushes within lost_angle_rad (hysteresis: an unaligned one starts within
    /// push_angle_rad).
    double push_angle_rad = 0.5;
    double lost_angle_rad = 0.8;
    double lost_distance_m = 2.0;     ///< a ball rolled farther is lined up for again
    double behind_margin_m = 0.03;    ///< the robot at least this far behind the ball
    double slow_heading_rad = 1.0;    ///< heading errors beyond this slow the walk
    double min_speed_fraction = 0.3;

    static ApproachParams slow_turning_approach() {
      ApproachParams a;
      a.go_to.heading_gain_per_s = 0.5;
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
