#pragma once
// The motion layer between behaviour and wire: a walk command and the world
// state in, hinge velocities (rad/s) and debug signals out. Two implementations:
// the paper's WalkEngine (walk/, when built) and a stand-still joint PD.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "rc3d/agent/kick_request.hpp"
#include "rc3d/agent/world_model.hpp"
#include "rc3d/nao/joints.hpp"
#include "rc3d/nao/walk_command.hpp"
#include "rc3d/scenario/scenario.hpp"

namespace rc3d::agent {

struct MotionInput {
  nao::WalkCommand command;  ///< robot frame, SI
  const WorldState* world = nullptr;
  /// Tip over this way now (a scenario `fall` entry starting); only MotionSelector acts on it.
  std::optional<scenario::FallDirection> fall_request;
  /// Kick (MotionSelector only): given in one cycle, the request is kept; the walk
  /// stops, the kick plays, the walk starts again. A request while one is waiting
  /// replaces it; one while a kick plays (or the robot is down) is dropped.
  std::optional<KickRequest> kick;
};

/// Which motion drove the joints this cycle (MotionSelector; anything else walks).
enum class ActiveMotion {
  kWalk,        ///< the walk engine: the head joints are not needed by it
  kFall,        ///< tipping over on purpose
  kLying,       ///< down: relaxing into the lying pose, waiting to be still
  kGetUpFront,  ///< getting up from lying face down
  kGetUpBack,   ///< getting up from lying face up
  kRollOver,    ///< rolling from a side onto the back
  kKickStop,    ///< the walk stopping (zero command) before a requested kick
  kKick,        ///< the kick keyframes (kick_keyframes.hpp)
};
std::string_view to_string(ActiveMotion motion);
/// The walk engine drives the legs (walking, or stopping for a kick).
inline bool walk_drives(ActiveMotion m) {
  return m == ActiveMotion::kWalk || m == ActiveMotion::kKickStop;
}

/// Debug signals for the cycle log (NaN when the motion does not provide them).
/// Positions in the motion's own odometry frame (ground plane, x forward at start).
struct MotionDebug {
  Eigen::Vector2d com_m{NAN, NAN};
  Eigen::Vector2d zmp_ref_m{NAN, NAN};    ///< planned ZMP
  Eigen::Vector2d zmp_model_m{NAN, NAN};  ///< cart-table model ZMP
  Eigen::Vector2d left_foot_m{NAN, NAN};
  Eigen::Vector2d right_foot_m{NAN, NAN};
  int support = -1;  ///< 0 double, 1 left, 2 right, -1 unknown
};

struct MotionOutput {
  /// Hinge target velocities, rad/s, indexed by nao::index(JointId).
  std::array<double, nao::kJointCount> velocity_radps{};
  MotionDebug debug;
  /// Displacement of the robot since reset, from the motion's own odometry, in
  /// its start frame (x forward at start, y left), m and rad; nullopt if unknown.
  std::optional<Pose2> odometry;
  ActiveMotion active = ActiveMotion::kWalk;
};

class Motion {
 public:
  virtual ~Motion() = default;
  virtual MotionOutput update(const MotionInput& input, double dt_s) = 0;
  virtual void reset() = 0;
  virtual std::string name() const = 0;
  /// Writes the preview gains G_p (paper Fig. 5) as CSV `i,t_s,gain`; false if
  /// this motion has none or the file cannot be written.
  virtual bool write_preview_gains(const std::string& /*path*/) const { return false; }
};

/// `--walk-params` values that name a built-in set instead of a file.
/// The tuned set (the default): walk/config/simserver-lite.yaml, compiled in.
inline constexpr std::string_view kTunedWalkParams = "tuned";
inline constexpr std::string_view kTunedWalkParamsFile = "walk/config/simserver-lite.yaml";
/// The paper's Table 1 set: the walk engine's built-in defaults.
inline constexpr std::string_view kPaperWalkParams = "paper";

/// The text of walk/config/simserver-lite.yaml as it was when the agent was built.
std::string_view tuned_walk_params_yaml();

/// One per-motion parameter set compiled into the agent.
struct BuiltinWalkSet {
  int robot_type;            ///< 0-4
  std::string_view motion;   ///< forward, backward, side, turn or base
  std::string_view file;     ///< walk/config/type<N>/<motion>.yaml
  std::string_view yaml;     ///< its text when the agent was built
};
/// Every walk/config/type<N>/<motion>.yaml there was when the agent was built.
std::span<const BuiltinWalkSet> builtin_walk_sets();

/// The sprint sets, in rc3d::walk::Motion order; a folder given to make_motion()
/// holds one <motion>.yaml for each (and base.yaml, optionally).
inline constexpr std::array<std::string_view, 4> kWalkSetMotions = {"forward", "backward", "side",
                                                                    "turn"};

/// The paper's walk engine. `walk_params`:
///  - empty or kTunedWalkParams: the per-motion sets built in for `type` (type 0's
///    for a motion the type has none of its own), blended by the walk vector with
///    the type's base.yaml (else the tuned set) for the slow speeds; the tuned set
///    alone if none was built in;
///  - kPaperWalkParams: Table 1;
///  - a folder: its forward.yaml, backward.yaml, side.yaml and turn.yaml, blended,
///    and base.yaml for the slow speeds (the tuned set when it has none);
///  - else one walk parameter file (walk/params, YAML) over the Table 1 defaults.
/// Every robot_type is overridden by `type`. On a bad file or invalid parameters
/// returns nullptr and sets `error` (file, key, reason).
std::unique_ptr<Motion> make_motion(nao::RobotType type, const std::string& walk_params,
                                    std::string& error);

}  // namespace rc3d::agent
