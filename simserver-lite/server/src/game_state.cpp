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

// ---------------------------------------------------------------- TeamRegistry

const std::string& TeamRegistry::name(Team team) const {
  static const std::string kEmpty;
  if (team == Team::kNone) return kEmpty;
  return names_[side_index(team)];
}

Team TeamRegistry::side_of(std::string_view team_name) const {
  if (named_[0] && names_[0] == team_name) return Team::kLeft;
  if (named_[1] && names_[1] == team_name) return Team::kRight;
  return Team::kNone;
}

bool TeamRegistry::occupied(Team team, int unum) const {
  if (team == Team::kNone || unum < 1 || unum > RefereeRules::kMaxPlayers) return false;
  return members_[side_index(team)][static_cast<std::size_t>(unum)].has_value();
}

int TeamRegistry::player_count(Team team) const {
  if (team == Team::kNone) return 0;
  const auto& m = members_[side_index(team)];
  return static_cast<int>(std::count_if(m.begin(), m.end(), [](auto& t) { return t.has_value(); }));
}

std::optional<std::string> TeamRegistry::type_quota_violation(Team team,
                                                              nao::RobotType type) const {
  std::array<int, nao::kRobotTypeCount> counts{};
  int players = 0;
  for (const auto& member : members_[side_index(team)]) {
    if (!member) continue;
    ++counts[static_cast<std::size_t>(*member)];
    ++players;
  }
  const auto t = static_cast<std::size_t>(type);
  const int used_before =
      static_cast<int>(std::count_if(counts.begin(), counts.end(), [](int c) { return c > 0; }));
  const int free_slots = RefereeRules::kMaxPlayers - players;
  const int missing = std::max(0, RefereeRules::kMinRobotTypesCount - used_before);
  if (counts[t] > 0 && free_slots <= missing)
    return "robot type quota: the team must still use " + std::to_string(missing) +
           " more type(s) in its last " + std::to_string(free_slots) + " slot(s), type " +
           std::to_string(t) + " is already used";
  ++counts[t];
  if (counts[t] > RefereeRules::kMaxRobotTypeCount)
    return "robot type quota: more than " + std::to_string(RefereeRules::kMaxRobotTypeCount) +
           " robots of type " + std::to_string(t);
  std::array<int, nao::kRobotTypeCount> sorted = counts;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  if (sorted[0] + sorted[1] > RefereeRules::kMaxSumTwoRobotTypes)
    return "robot type quota: more than " + std::to_string(RefereeRules::kMaxSumTwoRobotTypes) +
           " robots in the two most used types";
  return std::nullopt;
}

FieldPose TeamRegistry::next_init_place(Team team) {
  // Upstream GameStateAspect::RequestInitPosition: a per-team cursor that walks
  // down the touch line in steps of 3 agent radii and wraps 2 radii further in.
  auto& cursor = next_place_[side_index(team)];
  FieldPose place;
  place.p_world_m = Eigen::Vector3d(cursor.x(), cursor.y(), nao::Placement::kAgentRadius_m);
  place.heading_rad = world_yaw_for_side(team);
  cursor.y() -= nao::Placement::kInitStepY_m;
  if (cursor.y() < -nao::Field::kHalfWidth_m) {
    cursor.y() = nao::Placement::kInitFirstY_m;
    cursor.x() += (team == Team::kRight ? -1.0 : 1.0) * nao::Placement::kInitWrapStepX_m;
  }
  return place;
}

TeamRegistry::InitResult TeamRegistry::try_init(int unum, std::string_view team_name,
                                                nao::RobotType type) {
  InitResult result;
  constexpr auto kFailed = nao::Placement::kInitFailed_m;
  result.place.p_world_m = Eigen::Vector3d(kFailed.x, kFailed.y, kFailed.z);
  Team team = side_of(team_name);
  const bool new_name = team == Team::kNone;
  if (new_name) {
    if (!named_[0]) {
      team = Team::kLeft;
    } else if (!named_[1]) {
      team = Team::kRight;
    } else {
      result.error = "third team name '" + std::string(team_name) + "' rejected (teams are '" +
                     names_[0] + "' and '" + names_[1] + "')";
      return result;
    }
  }
  if (unum < 0 || unum > RefereeRules::kMaxPlayers) {
    result.error = "uniform number " + std::to_string(unum) + " out of range 0-11";
    return result;
  }
  auto& members = members_[side_index(team)];
  if (unum == 0) {
    for (int n = 1; n <= RefereeRules::kMaxPlayers; ++n) {
      if (!members[static_cast<std::size_t>(n)]) {
        unum = n;
        break;
      }
    }
    if (unum == 0) {
      result.error = "team '" + std::string(team_name) + "' already has 11 players";
      return result;
    }
  } else if (members[static_cast<std::size_t>(unum)]) {
    result.error = "uniform number " + std::to_string(unum) + " already taken in team '" +
                   std::string(team_name) + "'";
    return result;
  }
  if (auto violation = type_quota_violation(team, type)) {
    result.error = *violation;
    return result;
  }
  if (new_name) {
    names_[side_index(team)] = std::string(team_name);
    named_[side_index(team)] = true;
  }
  members[static_cast<std::size_t>(unum)] = type;
  result.team = team;
  result.unum = unum;
  result.place = next_init_place(team);
  return result;
}

void TeamRegistry::release(Team team, int unum) {
  if (team == Team::kNone || unum < 1 || unum > RefereeRules::kMaxPlayers) return;
  members_[side_index(team)][static_cast<std::size_t>(unum)].reset();
}

// ---------------------------------------------------------------- beam

bool beam_allowed(PlayMode mode) {
  return mode == PlayMode::kBeforeKickOff || mode == PlayMode::kGoalLeft ||
         mode == PlayMode::kGoalRight;
}

BeamResult beam_target(Team team, PlayMode mode, const BeamRequest& request,
                       const std::array<double, 3>& unit_noise) {
  BeamResult result;
  if (team == Team::kNone) {
    result.error = "beam before a successful init (no team)";
    return result;
  }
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
  const double heading = std::remainder(world_yaw_from_beam(rot_deg, team), 2.0 * std::numbers::pi);
  result.place = FieldPose{Eigen::Vector3d(x, y, nao::Placement::kAgentRadius_m), heading};
  return result;
}

}  // namespace rc3d::sim::server
