#pragma once
// Where each player stands: a home place per uniform number, shifted towards the
// ball while playing, and the kick-off places to beam to (own half; the kick-off
// taker at the ball when the kick-off is ours).

#include "rc3d/soccer/geometry.hpp"

namespace rc3d::soccer::formation {

inline constexpr int kPlayers = 11;

/// The home place of `unum` (1-11), own team field frame, facing the opponent goal.
Vec2 home(int unum);
/// The place while playing: home shifted by the ball (x follows the ball by
/// half its x, y by a quarter of its y), kept out of the own penalty area but for
/// the goalie and inside the field.
Vec2 shifted(int unum, const Vec2& ball_m);
/// The beam pose before a kick-off (facing the opponent goal). With `our_kick_off`
/// the kick-off taker stands lined up behind the ball toward kKickOffTarget_m.
Pose2 kick_off_beam(int unum, bool our_kick_off);
/// The uniform number that takes our kick-off.
inline constexpr int kKickOffTaker = 11;
/// Our kick-off is indirect (no goal until the ball has left the centre circle or
/// an opponent touched it): the taker kicks toward this point, diagonally forward
/// to the left, out of the circle (SoccerBehaviour beams it lined up for that kick).
inline const Vec2 kKickOffTarget_m{3.0, 5.0};

}  // namespace rc3d::soccer::formation
