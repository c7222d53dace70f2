#pragma once
// The physics world of simserver-lite: the ODE simulation of the NAOs, the field,
// the goals and the ball of rcssserver3d 0.7.3, and the perceptor values it
// produces (GYR, ACC, HJ, FRP, See). Specs: docs/nao-model.md §2-§8 and
// docs/protocol.md §2 (cycle order), §5 (perceptors), §6.1 (hinge effector), §6.2
// (beam placement). Every number of the robot comes from rc3d/nao/model.hpp,
// every number of the world from rc3d/nao/world.hpp.
//
// This is the one header users include. It includes the World's vocabulary:
//   rc3d/sim/placement.hpp      - TeamSide, the heading convention, placement timings
//   rc3d/sim/ground_truth.hpp   - Pose, GroundTruth, BallTruth, Aabb
//   rc3d/sim/self_collision.hpp - the referee's box test and frozen effectors
//
// Frames (rc3d/nao/frames.hpp lists them all): the world frame W (x towards the
// right goal), the torso and other body frames (x = robot's right, y = forward,
// z = up), the camera (= head body) frame and the foot (toe) body frames.
//
// Heading ("yaw") convention of this API: rc3d/sim/placement.hpp (yaw 0 = facing
// world +x, counter-clockwise, R_world_torso = Rz(yaw_rad - pi/2)).
//
// Cycle (protocol.md §2.2), as the networking layer drives it every 20 ms:
//   1. StartCycle: set_joint_velocity() for every hinge command read this cycle
//      (immediate, last wins); place_robot()/translate_robot()/place_ball() for
//      init, beam and trainer commands (the real server applies init/beam in the
//      pre-physics update of the same cycle, i.e. before the next step() — so
//      calling them any time before step() is equivalent; pass
//      PlacementTiming::kAfterAccelerometerSample for beam).
//   2. send the percepts made at the end of the previous cycle.
//   3. step(): drag, accelerometer sample, collision, one dWorldStep(0.02), the
//      scene graph (every pose, for vision) taken from ODE.
//   4. the referee's moves (translate_robot, place_ball with SceneGraph::kAtNextStep),
//      as SimSpark's game control update after the step.
//   5. perceive() for every robot -> the percepts to send next cycle. Vision reads
//      the scene graph of step 3, the other perceptors ODE as it is now.
// Timing seen in the real server's captures (simserver-lite/FIDELITY.md): the
// robot is built by `scene` one cycle before its first percept, i.e. the first
// percept sent is the one made after the robot's second step(); a command read
// after percept k is applied before the step that makes percept k+2.
//
// Deterministic: the same calls with the same WorldParams::seed give bit-identical
// results (one ODE world per World, no global random state is used). Not thread
// safe: use one World from one thread at a time.

#include "rc3d/sim/ground_truth.hpp"
#include "rc3d/sim/placement.hpp"
#include "rc3d/sim/self_collision.hpp"

#include "rc3d/nao/joints.hpp"
#include "rc3d/nao/model.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rc3d::parser {
struct Perception;
}  // namespace rc3d::parser

