#pragma once
// Turns a scenario's timeline into the walk command of this cycle.

#include <optional>

#include "rc3d/agent/world_model.hpp"
#include "rc3d/scenario/scenario.hpp"

namespace rc3d::agent {

class ScenarioBehaviour {
 public:
  struct Params {
    double goto_gain_per_s = 1.0;          ///< speed per metre of position error, 1/s
    double goto_max_speed_mps = 0.3;       ///< go_to_start speed limit (each axis)
    double goto_heading_gain_per_s = 1.0;  ///< yaw rate per rad of heading error, 1/s
    double goto_max_turn_rps = 0.5;        ///< go_to_start yaw rate limit, rad/s
    double goto_arrive_m = 0.04;           ///< arrived (stop) within this distance
    double goto_leave_m = 0.10;            ///< start walking again beyond this distance
    double stop_after_fall_s = 1.0;        ///< end the scenario this long after a fall
  };
  struct Input {
    double t_s = 0.0;  ///< time since the scenario started (PlayOn), s
    /// Own pose estimate, world frame (for go_to_start); nullopt if none.
    std::optional<Pose2> pose;
    bool fallen = false;
  };
  struct Output {
    scenario::WalkCommand command;  ///< robot frame, SI
    bool finished = false;          ///< duration reached (or fall timeout): end the run
    bool arrived = false;           ///< go_to_start reached the start point
    const scenario::TimelineEntry* entry = nullptr;  ///< active entry
  };

  ScenarioBehaviour(const scenario::Scenario& scenario, const Params& params);
  explicit ScenarioBehaviour(const scenario::Scenario& scenario)
      : ScenarioBehaviour(scenario, Params{}) {}

  Output update(const Input& input, double dt_s);
  void reset();

  /// The start pose in the world (own team) frame.
  Pose2 start_pose() const;

 private:
  scenario::WalkCommand go_to_start(const Pose2& pose);

  const scenario::Scenario& scenario_;
  Params params_;
  bool arrived_ = false;
  std::optional<double> fell_at_s_;
};

}  // namespace rc3d::agent
