#pragma once
// The keyframes of the fall motions for the NAO of nao-model.md (joint signs of
// §3.1; angles in radians): tipping over on purpose, the lying pose, getting up
// from the front and from the back, rolling off a side. Tuned in simserver-lite
// for robot type 0; type 4 has its own rise, the longer-limbed types 1 and
// 3 their own front fold and rise (docs/results/get-up.md gives what was measured
// for each type).

#include "rc3d/agent/keyframe_motion.hpp"

namespace rc3d::agent {

/// Tip over forward / backward from standing or walking.
KeyframeSequence fall_front_keyframes(nao::RobotType type);
KeyframeSequence fall_back_keyframes(nao::RobotType type);
/// Straight body, arms along it: a pose that lies still on the front or the back.
KeyframeSequence lying_keyframes(nao::RobotType type);
/// From lying face down (face up) to standing in the walk's start posture.
KeyframeSequence get_up_front_keyframes(nao::RobotType type);
KeyframeSequence get_up_back_keyframes(nao::RobotType type);
/// From lying on a side onto the front or back.
KeyframeSequence roll_over_keyframes(nao::RobotType type);

}  // namespace rc3d::agent