namespace rc3d::sim {

/// Physics cycle (protocol.md §2.1): one dWorldStep of this size per step().
inline constexpr double kStep_s = 0.02;

/// Handle of a robot in a World. Never reused within one World.
struct RobotId {
  std::uint32_t value = 0;
  friend bool operator==(RobotId, RobotId) = default;
  friend auto operator<=>(RobotId, RobotId) = default;
};

/// Construction-time settings of the world.
struct WorldParams {
  /// Vision noise of protocol.md §5.8.5 (calibration offset per robot, gaussian
  /// distance/angle noise per vision cycle). The real server has it on. As in
  /// SimSpark's source the calibration offset is a world-frame shift of the
  /// camera position and object distances are reported without it (see
  /// simserver-lite/FIDELITY.md).
  bool vision_noise = true;
  /// Seed of every random draw of the world (calibration offsets, vision noise).
  std::uint64_t seed = 1;
  /// Add the real server's optional ground truth to See: mypos, myorien, ballpos
  /// (protocol.md §5.8, "Optional ground truth"), in the robot's team frame.
  bool ground_truth_in_see = false;
  /// Threads for dWorldStep's island processing (each robot standing apart is
  /// its own island). 1 = the caller's thread only (the real server's setup).
  /// Results do not depend on it: every island is solved on its own.
  int physics_threads = 1;
};

/// One contact point between colliders of two different robots in the last step(),
/// for the referee's touch groups and charging (docs/referee.md §4.2, §4.3). The
/// stock server calls a collider's AgentCollisionHandler for it; every collider of
/// the NAO carries one except the feet and toes.
struct RobotContact {
  RobotId a;                   ///< the robot of the pair's first geom
  RobotId b;                   ///< the robot of the second geom
  bool a_has_handler = false;  ///< a's collider is not a foot or toe
  bool b_has_handler = false;
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();  ///< ODE contact position
};

/// What set_joint_velocity() did with a command.
enum class JointCommandResult : std::uint8_t {
  kApplied,         ///< written to the motor as given
  kClamped,         ///< written, clamped to the joint's max speed
  kIgnoredAtLimit,  ///< current angle at/over a limit: ignored (0.7.3 rule), old velocity stays
  kNoSuchJoint,     ///< the robot type has no such joint (toes on types 0-3) or no robot
  kNotFinite,       ///< nan/inf: ignored (the real server would hand it to ODE)
};

class World {
 public:
  explicit World(WorldParams params = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const WorldParams& params() const;

  // ---- robots -----------------------------------------------------------------

  /// Build a NAO of `type` at the model file's position (torso centre at world
  /// (0, −1, 1.5), torso frame parallel to the world frame, i.e. facing +y), zero
  /// joint pose, zero velocities, all motors at 0 rad/s (nao-model.md §5.3).
  RobotId add_robot(nao::RobotType type);
  /// Destroy the robot's bodies, joints and geoms. False if it does not exist.
  bool remove_robot(RobotId id);
  bool has_robot(RobotId id) const;
  /// Every existing robot, in creation order.
  std::vector<RobotId> robots() const;
  /// Number of step() calls since add_robot(id) (precondition: has_robot(id)).
  /// The real server's first percept of a robot is the one made after its second
  /// step: send percepts only once this is >= kStepsBeforeFirstPercept.
  std::uint64_t steps_since_added(RobotId id) const;
  static constexpr std::uint64_t kStepsBeforeFirstPercept = 2;
  /// Type of an existing robot (precondition: has_robot(id)).
  nao::RobotType robot_type(RobotId id) const;
  /// The resolved model of an existing robot (precondition: has_robot(id)).
  const nao::RobotModel& robot_model(RobotId id) const;

  /// Team name, uniform number and side after a successful init. Only robots
  /// with an identity are seen by others (and themselves) in See (protocol §5.8);
  /// the side selects the team frame of mypos/myorien/ballpos. False if no robot.
  bool set_robot_identity(RobotId id, std::string team, int unum, TeamSide side);

  /// init / beam / trainer move (nao-model.md §5.3, protocol §6.2): put the torso
  /// centre at world (x, y, z) m, upright, heading `yaw_rad` (convention above);
  /// every other body keeps its pose relative to the torso (joint angles kept);
  /// every velocity (linear and angular, every body) set to zero; bodies woken
  /// if `wake` (see BodyWake). The accelerometer is not reset; `timing` selects
  /// how the teleport shows in ACC as in the real server: kBeforeAccelerometerSample
  /// for init and the trainer's move, kAfterAccelerometerSample for beam. False
  /// (and nothing done) if there is no such robot or a coordinate is not finite.
  bool place_robot(RobotId id, double x_m, double y_m, double z_m, double yaw_rad,
                   PlacementTiming timing = PlacementTiming::kBeforeAccelerometerSample,
                   BodyWake wake = BodyWake::kWake);
  /// Trainer `(agent ... (pos x y z))` and the referee's moves: SoccerBase::MoveAgent,
  /// in float: every body goes to (x, y, z) + (body − torso), the torso read from the
  /// scene graph (scene_position), so a second move of a robot before the next step
  /// adds the first one's displacement, as in the stock server (docs/referee.md §7.1);
  /// orientation and joint pose kept, velocities zeroed (the
  /// next ACC shows the spike, as kBeforeAccelerometerSample), bodies woken if
  /// `wake`. Vision sees it from the next step() on (the scene graph), the gyro at
  /// once. False (and nothing done) if no robot or a coordinate is not finite.
  bool translate_robot(RobotId id, double x_m, double y_m, double z_m,
                       BodyWake wake = BodyWake::kWake);
  /// A push (simserver-lite's trainer extension `rc3dPush`, scenario action `push`):
  /// an impulse of `impulse_world_ns` N·s on the torso centre, world frame. The
  /// torso's linear velocity changes at once by impulse / torso mass; the next
  /// step's joint constraints share the momentum with the rest of the body (as
  /// an impulse at the torso would). Bodies woken. False (and nothing done) if no
  /// robot or a component is not finite.
  bool push_robot(RobotId id, const Eigen::Vector3d& impulse_world_ns);

  /// Hinge effector (protocol §6.1): clamp abs(v) to the joint's max speed; write
  /// it to the motor (dParamVel) only if the current angle is strictly inside
  /// (min, max) of the joint; otherwise keep the previous velocity. A non-zero
  /// `v_radps` wakes the joint's child body (ODE body 1) if it is disabled,
  /// whether or not the value was written (SimSpark's HingeEffector). The value
  /// persists until the next successful call.
  JointCommandResult set_joint_velocity(RobotId id, nao::JointId joint, double v_radps);
  /// Current angle of a joint (ODE hinge angle), rad. 0 for a joint the type lacks.
  double joint_angle(RobotId id, nao::JointId joint) const;
  /// Target velocity currently held by a joint motor, rad/s.
  double joint_target_velocity(RobotId id, nao::JointId joint) const;

  /// Bounding box of all colliders of a robot (union of the ODE geoms' AABBs),
  /// e.g. for the referee's "touches the opponent half" rule. Precondition:
  /// has_robot(id).
  Aabb robot_bounds(RobotId id) const;

  /// The box spanned by the centres of a robot's colliders. The stock referee's
  /// BeforeKickOff rule (SoccerRuleAspect::ClearPlayers with
  /// SoccerBase::GetAgentBoundingRect) behaves as if it tested this, not the colliders'
  /// extents: a robot whose feet reach 5 mm over the centre line, or whose raised arms
  /// do not, is left where it is, one whose forward arms' centres are over it is moved
  /// (stock probes, simserver-lite/FIDELITY.md). Precondition: has_robot(id).
  Aabb robot_collider_centres(RobotId id) const;

  /// The referee's self-collision check (nao-model.md §6.4; not physics): every
  /// pair of the robot's box colliders (torso, upper/lower arms, thighs, shanks,
  /// feet, toes) except thigh–torso, shank–thigh, foot–shank and toe–foot of the
  /// same side, tested by stock_boxes_collide() with `tolerance_m`
  /// (SelfCollisionsTolerance, 0.04 m). The game layer freezes the effectors of both
  /// boxes (self_collision_joints()) while the game is not paused. Precondition:
  /// has_robot(id).
  std::vector<SelfCollision> self_collisions(RobotId id, double tolerance_m = 0.04) const;

  /// Position of one body in the scene graph: the pose the last step() (or init and
  /// beam, see place_robot) copied from ODE, which moves made since do not change,
  /// as SimSpark's world transforms (docs/referee.md §7.1). Precondition:
  /// has_robot(id) and the robot type has that body.
  Eigen::Vector3d scene_position(RobotId id, nao::BodyId body) const;

  /// Pose of one body of a robot (for the monitor's scene graph). Precondition:
  /// has_robot(id) and the robot type has that body.
  Pose body_pose(RobotId id, nao::BodyId body) const;

  // ---- ball -------------------------------------------------------------------

  /// Teleport the ball: centre at `p_world_m`, linear velocity `v_world_mps`,
  /// angular velocity zero, woken (trainer `(ball (pos ..) (vel ..))`), in float as
  /// SoccerBase::MoveBall. False (and nothing done) if a value is not finite.
  bool place_ball(const Eigen::Vector3d& p_world_m,
                  const Eigen::Vector3d& v_world_mps = Eigen::Vector3d::Zero(),
                  SceneGraph scene = SceneGraph::kUpdateNow);
  BallTruth ball() const;
  /// The ball centre in the scene graph: where the last step() (or a place_ball with
  /// SceneGraph::kUpdateNow) left it; a referee's move since is not in it yet.
  Eigen::Vector3d scene_ball_position() const;
  /// Every contact point between two robots in the last step(), in the order of the
  /// collision pass (pairs as ODE reports them, up to 4 points each). Robots removed
  /// since that step are left out.
  std::vector<RobotContact> robot_contacts() const;
  /// Robots of which at least one body had a contact with the ball in the last
  /// step() (recorded by the collision callback; the referee's "ball touched",
  /// protocol.md §9.2), each once, in the order the collision pass met them.
  /// Robots removed since that step are left out. Empty before the first step.
  std::vector<RobotId> ball_contacts() const;

  // ---- simulation -------------------------------------------------------------

  /// One physics cycle: pre-physics (drag forces of nao-model.md §5.5 on every
  /// body and the ball; accelerometer sample of every robot, protocol §5.5),
  /// collision detection (§6), exactly one dWorldStep(world, 0.02), then the
  /// contact joints are read (FRP) and emptied.
  void step();
  /// Simulated time: number of step() calls · 0.02 s.
  double time_s() const;
  /// Number of step() calls so far.
  std::uint64_t step_count() const;

  /// The perceptor values of one robot after the last step(), as the real
  /// server would write them at EndCycle: gyro (torso, rad/s, torso frame),
  /// accelerometer (torso, m/s², torso frame, sampled before the last step),
  /// every joint of the type (rad), FRP of the feet/toes that had contacts in the
  /// last step (point and force in the foot frame; absent otherwise), and — if
  /// `vision_cycle` — See: flags, goal posts, ball, the visible parts of every
  /// robot with an identity (the observer's own parts too), the 21 field lines
  /// clipped to the 120°×120° view as SimSpark does it (FIDELITY.md), objects closer than 0.1 m
  /// dropped, noise if WorldParams::vision_noise, optional mypos/myorien/ballpos. Fields of `out`
  /// that this world does not produce (time, game state, hear) are left as they
  /// are, so the game layer fills them before or after. Non-const: vision noise
  /// draws from the world's random generator. Precondition: has_robot(id).
  void perceive(RobotId id, bool vision_cycle, parser::Perception& out);

  /// Ground truth of one robot (precondition: has_robot(id)).
  GroundTruth ground_truth(RobotId id) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rc3d::sim
