#pragma once
// The foul records of the stock referee (SoccerRuleAspect::Foul): what the monitor
// stream's `(foul <index> <type> <team> <unum>)` predicates carry (docs/referee.md §4.8).

#include "rc3d/sim/referee/match_state.hpp"
#include "rc3d/sim/world.hpp"

#include <cstdint>

namespace rc3d::sim::referee {

/// EFoulType, in the stock's numbering.
enum class FoulType : std::uint8_t {
  kNone = 255,  ///< FT_None (not a record type)
  kCrowding = 0,
  kTouching = 1,
  kIllegalDefence = 2,
  kIllegalAttack = 3,
  kIncapable = 4,
  kKickOff = 5,
  kCharging = 6,
  kSelfCollision = 7,
};

struct FoulRecord {
  int index = 0;  ///< 1, 2, ... in the order the referee recorded them
  FoulType type = FoulType::kNone;
  RobotId robot;  ///< who committed it
  Team team = Team::kNone;
  int unum = 0;
};

}  // namespace rc3d::sim::referee
