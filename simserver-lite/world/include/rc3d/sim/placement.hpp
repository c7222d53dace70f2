#pragma once
// Teams, headings and the timing of moves from outside the physics (init, beam, the
// trainer's and the referee's moves): the conventions World::place_robot(),
// translate_robot() and place_ball() take. Included by rc3d/sim/world.hpp.
//
// Heading ("yaw") convention, used everywhere in the World's API:
//   yaw_rad = the angle, counter-clockwise about world +z, from world +x to the
//   robot's forward axis (torso +y). yaw 0 = facing world +x (towards the right
//   goal), pi/2 = facing world +y. The torso rotation is R_world_torso =
//   Rz(yaw_rad - pi/2) (at yaw = pi/2 the torso frame is parallel to the world
//   frame, which is the model file's orientation). The wire conventions differ:
//   use world_yaw_from_beam() and world_yaw_from_trainer_move() to convert.

#include <cstdint>

namespace rc3d::sim {

/// Team of a robot as the game layer assigned it at init.
enum class TeamSide : std::uint8_t { kNone, kLeft, kRight };

/// When a teleport happens relative to the accelerometer sample of the next
/// step() (protocol.md §5.5: ACC is sampled in the pre-physics update). The
/// captures show both orders (see simserver-lite/FIDELITY.md, "Timing"):
enum class PlacementTiming : std::uint8_t {
  /// init and trainer commands: the teleport precedes the sample, so the next ACC
  /// shows the spike (v_after_teleport − v_before)/0.02 − g (real: 29.42 m/s² on z
  /// after init from free fall).
  kBeforeAccelerometerSample,
  /// beam: the real server samples ACC first and beams after it in the same
  /// pre-physics update, so the next ACC is the last pre-beam step's and the one
  /// after it is (v_after_first_step_from_rest − v_before_beam)/0.02 − g.
  kAfterAccelerometerSample,
};

/// Whether a teleport wakes (dBodyEnable) the robot's bodies. The real server's
/// init, beam and BeforeKickOff clearing (SoccerBase::MoveAgent /
/// MoveAndRotateAgent) set positions and zero velocities without waking, so ODE's
/// auto-disable (nao-model.md: on, ODE defaults) keeps counting idle steps: an
/// agent that beams every cycle is frozen for one step in ten (simserver-lite/
/// FIDELITY.md, beam_repeat). The trainer's commands wake the bodies.
enum class BodyWake : std::uint8_t {
  kWake,  ///< trainer move/pos, repos, push
  kKeep,  ///< init, beam, BeforeKickOff clearing: the bodies stay as ODE has them
};

/// When vision (perceive's See, which reads SimSpark's scene graph, not ODE) shows
/// a ball placement. The scene graph takes every pose from ODE after each step();
/// the referee moves the ball after the step, so its move shows one percept later.
enum class SceneGraph : std::uint8_t {
  kUpdateNow,   ///< trainer: seen at once (the server steps before the next percept anyway)
  kAtNextStep,  ///< the referee's ball reset after a step, as SoccerRuleAspect
};

/// Heading in this header's convention from a beam `rot` (degrees, 0 = facing the
/// opponent goal, CCW, protocol.md §6.2) of a robot of `side` (the right team's
/// frame is rotated by 180°). Beam x/y of the right team must be negated by the
/// caller as well.
double world_yaw_from_beam(double rot_deg, TeamSide side);
/// Heading in this header's convention from the trainer command
/// `(agent ... (move x y z rot))` (degrees, absolute, 0 = facing world +y,
/// protocol.md §10.4): yaw = rot + 90°.
double world_yaw_from_trainer_move(double rot_deg);

/// Heading of the default init place: left team faces +x (0), right team −x (pi).
double world_yaw_for_side(TeamSide side);

}  // namespace rc3d::sim
