#pragma once
// Replays a capture of the real rcssserver3d (tests/data/rcssserver3d/X.txt with
// the agent's commands X.sent.txt) into an rc3d::sim::World with the real
// server's timing, and keeps both percept streams side by side.
//
// Timing (derived from the captures' ACC, see FIDELITY.md): the robot is created
// one cycle before message 1 (message 1's ACC is the free-fall sample of that
// first step); message k is the percept after physics step k; the reply the
// agent sent after message k (line k of X.sent.txt) is applied before step k+2,
// so it first shows in message k+2.

#include "rc3d/nao/joints.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/sim/world.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rc3d::sim::test {

struct ReplayCycle {
  parser::Perception real;  ///< message k of the capture
  parser::Perception sim;   ///< our percept after step k
  GroundTruth truth;        ///< our ground truth after step k
};

struct Replay {
  std::vector<ReplayCycle> cycles;  ///< index 0 = message 1
  std::string error;                ///< non-empty if the capture could not be replayed
};

/// Replays capture `name` (e.g. "standing") for a robot of `type`, noise off.
/// `init_index`: how many left-team inits the real server had handled before this
/// one. The four captures come from one server run (their `time` stamps follow
/// each other: standing 6.06 s, moving 12.76 s, type4 18.96 s, unitvel_he1 25.14 s)
/// and the server hands out the default places y = 9.2, 8.0, 6.8, 5.6 in init
/// order, not by unum (each agent had unum 1); unitvel_he1's vision confirms
/// y = 5.6 (least-squares fit of its flags: (−14.22, 5.60)).
/// Where the real server's (noisy) beam put the robot, world frame.
struct BeamPose {
  double x_m = 0;
  double y_m = 0;
  double yaw_rad = 0;  ///< rc3d/sim/world.hpp convention (0 = facing +x)
};

/// `beam_override`: place the robot here instead of at the beam command's
/// noise-free target (the real server adds up to ±0.05 m and ±10°).
Replay run_replay(const std::string& name, nao::RobotType type, int init_index,
                  std::optional<BeamPose> beam_override = std::nullopt);

/// Estimates the pose of a robot standing upright with its head straight from
/// the flags, goal posts and the ball (on the centre spot before kick-off) it
/// sees: least squares over bearing and distance, camera height 0.54 m.
BeamPose fit_pose_from_vision(const parser::Vision& vision);

/// Fall time of a percept stream, s after message 1: the first message after
/// `from_index` where ACC z (torso up axis) is below g/2 and stays below for the
/// next 10 messages; nullopt if the robot never falls.
std::optional<double> fall_time_s(const std::vector<parser::Perception>& stream,
                                  std::size_t from_index);

/// Which torso axis points up at the end of a stream (mean ACC of the last 25
/// messages): "back" (+y up), "front" (−y), "left side" (+x up: lying on its left),
/// "right side" (−x), "upright" (+z).
std::string lying_side(const std::vector<parser::Perception>& stream);

}  // namespace rc3d::sim::test
