#pragma once
// Who does what: the goalie is number 1; of the others alive, the one with the
// lowest cost to reach the ball (time to walk there, more when down) goes for it,
// the next one supports it, the rest hold their formation places. Every player
// computes this from the same team picture (own pose, the teammates' radio), and
// the player already on the ball has its cost lowered by Params::keep_bonus_s, so
// the on-ball player does not flip between two of nearly equal cost.

#include <array>
#include <optional>

#include "rc3d/soccer/geometry.hpp"

namespace rc3d::soccer {

enum class Role { kGoalie, kOnBall, kSupporter, kFormation };
const char* to_string(Role role);

struct RoleAssigner {
  struct Params {
    double speed_mps = 0.7;        ///< walking speed for the time to reach
    double fallen_penalty_s = 4.0; ///< getting up first
    double keep_bonus_s = 1.5;     ///< the current on-ball player's advantage
    int goalie_unum = 1;
  };
  /// One player as the team sees it.
  struct Candidate {
    bool alive = false;
    Vec2 position_m = Vec2::Zero();
    bool fallen = false;
    bool on_ball = false;  ///< it claims the ball now (its last message, or the own role)
  };
  struct Output {
    std::optional<int> on_ball;    ///< unum
    std::optional<int> supporter;  ///< unum
  };
  /// `team` indexed by unum (0 unused).
  static Output assign(const std::array<Candidate, 12>& team, const Vec2& ball_m,
                       const Params& params);
  static Role role_of(int unum, const Output& roles, const Params& params);
  /// The cost of one candidate, s.
  static double cost(const Candidate& c, const Vec2& ball_m, const Params& params);
};

}  // namespace rc3d::soccer
