#pragma once
// Scenario files: a scripted timeline of walk commands, a start pose and what
// to measure. The file format is YAML (scenarios/README.md); this library
// validates it and hands out SI values. Angles in the file are degrees
// (`*_deg`, `*_dps`), inside they are radians.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rc3d/nao/joints.hpp"
#include "rc3d/nao/walk_command.hpp"

namespace rc3d::scenario {

/// What the behaviour does from `t_s` on.
enum class Action {
  kWalk,       ///< walk with `command` (all zero = stand in double support)
  kGoToStart,  ///< walk back to the start pose with the own position estimate, then stop
  kFall,       ///< fall over on purpose (fall_direction), get up, then walk with `command`
  kKick,       ///< kick (`kick`) once from a stop, then stand
};

/// A kick entry's request: `{t_s: 2, action: kick, kick: {foot: right, distance_m: 6,
/// direction_deg: 0}}` (foot required; no distance_m = the longest kick).
struct KickSpec {
  bool right_foot = true;
  std::optional<double> distance_m;  ///< wanted ball travel, m
  double direction_rad = 0.0;        ///< robot frame, left positive
};

/// Which way an induced fall (Action::kFall) tips the robot.
enum class FallDirection { kFront, kBack };

/// What the agent does after a fall (Scenario::on_fall).
enum class OnFall {
  kGetUp,  ///< get up and carry on with the timeline (the default)
  kStop,   ///< end the run shortly after the fall (the Table 2 runs: no figure from a fall)
};

/// One timeline entry; it holds until the next entry's time.
struct TimelineEntry {
  double t_s = 0.0;  ///< time since PlayOn, s
  Action action = Action::kWalk;
  nao::WalkCommand command;  ///< the walk vector (vx, vy, omega), body frame B
  int line = 0;  ///< 1-based line in the file (for messages)
  FallDirection fall_direction = FallDirection::kFront;  ///< Action::kFall only
  KickSpec kick;                                          ///< Action::kKick only
};

/// Where the runner (not the agent) puts the ball at kick-off, from the robot's
/// ground-truth torso in its heading frame: `ball: {forward_m: 0.2, left_m: -0.05}`.
struct BallPlacement {
  double forward_m = 0.0;
  double left_m = 0.0;
};

/// A push the runner (not the agent) gives the robot: timeline entry
/// `{t_s: 5, action: push, push: {dir_deg: 90, impulse_ns: 3.0, frame: robot}}`.
/// The agent keeps the previous entry's command; pushes are not timeline entries.
struct Push {
  double t_s = 0.0;         ///< time since PlayOn, s
  double dir_rad = 0.0;     ///< direction the push moves the torso, CCW from the frame's +x
  double impulse_ns = 0.0;  ///< impulse on the torso centre, N·s (> 0)
  bool robot_frame = true;  ///< dir in the robot frame (0 = forward, 90 = left) or the field's
  int line = 0;             ///< 1-based line in the file
};

/// Beam pose in the own team frame (protocol.md §6.2).
struct StartPose {
  double x_m = -10.0;
  double y_m = 0.0;
  double rot_rad = 0.0;  ///< heading, 0 = facing the opponent goal, CCW positive
};

/// What the runner measures from ground truth (all optional).
struct Measure {
  /// Mean speed over [from, to] s after PlayOn (the paper's 20 s walks).
  std::optional<std::pair<double, double>> speed_window_s;
  /// Full turns in place whose time is taken (Table 2's 10 turns), counted from turn_from_s.
  std::optional<int> turns;
  double turn_from_s = 0.0;
  /// Final distance to the start point must stay below this (scenario 1), m.
  std::optional<double> return_to_start_max_error_m;
  /// Minimum ground-truth distance covered, m (tests).
  std::optional<double> min_distance_m;
  /// Final state must be a stable stand (no fall, torso upright, slow).
  bool stand_at_end = false;
};

struct Scenario {
  std::string name;         ///< file stem unless `name:` given
  std::string description;  ///< free text
  std::string source_path;  ///< file it came from
  nao::RobotType robot_type = nao::RobotType::kType0;
  StartPose start;
  double duration_s = 0.0;  ///< run time after PlayOn, s
  std::vector<TimelineEntry> timeline;
  Measure measure;
  std::vector<Push> pushes;  ///< `action: push` entries, in time order
  OnFall on_fall = OnFall::kGetUp;  ///< `on_fall: get_up | stop`
  std::optional<BallPlacement> ball;  ///< nullopt: the ball stays where the server has it
};

/// How a run is kicked off, the one rule of both runners: rc3d-episode applies it in
/// process, the Python runner over sockets reads these numbers from to_json()'s
/// "kickoff". Once the torso (ground truth) has been within `kAtStartRadius_m` of the
/// scenario's start point for `kSettle_s` of server time, the trainer sends
/// (kickOff Left)(playMode PlayOn).
struct KickoffRule {
  static constexpr double kAtStartRadius_m = 0.3;
  static constexpr double kSettle_s = 1.0;
};

/// A validation error: `file:line: reason`.
struct ScenarioError {
  std::string file;
  int line = 0;  ///< 1-based; 0 when the file could not be read at all
  std::string reason;
  std::string message() const;
};

using LoadResult = std::variant<Scenario, ScenarioError>;

/// Parse scenario text. `file` is only used in messages and as the default name.
LoadResult parse_scenario(std::string_view text, const std::string& file);
/// Read and parse one file.
LoadResult load_scenario_file(const std::string& path);

/// Folder of the bundled scenario files (scenarios/files in the source tree,
/// overridable with the RC3D_SCENARIO_DIR environment variable).
std::string bundled_scenario_dir();
/// NAME (bundled file NAME.yaml) or a path to a file -> the path to load.
std::string resolve_scenario_path(const std::string& name_or_path);
/// resolve_scenario_path + load_scenario_file.
LoadResult load_scenario(const std::string& name_or_path);

/// The timeline entry active at time t_s after PlayOn; nullptr before the first one.
const TimelineEntry* entry_at(const Scenario& scenario, double t_s);

/// The scenario as JSON (SI units plus the file's degree values), for the runner.
std::string to_json(const Scenario& scenario);

}  // namespace rc3d::scenario
