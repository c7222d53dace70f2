#pragma once
// The agent-facing game rules of simserver-lite that are not the referee's: team names
// on the wire and the beam rule. The referee (play modes, clock, fouls) and the init
// rules are rc3d_sim_referee (rc3d/sim/referee/). Pure logic (no sockets, no physics);
// section numbers refer to protocol.md.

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

/// Constants of naosoccersim.rb (§8) for the beam rule (the referee's and the init
/// rules' are rc3d::sim::referee::RefereeParams; the field, ball and placement numbers
/// live in rc3d/nao/world.hpp).
struct RefereeRules {
  static constexpr double kBeamNoiseXY_m = 0.05;
  static constexpr double kBeamNoiseAngle_deg = 10.0;
};

/// A robot's place on the field: torso centre and heading in the World's yaw
/// convention (direction of the robot's forward axis, torso +y, radians from world
/// +x, counter-clockwise).
struct FieldPose {
  Eigen::Vector3d p_world_m{0, 0, 0};
  double heading_rad = 0.0;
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
/// A robot without a team is beamed too, as in the stock server: no flip, and its rot
/// 0 faces +y (RequestInitOrientation gives it no offset). Rejects non-finite values
/// and play modes that forbid it.
BeamResult beam_target(Team team, PlayMode mode, const BeamRequest& request,
                       const std::array<double, 3>& unit_noise);

}  // namespace rc3d::sim::server
