#pragma once
// What a play mode means for our team (protocol.md §9): stand where we were
// beamed, take a set piece, keep away from theirs, or play.

#include "rc3d/parser/perception.hpp"

namespace rc3d::soccer {

enum class Situation {
  kBeamAndWait,     ///< BeforeKickOff, Goal_X: beam to the kick-off places, stand
  kOurKickOff,      ///< the kick-off taker plays the ball out of the circle (indirect)
  kTheirKickOff,    ///< stand (the server keeps us out of the circle)
  kOurSetPiece,     ///< kick-in, corner, goal kick, free kick, pass mode: ours to take
  kTheirSetPiece,   ///< theirs: everyone keeps Params::keep_away_m from the ball
  kPlayOn,
  kStop,            ///< GameOver or a mode we do not know: stand
};
const char* to_string(Situation s);

/// The situation of play mode `mode` for a team on `side`.
Situation situation(parser::PlayMode mode, parser::TeamSide side);
/// A goal was scored by the team on `side` (Goal_Left for the left team...).
bool we_scored(parser::PlayMode mode, parser::TeamSide side);

}  // namespace rc3d::soccer
