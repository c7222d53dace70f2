// GameStateAspect's init rules (docs/referee.md §5): GetTeamIndex, RequestUniform,
// InsertUnum, InsertRobotType, ReturnUniform and RequestInitPosition.
#include "rc3d/sim/referee/team_registry.hpp"

#include <algorithm>
#include <numbers>

namespace rc3d::sim::referee {

TeamRegistry::TeamRegistry(RefereeParams params) : params_(params) {
  // GameStateAspect::OnLink: two radii in from the corner of each half, float.
  const float length = params_.field_length_m;
  const float width = params_.field_width_m;
  const float r = params_.agent_radius_m;
  const auto x = static_cast<float>(length / 2.0 - r * 2);
  const float y = width / 2 - r * 2;
  cursor_[0] = {-x, y};
  cursor_[1] = {x, y};
}

Team TeamRegistry::team_index(std::string_view name) {
  // The first empty slot takes the name (an empty name leaves it empty, so a later
  // real name takes the same side); a third name has no side.
  for (std::size_t i = 0; i < 2; ++i) {
    if (names_[i].empty()) {
      names_[i] = std::string(name);
      return i == 0 ? Team::kLeft : Team::kRight;
    }
    if (names_[i] == name) return i == 0 ? Team::kLeft : Team::kRight;
  }
  return Team::kNone;
}

std::string TeamRegistry::type_refusal(std::size_t side, nao::RobotType type) const {
  const auto& counts = type_counts_[side];
  const auto t = static_cast<std::size_t>(type);
  int robots = 0;
  int types_used = 0;
  int max_two = 0;  // the new robot's type and any other, after the insertion
  for (std::size_t j = 0; j < counts.size(); ++j) {
    if (counts[j] > 0) {
      robots += counts[j];
      ++types_used;
    }
    max_two = std::max(max_two, counts[t] + 1 + (j != t ? counts[j] : 0));
  }
  const std::string name = "type " + std::to_string(t);
  if (counts[t] == params_.max_robot_type_count)
    return "robot type limit: already " + std::to_string(counts[t]) + " robots of " + name;
  if (max_two > params_.max_sum_two_robot_types)
    return "robot type limit: more than " + std::to_string(params_.max_sum_two_robot_types) +
           " robots of two types with " + name;
  if (11 - robots <= params_.min_robot_types_count - types_used && counts[t] != 0)
    return "robot type limit: the team must use " +
           std::to_string(params_.min_robot_types_count) + " types and " + name +
           " is used already";
  return {};
}

TeamRegistry::Uniform TeamRegistry::request_uniform(int unum, std::string_view name,
                                                    nao::RobotType type) {
  Uniform out;
  if (static_cast<int>(name.size()) > params_.max_team_name_length) {
    out.error = "team name of " + std::to_string(name.size()) + " characters (at most " +
                std::to_string(params_.max_team_name_length) + ")";
    return out;
  }
  const Team team = team_index(name);
  if (team == Team::kNone) {
    out.error = "third team name '" + std::string(name) + "' (the teams are '" + names_[0] +
                "' and '" + names_[1] + "')";
    return out;
  }
  const std::size_t side = side_index(team);
  auto& unums = unums_[side];
  if (unum < 0 || unum > 11) {
    out.error = "uniform number " + std::to_string(unum) + " outside 0-11";
    return out;
  }
  if (unum == 0) {
    for (int n = 1; n <= 11 && unum == 0; ++n)
      if (unums.count(n) == 0) unum = n;
  }
  if (unums.size() >= 11 || unum == 0 || unums.count(unum) != 0) {
    out.error = unums.size() >= 11 ? "team '" + std::string(name) + "' has 11 players"
                                   : "uniform number " + std::to_string(unum) +
                                         " is taken in team '" + std::string(name) + "'";
    return out;
  }
  unums.insert(unum);
  if (std::string refusal = type_refusal(side, type); !refusal.empty()) {
    // The stock server does not give the number back: it stays taken.
    out.error = refusal + " (uniform number " + std::to_string(unum) + " stays taken)";
    return out;
  }
  ++type_counts_[side][static_cast<std::size_t>(type)];
  out.team = team;
  out.unum = unum;
  return out;
}

void TeamRegistry::release(Team team, int unum, nao::RobotType type) {
  if (team == Team::kNone) return;
  const std::size_t side = side_index(team);
  if (unums_[side].erase(unum) == 0) return;
  int& count = type_counts_[side][static_cast<std::size_t>(type)];
  if (count > 0) --count;
}

InitPlace TeamRegistry::next_init_place(Team team) {
  InitPlace place;
  if (team == Team::kNone) {
    place.p_world_m = Eigen::Vector3d(0, 0, 10);
    place.yaw_rad = std::numbers::pi / 2;  // RequestInitOrientation: 0 degrees, facing +y
    return place;
  }
  auto& cursor = cursor_[side_index(team)];
  place.p_world_m = Eigen::Vector3d(cursor[0], cursor[1], params_.agent_radius_m);
  place.yaw_rad = team == Team::kRight ? std::numbers::pi : 0.0;  // facing the other goal
  const float r = params_.agent_radius_m;
  cursor[1] -= r * 3;
  if (cursor[1] < -params_.field_width_m / 2.0) {
    cursor[1] = params_.field_width_m / 2 - r * 2;
    cursor[0] += r * 2;  // towards +x for both teams, as the stock server does
  }
  return place;
}

const std::string& TeamRegistry::name(Team team) const {
  static const std::string kNoName;
  return team == Team::kNone ? kNoName : names_[side_index(team)];
}

Team TeamRegistry::side_of(std::string_view team_name) const {
  if (!names_[0].empty() && names_[0] == team_name) return Team::kLeft;
  if (!names_[1].empty() && names_[1] == team_name) return Team::kRight;
  return Team::kNone;
}

bool TeamRegistry::occupied(Team team, int unum) const {
  return team != Team::kNone && unums_[side_index(team)].count(unum) != 0;
}

int TeamRegistry::type_count(Team team, nao::RobotType type) const {
  return team == Team::kNone ? 0 : type_counts_[side_index(team)][static_cast<std::size_t>(type)];
}

}  // namespace rc3d::sim::referee
