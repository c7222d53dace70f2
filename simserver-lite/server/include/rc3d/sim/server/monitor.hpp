#pragma once
// Monitor port of simserver-lite (protocol.md §10): the environment predicates,
// the scene graph (full state RSG and incremental RDS) and our own ground-truth
// stream rc3dGT (documented byte by byte in simserver-lite/README.md); the trainer
// commands are in trainer.hpp. Pure functions and value types; the Server owns the
// sockets.

#include <Eigen/Core>

#include "rc3d/nao/joints.hpp"
#include "rc3d/nao/model.hpp"
#include "rc3d/sim/server/game_state.hpp"
#include "rc3d/sim/world.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rc3d::sim::server {

// ---------------------------------------------------------------- game predicates

/// One `(foul <index> <type> <team> <unum>)` predicate (docs/referee.md §4.8, §6):
/// the foul record's running number, its EFoulType, team index (1 left, 2 right).
struct MonitorFoul {
  int index = 0;
  int type = 0;
  int team = 0;
  int unum = 0;
};

/// What the first list of a monitor message reports (§10.2).
struct MonitorGameInfo {
  double game_time_s = 0;
  std::string team_left;   ///< "" = no left team yet
  std::string team_right;  ///< "" = no right team yet
  int half = 1;
  int score_left = 0;
  int score_right = 0;
  PlayMode play_mode = PlayMode::kBeforeKickOff;
  /// Seconds a team still may not score after its pass mode, sent in every message
  /// while PlayOn runs and the team is in that window (docs/referee.md §4.7).
  std::optional<double> pass_mode_score_wait_left_s;
  std::optional<double> pass_mode_score_wait_right_s;
  /// Foul records not yet sent to any monitor, in order.
  std::vector<MonitorFoul> fouls;
};

/// Per-monitor memory of what was sent, so that updates carry only changes.
struct MonitorGameSent {
  bool team_left = false;
  bool team_right = false;
  int half = -1;
  int score_left = -1;
  int score_right = -1;
  int play_mode = -1;
};

/// The first list of a full state: the rule constants in the real server's order
/// and spelling (compare line 1 of tests/data/rcssserver3d/monitor.txt), play_modes,
/// time, teams, half, scores, play_mode, pass-mode waits, fouls. Updates `sent`.
std::string monitor_game_full(const MonitorGameInfo& info, MonitorGameSent& sent);
/// The first list of an update: (time t), then what changed since `sent`, the
/// pass-mode waits and the fouls of `info`.
std::string monitor_game_update(const MonitorGameInfo& info, MonitorGameSent& sent);

/// A number in the monitor's format: default C++ stream format (6 significant
/// digits), "-0" kept as the real server writes it.
std::string monitor_number(double value);

// ---------------------------------------------------------------- scene graph

/// One robot as the monitor draws it.
struct MonitorRobot {
  Team team = Team::kNone;
  int unum = 0;
  nao::RobotType type = nao::RobotType::kType0;
  std::vector<Pose> bodies;  ///< one per existing body, in nao::BodyId order
};

/// What the scene graph shows this cycle.
struct MonitorScene {
  Eigen::Vector3d ball_world_m = Eigen::Vector3d::Zero();
  std::vector<MonitorRobot> robots;
};

/// Writes the scene graph part (after `(RSG 0 1)` / `(RDS 0 1)`). Keeps, per
/// monitor connection, the last matrices sent so that an update contains a
/// transform only if an element changed by more than 0.005 (§10.3).
///
/// Tree (full state): two lights, the field and skybox meshes, the two goals, the
/// ball (`models/soccerball.obj`, so RoboViz finds it), then per robot a root TRF
/// with one TRF per body in nao::BodyId order carrying the mesh names and
/// materials of the real tree for the main bodies (torso `models/naobody<type>.obj`
/// with matLeft/matRight and matNum<unum>, head, arms, thighs, shanks, feet) and a
/// small sphere (SMN) for the others. Not reproduced: the goal sub-nodes, walls,
/// flags' empty TRFs and the exact mesh offsets of the real tree.
class MonitorSceneWriter {
 public:
  /// Full state graph; remembers its matrices and its structure.
  std::string full(const MonitorScene& scene);
  /// Update graph. Precondition: same structure as the last full() (same robots,
  /// same body counts); see same_structure().
  std::string update(const MonitorScene& scene);
  /// True if `scene` has the structure of the last full() (else send a full state).
  bool same_structure(const MonitorScene& scene) const;

 private:
  using Matrix = std::array<double, 16>;
  std::vector<Matrix> last_;                ///< ball, then every robot body, in tree order
  std::vector<std::pair<int, int>> shape_;  ///< (team|unum key, body count) per robot
};

/// Column-major 4x4 of a pose, as SLT writes it (m12..m14 = translation).
std::array<double, 16> slt_matrix(const Pose& pose);

// ---------------------------------------------------------------- rc3dGT stream

/// One robot's entry of the ground-truth stream.
struct GroundTruthEntry {
  Team team = Team::kNone;
  int unum = 0;
  GroundTruth truth;
};

/// `(rc3dGT (t <sim time>) (agent ...)* (ball x y z))`, see simserver-lite/README.md.
std::string ground_truth_message(double sim_time_s, const std::vector<GroundTruthEntry>& agents,
                                 const Eigen::Vector3d& ball_world_m);

/// The header line (with newline) of the --log file: ground truth per cycle as CSV.
std::string_view ground_truth_log_header();
/// The --log rows of one cycle: one line per robot (see ground_truth_log_header()).
std::string ground_truth_log_rows(std::uint64_t cycle, double sim_time_s, double game_time_s,
                                  PlayMode play_mode, const std::vector<GroundTruthEntry>& agents,
                                  const Eigen::Vector3d& ball_world_m);

}  // namespace rc3d::sim::server
