#pragma once
// Monitor port of simserver-lite (protocol.md §10): the environment predicates,
// the scene graph (full state RSG and incremental RDS), the trainer commands, and
// our own ground-truth stream rc3dGT (documented byte by byte in
// simserver-lite/README.md). Pure functions and value types; the Server owns the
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

/// What the first list of a monitor message reports (§10.2).
struct MonitorGameInfo {
  double game_time_s = 0;
  std::string team_left;   ///< "" = no left team yet
  std::string team_right;  ///< "" = no right team yet
  int half = 1;
  int score_left = 0;
  int score_right = 0;
  PlayMode play_mode = PlayMode::kBeforeKickOff;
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
/// time, teams, half, scores, play_mode. Updates `sent`.
std::string monitor_game_full(const MonitorGameInfo& info, MonitorGameSent& sent);
/// The first list of an update: (time t), then what changed since `sent`.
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

// ---------------------------------------------------------------- trainer commands

namespace trainer {
/// Selects a player: both fields needed to name one (§10.4).
struct PlayerRef {
  std::optional<int> unum;
  std::optional<Team> team;
  bool complete() const { return unum.has_value() && team.has_value(); }
};
struct SetPlayMode {
  PlayMode mode;
};
struct KickOff {
  Team team;
};  ///< kNone = (kickOff None)
struct DropBall {};
struct Ball {
  std::optional<Eigen::Vector3d> p_world_m;
  std::optional<Eigen::Vector3d> v_world_mps;
};
struct Agent {
  PlayerRef player;
  std::optional<Eigen::Vector3d> p_world_m;  ///< (pos x y z): translate, pose kept
  /// (move x y z rot): torso centre, upright, absolute yaw rot in degrees, 0 = faces +y.
  std::optional<Eigen::Vector4d> move;
  std::optional<double> battery;  ///< accepted, no effect (not perceived by the NAO)
};
struct Select {
  PlayerRef player;
  bool any_argument = false;
};  ///< (select) = next player
struct Kill {
  PlayerRef player;
};
struct Repos {
  PlayerRef player;
};
struct Time {
  double game_time_s;
};
struct Score {
  int left;
  int right;
};
struct ReqFullState {};
struct KillSim {};
struct GetAck {};
/// Ours: (rc3dGroundTruth on|off|once).
struct GroundTruthStream {
  enum class Mode { kOn, kOff, kOnce } mode;
};
/// Ours: (rc3dPush (team Left|Right) (unum N) (impulse x y z)), N·s, world frame,
/// on the torso centre (World::push_robot).
struct Push {
  PlayerRef player;
  Eigen::Vector3d impulse_world_ns = Eigen::Vector3d::Zero();
};
/// Known but deliberately ignored: RoboViz's (init).
struct Ignored {
  std::string name;
};
}  // namespace trainer

using TrainerCommand =
    std::variant<trainer::SetPlayMode, trainer::KickOff, trainer::DropBall, trainer::Ball,
                 trainer::Agent, trainer::Select, trainer::Kill, trainer::Repos, trainer::Time,
                 trainer::Score, trainer::ReqFullState, trainer::KillSim, trainer::GetAck,
                 trainer::GroundTruthStream, trainer::Push, trainer::Ignored>;

/// Result of reading one monitor message: valid commands in order, and one reason
/// per command that was dropped (unknown, malformed, out of range).
struct TrainerMessage {
  std::vector<TrainerCommand> commands;
  std::vector<std::string> errors;
};

/// Parses one framed monitor/trainer message (several commands allowed).
TrainerMessage parse_trainer_message(std::string_view message);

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
