#pragma once
// The agent-facing game rules of simserver-lite that are not the referee's: teams and
// the init rules, default places, the beam rule. The referee (play modes, clock, fouls)
// is rc3d_sim_referee (rc3d/sim/referee/referee.hpp). Pure logic (no sockets, no
// physics); section numbers refer to protocol.md.

#include <Eigen/Core>

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/sim/world.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rc3d::sim::server {

/// Play modes: the parser's enum, in the monitor header's index order (§9.1).
using PlayMode = parser::PlayMode;
/// A team side: the World's enum (kNone = not (yet) in a team).
using Team = TeamSide;

/// "left" / "right" / "none" as in GS (§5.3).
std::string_view team_wire_name(Team team);
/// Trainer spelling: exactly "Left" or "Right" (§10.4).
std::optional<Team> team_from_trainer(std::string_view name);
/// The parser's side of a team (precondition: team != kNone).
parser::TeamSide to_parser_side(Team team);

/// Constants of naosoccersim.rb (§8) for the init and beam rules (the referee's are
/// rc3d::sim::referee::RefereeParams; the field, ball and placement numbers live in
/// rc3d/nao/world.hpp).
struct RefereeRules {
  static constexpr double kBeamNoiseXY_m = 0.05;
  static constexpr double kBeamNoiseAngle_deg = 10.0;
  static constexpr int kMaxPlayers = 11;
  static constexpr int kMaxRobotTypeCount = 7;
  static constexpr int kMaxSumTwoRobotTypes = 9;
  static constexpr int kMinRobotTypesCount = 3;
};

/// A robot's place on the field: torso centre and heading in the World's yaw
/// convention (direction of the robot's forward axis, torso +y, radians from world
/// +x, counter-clockwise).
struct FieldPose {
  Eigen::Vector3d p_world_m{0, 0, 0};
  double heading_rad = 0.0;
};

/// Team names, uniform numbers and robot types of every initialised player, with
/// the init rules of §3.
class TeamRegistry {
 public:
  struct InitResult {
    Team team = Team::kNone;  ///< kNone = rejected
    int unum = 0;
    FieldPose place;    ///< default init place (§3); (0,0,10) when rejected
    std::string error;  ///< reason when rejected
  };

  /// Applies (init (unum n)(teamname name)) for a robot of `type`. unum 0 picks the
  /// smallest free number. Rejections: a third team name, numbers outside 0-11
  /// (upstream has no check but its arrays hold 0-11), a taken number, a full team,
  /// the heterogeneous-type quota.
  InitResult try_init(int unum, std::string_view team_name, nao::RobotType type);

  /// Frees a player's number (disconnect or trainer kill). The team name stays.
  void release(Team team, int unum);

  /// "" if the side has no name yet.
  const std::string& name(Team team) const;
  /// The side a name plays on, kNone if the name is not registered.
  Team side_of(std::string_view team_name) const;
  bool occupied(Team team, int unum) const;
  int player_count(Team team) const;

  /// The quota check alone: may a robot of `type` join `team` now? Reason if not.
  std::optional<std::string> type_quota_violation(Team team, nao::RobotType type) const;

 private:
  static std::size_t side_index(Team team) { return team == Team::kRight ? 1 : 0; }
  FieldPose next_init_place(Team team);

  std::array<std::string, 2> names_{};
  std::array<bool, 2> named_{false, false};
  /// members_[side][unum] = robot type of that player (index 0 unused).
  std::array<std::array<std::optional<nao::RobotType>, 12>, 2> members_{};
  /// Next default place per side (upstream GameStateAspect::RequestInitPosition).
  std::array<Eigen::Vector2d, 2> next_place_{
      Eigen::Vector2d(nao::Placement::kInitX_m, nao::Placement::kInitFirstY_m),
      Eigen::Vector2d(-nao::Placement::kInitX_m, nao::Placement::kInitFirstY_m)};
};

/// The beam effector's arguments, own-team frame (§6.2).
struct BeamRequest {
  double x_m = 0;
  double y_m = 0;
  double rot_deg = 0;
};

/// Result of beam_target: the torso place, or why the beam is ignored.
struct BeamResult {
  std::optional<FieldPose> place;
  std::string error;
};

/// True in the play modes where beam is allowed: BeforeKickOff, Goal_Left, Goal_Right.
bool beam_allowed(PlayMode mode);

/// Where (beam x y rot) puts a robot of `team` (§6.2): adds `unit_noise` (each
/// component in [-1, 1], scaled by 0.05 m / 0.05 m / 10 deg; zeros when noise is
/// off), clamps x to [-15, 0] and y to [-10, 10] in the own-team frame, converts to
/// the world frame (x and y negated and heading + pi for the right team), z = 0.4.
/// Rejects non-finite values, a robot without a team and play modes that forbid it.
BeamResult beam_target(Team team, PlayMode mode, const BeamRequest& request,
                       const std::array<double, 3>& unit_noise);

}  // namespace rc3d::sim::server
