#include "rc3d/soccer/play_modes.hpp"

namespace rc3d::soccer {

const char* to_string(Situation s) {
  switch (s) {
    case Situation::kBeamAndWait: return "beam-and-wait";
    case Situation::kOurKickOff: return "our-kick-off";
    case Situation::kTheirKickOff: return "their-kick-off";
    case Situation::kOurSetPiece: return "our-set-piece";
    case Situation::kTheirSetPiece: return "their-set-piece";
    case Situation::kPlayOn: return "play-on";
    case Situation::kStop: return "stop";
  }
  return "?";
}

Situation situation(parser::PlayMode mode, parser::TeamSide side) {
  using M = parser::PlayMode;
  const bool left = side == parser::TeamSide::kLeft;
  // A mode named for the left team is ours when we are left.
  const auto ours_if_left = [left](bool left_mode, Situation ours, Situation theirs) {
    return left_mode == left ? ours : theirs;
  };
  switch (mode) {
    case M::kBeforeKickOff:
    case M::kGoalLeft:
    case M::kGoalRight: return Situation::kBeamAndWait;
    case M::kKickOffLeft:
    case M::kKickOffRight:
      return ours_if_left(mode == M::kKickOffLeft, Situation::kOurKickOff, Situation::kTheirKickOff);
    case M::kPlayOn: return Situation::kPlayOn;
    case M::kKickInLeft:
    case M::kCornerKickLeft:
    case M::kGoalKickLeft:
    case M::kFreeKickLeft:
    case M::kDirectFreeKickLeft:
    case M::kPassLeft:
    case M::kOffsideRight:  // the right team was offside: the left team's free kick
      return ours_if_left(true, Situation::kOurSetPiece, Situation::kTheirSetPiece);
    case M::kKickInRight:
    case M::kCornerKickRight:
    case M::kGoalKickRight:
    case M::kFreeKickRight:
    case M::kDirectFreeKickRight:
    case M::kPassRight:
    case M::kOffsideLeft:
      return ours_if_left(false, Situation::kOurSetPiece, Situation::kTheirSetPiece);
    case M::kGameOver:
    case M::kUnknown: return Situation::kStop;
  }
  return Situation::kStop;
}

bool we_scored(parser::PlayMode mode, parser::TeamSide side) {
  return (mode == parser::PlayMode::kGoalLeft && side == parser::TeamSide::kLeft) ||
         (mode == parser::PlayMode::kGoalRight && side == parser::TeamSide::kRight);
}

}  // namespace rc3d::soccer
