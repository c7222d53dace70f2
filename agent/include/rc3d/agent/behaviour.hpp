#pragma once
// What the agent does, as an interface: AgentCycle keeps the plumbing (framing,
// parse, world model, localiser, camera, motions, head, writer, cycle log) and asks
// its Behaviour, once a cycle, for the walk command, a kick, a beam and a say.
// Two implementations: ScenarioBehaviour (a scenario's timeline, rc3d_agent) and
// the soccer player (rc3d_soccer).

#include <optional>
#include <span>
#include <string>

#include "rc3d/agent/camera.hpp"
#include "rc3d/agent/field_pose.hpp"
#include "rc3d/agent/kick_request.hpp"
#include "rc3d/agent/localizer.hpp"
#include "rc3d/agent/motion.hpp"
#include "rc3d/agent/world_model.hpp"
#include "rc3d/nao/walk_command.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/scenario/scenario.hpp"

namespace rc3d::agent {

/// One cycle's view of the world, as AgentCycle has it.
struct BehaviourInput {
  const WorldState* world = nullptr;  ///< never null
  double t_s = 0.0;  ///< time since play started (the scenario's PlayOn, or the init), s
  /// Own pose estimate, own team field frame (Options::pose_source); nullopt if none.
  std::optional<Pose2> pose;
  /// The localiser's state (covariance: how sure the pose is).
  const Localizer::Output* localizer = nullptr;
  bool fallen = false;  ///< the fall detector's state
  /// The motion that drove the joints last cycle (a kick or a get-up: not walking).
  ActiveMotion active_motion = ActiveMotion::kWalk;
  /// The last See of this cycle's percepts (nullptr when none) and the camera's
  /// pose in the level frame when it was taken.
  const parser::Vision* vision = nullptr;
  CameraPose camera;
  /// Every hear of this cycle's percepts, in arrival order.
  std::span<const parser::Hear> hear;
  /// The server takes a beam in this play mode (BeforeKickOff, after a goal).
  bool beam_allowed = false;
};

/// What the behaviour asks for this cycle.
struct BehaviourOutput {
  nao::WalkCommand walk;                ///< robot frame, SI
  std::optional<KickRequest> kick;      ///< kick now (MotionInput::kick)
  std::optional<scenario::FallDirection> fall_request;  ///< tip over this way now
  /// Beam there (own team field frame); AgentCycle sends it only when allowed.
  std::optional<Pose2> beam;
  std::optional<std::string> say;  ///< a `say` message (parser::validate_say_message)
  bool finished = false;           ///< end the run now
  bool completed = false;          ///< it ended because it was done (the summary's flag)
};

class Behaviour {
 public:
  virtual ~Behaviour() = default;
  /// A match runs from the init in every play mode until the server closes the
  /// connection; otherwise (a scenario) the run beams once in BeforeKickOff, waits
  /// for its team's kick-off and ends when update() says finished.
  virtual bool plays_match() const = 0;
  /// Where the robot starts: the first beam, and the odometry's origin.
  virtual Pose2 start_pose() const = 0;
  virtual BehaviourOutput update(const BehaviourInput& input, double dt_s) = 0;
  virtual void reset() = 0;
  /// One progress line's worth of state (what it is doing), for the log on stderr.
  virtual std::string progress() const { return {}; }
};

}  // namespace rc3d::agent
