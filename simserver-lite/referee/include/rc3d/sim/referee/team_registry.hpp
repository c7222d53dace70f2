#pragma once
// The init rules of the stock GameStateAspect (docs/referee.md §5): team names, uniform
// numbers and the heterogeneous robot-type limits, and the default places robots are
// put on by `init`, with the stock's quirks (a refused type leaves its number taken, a
// name is stored even when the init is refused, the right team's places wrap towards
// +x). simserver-lite adds two refusals the stock does not make: uniform numbers outside
// 0-11 and team names longer than RefereeParams::max_team_name_length.

#include "rc3d/nao/model.hpp"
#include "rc3d/sim/referee/match_state.hpp"
#include "rc3d/sim/referee/params.hpp"

#include <Eigen/Core>

#include <array>
#include <set>
#include <string>
#include <string_view>

namespace rc3d::sim::referee {

/// Where `init` puts a robot: torso centre and heading (World yaw convention, 0 = +x).
struct InitPlace {
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();
  double yaw_rad = 0;
};

class TeamRegistry {
 public:
  explicit TeamRegistry(RefereeParams params = {});

  /// The result of RequestUniform: kNone with a reason when refused.
  struct Uniform {
    Team team = Team::kNone;
    int unum = 0;
    std::string error;
  };
  /// GameStateAspect::RequestUniform for a robot of `type`: the team of `name` (a new
  /// name takes the first free side and is kept even if a later step refuses), unum 0 =
  /// the smallest free one, the number registered, then the type limits (a refusal
  /// there leaves the number taken, as in the stock server).
  Uniform request_uniform(int unum, std::string_view name, nao::RobotType type);
  /// ReturnUniform: frees the number and the type count of a robot that leaves.
  void release(Team team, int unum, nao::RobotType type);
  /// RequestInitPosition and RequestInitOrientation: the team's next place (a cursor
  /// down the touch line that never goes back), (0, 0, 10) facing +y without a team.
  InitPlace next_init_place(Team team);

  /// "" if the side has no name yet.
  const std::string& name(Team team) const;
  /// The side a name plays on, kNone if the name is not registered.
  Team side_of(std::string_view team_name) const;
  bool occupied(Team team, int unum) const;
  /// Robots of `type` counted for the team.
  int type_count(Team team, nao::RobotType type) const;

 private:
  static std::size_t side_index(Team team) { return team == Team::kRight ? 1 : 0; }
  Team team_index(std::string_view name);
  std::string type_refusal(std::size_t side, nao::RobotType type) const;

  RefereeParams params_;
  std::array<std::string, 2> names_{};
  std::array<std::set<int>, 2> unums_{};
  std::array<std::array<int, nao::kRobotTypeCount>, 2> type_counts_{};
  /// GameStateAspect's mLeftInit / mRightInit, float as the stock keeps them.
  std::array<std::array<float, 2>, 2> cursor_{};
};

}  // namespace rc3d::sim::referee
