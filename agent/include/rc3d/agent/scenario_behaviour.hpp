#pragma once
// Turns a scenario's timeline into the walk command of this cycle.

#include <optional>

#include "rc3d/agent/behaviour.hpp"
#include "rc3d/agent/world_model.hpp"
#include "rc3d/nao/walk_command.hpp"
#include "rc3d/scenario/scenario.hpp"

namespace rc3d::agent {

class ScenarioBehaviour final : public Behaviour {
 public:
  struct Params {
    double goto_gain_per_s = 1.0;          ///< speed per metre of position error, 1/s
    double goto_max_speed_mps = 0.3;       ///< go_to_start speed limit
    /// Slowest approach: the walk hardly moves below this, so the last
    /// centimetres would take forever (or never come) at the P law's speed.
    double goto_min_speed_mps = 0.1;
    double goto_heading_gain_per_s = 1.0;  ///< yaw rate per rad of heading error, 1/s
    double goto_max_turn_radps = 0.5;        ///< go_to_start yaw rate limit, rad/s
    /// Heading errors below this are left alone: turning in small corrections
    /// while stepping in place makes the heading swing (a limit cycle of +-20 deg).
    double goto_heading_deadband_rad = 0.05;
    double goto_arrive_m = 0.04;           ///< arrived (stop) within this distance
    /// The pose estimate of an update before this scenario time is home (below).
    double home_capture_s = 0.5;
    double goto_leave_m = 0.08;            ///< start walking again beyond this distance
    double stop_after_fall_s = 1.0;  ///< `on_fall: stop`: end the scenario this long after a fall
  };
  struct Input {
    double t_s = 0.0;  ///< time since the scenario started (PlayOn), s
    /// Own pose estimate, world frame (for go_to_start); nullopt if none.
    std::optional<Pose2> pose;
    bool fallen = false;  ///< the fall detector's state: stand (zero command) while fallen
  };
  struct Output {
    nao::WalkCommand command;  ///< robot frame, SI
    bool finished = false;          ///< duration reached (or fall timeout): end the run
    bool arrived = false;           ///< go_to_start reached the start point
    const scenario::TimelineEntry* entry = nullptr;  ///< active entry
    /// Set in the one cycle a `fall` entry starts: tip over this way.
    std::optional<scenario::FallDirection> fall_request;
    /// Set in the one cycle a `kick` entry starts: kick so.
    std::optional<scenario::KickSpec> kick_request;
  };

  ScenarioBehaviour(const scenario::Scenario& scenario, const Params& params);
  explicit ScenarioBehaviour(const scenario::Scenario& scenario)
      : ScenarioBehaviour(scenario, Params{}) {}

  Output update(const Input& input, double dt_s);
  void reset() override;

  /// Behaviour: the timeline's command from t_s, the pose and the fall state.
  BehaviourOutput update(const BehaviourInput& input, double dt_s) override;
  bool plays_match() const override { return false; }

  /// The start pose in the world (own team) frame, as the scenario gives it.
  Pose2 start_pose() const override;
  /// Where go_to_start walks to: the own pose estimate at the scenario's first
  /// update, if that came before Params::home_capture_s (where the robot really
  /// started: a beam is noisy), else start_pose().
  Pose2 home() const { return home_.value_or(start_pose()); }

 private:
  nao::WalkCommand go_to_start(const Pose2& pose);

  const scenario::Scenario& scenario_;
  Params params_;
  bool arrived_ = false;
  std::optional<Pose2> home_;
  std::optional<double> fell_at_s_;                   ///< on_fall: stop only
  const scenario::TimelineEntry* last_entry_ = nullptr;  ///< entry of the previous update
};

}  // namespace rc3d::agent
