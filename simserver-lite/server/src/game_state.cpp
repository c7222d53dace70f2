#include "rc3d/sim/server/game_state.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rc3d::sim::server {

std::string_view team_wire_name(Team team) {
  switch (team) {
    case Team::kLeft:
      return "left";
    case Team::kRight:
      return "right";
    case Team::kNone:
      break;
  }
  return "none";
}

std::optional<Team> team_from_trainer(std::string_view name) {
  if (name == "Left") return Team::kLeft;
  if (name == "Right") return Team::kRight;
  return std::nullopt;
}

parser::TeamSide to_parser_side(Team team) {
  return team == Team::kRight ? parser::TeamSide::kRight : parser::TeamSide::kLeft;
}

// ---------------------------------------------------------------- beam

bool beam_allowed(PlayMode mode) {
  return mode == PlayMode::kBeforeKickOff || mode == PlayMode::kGoalLeft ||
         mode == PlayMode::kGoalRight;
}

BeamResult beam_target(Team team, PlayMode mode, const BeamRequest& request,
                       const std::array<double, 3>& unit_noise) {
  BeamResult result;
  if (!beam_allowed(mode)) {
    result.error = "beam not allowed in play mode " + std::string(to_string(mode));
    return result;
  }
  if (!std::isfinite(request.x_m) || !std::isfinite(request.y_m)) {
    result.error = "non-finite beam position";
    return result;
  }
  // Upstream only checks the position; a non-finite angle would poison the pose.
  if (!std::isfinite(request.rot_deg)) {
    result.error = "non-finite beam angle";
    return result;
  }
  double x = request.x_m + unit_noise[0] * RefereeRules::kBeamNoiseXY_m;
  double y = request.y_m + unit_noise[1] * RefereeRules::kBeamNoiseXY_m;
  const double rot_deg = request.rot_deg + unit_noise[2] * RefereeRules::kBeamNoiseAngle_deg;
  x = std::clamp(x, -nao::Field::kHalfLength_m, 0.0);
  y = std::clamp(y, -nao::Field::kHalfWidth_m, nao::Field::kHalfWidth_m);
  if (team == Team::kRight) {
    x = -x;
    y = -y;
  }
  // The team-less robot's rot has no -90 degree offset: rot 0 faces +y.
  const double yaw = team == Team::kNone ? world_yaw_from_beam(rot_deg, Team::kLeft) +
                                               std::numbers::pi / 2
                                         : world_yaw_from_beam(rot_deg, team);
  const double heading = std::remainder(yaw, 2.0 * std::numbers::pi);
  result.place = FieldPose{Eigen::Vector3d(x, y, nao::Placement::kAgentRadius_m), heading};
  return result;
}

}  // namespace rc3d::sim::server
