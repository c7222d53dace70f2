#pragma once
// Trainer commands of the monitor port (protocol.md §10.4) and ours (rc3dPush,
// rc3dGroundTruth) as typed values, and their parser. Simulation::execute_trainer
// interprets them; the Server reads them from monitor connections, rc3d-episode
// hands them over in process.

#include <Eigen/Core>

#include "rc3d/sim/server/game_state.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rc3d::sim::server {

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

}  // namespace rc3d::sim::server
