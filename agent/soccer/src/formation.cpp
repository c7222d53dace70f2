#include "rc3d/soccer/formation.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rc3d::soccer::formation {
namespace {

/// Home places, indexed by unum - 1: goalie, two centre backs, two wide backs, a
/// holding midfielder, two midfielders, two wingers, a centre forward.
constexpr std::array<std::array<double, 2>, kPlayers> kHome{{
    {-14.2, 0.0},
    {-11.0, -2.0},
    {-11.0, 2.0},
    {-8.0, -6.0},
    {-8.0, 6.0},
    {-6.0, 0.0},
    {-3.5, -3.5},
    {-3.5, 3.5},
    {-1.0, -7.0},
    {-1.0, 7.0},
    {-2.5, 0.0},
}};

}  // namespace

Vec2 home(int unum) {
  const auto& h = kHome[static_cast<std::size_t>(std::clamp(unum, 1, kPlayers) - 1)];
  return {h[0], h[1]};
}

Vec2 shifted(int unum, const Vec2& ball_m) {
  const Vec2 h = home(unum);
  if (unum == 1) return h;
  Vec2 p(h.x() + 0.5 * (ball_m.x() + 3.0), h.y() + 0.25 * ball_m.y());
  p.x() = std::clamp(p.x(), -Field::kHalfLength_m + Field::kPenaltyDepth_m + 0.6,
                     Field::kHalfLength_m - 1.0);
  p.y() = std::clamp(p.y(), -Field::kHalfWidth_m + 0.5, Field::kHalfWidth_m - 0.5);
  return p;
}

Pose2 kick_off_beam(int unum, bool our_kick_off) {
  if (our_kick_off && unum == kKickOffTaker) {
    const double dir = bearing(Vec2::Zero(), kKickOffTarget_m);
    constexpr double kBehind_m = 0.2;
    return {-kBehind_m * std::cos(dir), -kBehind_m * std::sin(dir), dir};
  }
  const Vec2 h = home(unum);
  return {h.x(), h.y(), 0.0};
}

}  // namespace rc3d::soccer::formation
