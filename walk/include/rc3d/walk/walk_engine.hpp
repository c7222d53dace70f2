#pragma once
// The omnidirectional walk engine of Shafii et al. as one call per agent cycle:
//   foot planner -> ZMP reference -> preview controller -> swing foot ->
//   active balance -> leg IK -> joint controller -> hinge velocities.
// Eigen only; no socket, no simulator. Frames: rc3d/nao/frames.hpp (debug
// signals are in the ground frame G).

#include <Eigen/Geometry>

#include "rc3d/nao/kinematics.hpp"
#include "rc3d/nao/model.hpp"
#include "rc3d/walk/walk_params.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <variant>

namespace rc3d::walk {

/// What the agent measured this cycle.
struct MeasuredState {
  nao::JointAngles joint_angle_rad{};  ///< HJ angles, rad, indexed by nao::index(JointId)
  bool joints_valid = false;           ///< false until the agent has seen every joint
  double trunk_roll_rad = 0.0;         ///< lean to the right (rc3d/nao/frames.hpp TrunkTilt), rad
  double trunk_pitch_rad = 0.0;        ///< lean forward, rad
  bool trunk_valid = false;            ///< orientation filter initialised
  /// Trunk heading, rad, CCW, in any frame fixed to the field (only its changes
  /// are used), e.g. the agent's gyro-integrated OrientationFilter yaw. Drives
  /// the heading hold (EngineParams::heading_gain_per_s) and the odometry heading.
  double trunk_yaw_rad = 0.0;
  bool yaw_valid = false;  ///< trunk_yaw_rad is usable
  /// Foot contacts from FRP, when known. Not used by the controller yet.
  std::optional<bool> left_foot_contact;
  std::optional<bool> right_foot_contact;
};

enum class WalkPhase : std::uint8_t {
  kInitialising,  ///< blending from the measured pose to the stand after reset
  kStanding,      ///< double support, CoM over the feet's midpoint
  kWalking,
  kStopping,  ///< last double support, ZMP returning to the midpoint
};

enum class Support : std::uint8_t { kDouble, kLeft, kRight };

/// Signals of the cycle for logs and figures; G frame, SI.
struct WalkDebug {
  std::int64_t tick = 0;  ///< preview ticks since reset
  double time_s = 0.0;    ///< trajectory time since reset, s (leads the measurement by the latency)
  WalkCommand walk_vector;                                ///< rate-limited walk vector in use
  Eigen::Vector2d zmp_ref_m = Eigen::Vector2d::Zero();    ///< P^d
  Eigen::Vector2d zmp_model_m = Eigen::Vector2d::Zero();  ///< cart-table ZMP
  Eigen::Vector2d com_m = Eigen::Vector2d::Zero();        ///< cart-table CoM
  Eigen::Vector2d com_vel_mps = Eigen::Vector2d::Zero();
  Eigen::Vector3d com_pose_m = Eigen::Vector3d::Zero();  ///< CoM of the commanded pose (FK)
  /// Planned soles T_G_S (walk axes, before active balance), per nao::side_index().
  std::array<Eigen::Isometry3d, 2> T_ground_sole{Eigen::Isometry3d::Identity(),
                                                 Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d T_ground_body = Eigen::Isometry3d::Identity();  ///< torso, walk axes
  /// Torso position and heading on the ground, G: the planned torso motion of
  /// each cycle (in the torso's own frame) composed onto the measured heading
  /// when MeasuredState::yaw_valid, the planned torso pose otherwise.
  Pose2 odometry;
  double heading_error_rad = 0.0;         ///< commanded-turn integral minus measured yaw, rad
  double heading_correction_radps = 0.0;  ///< turn rate added by the heading hold, rad/s
  ActiveBalance::Output balance;
  std::array<nao::LegIkResult, 2> ik{};
  FootstepPlan plan;  ///< current and future footsteps
};

class WalkEngine {
 public:
  struct Input {
    WalkCommand command;  ///< body frame B: forward, left, CCW
    MeasuredState measured;
  };
  struct Output {
    /// Hinge velocity commands, rad/s, indexed by nao::index(JointId); the first
    /// joint_count entries exist for the robot type.
    nao::JointAngles velocity_radps{};
    /// The joint targets those commands aim at (L cycles ahead), rad.
    nao::JointAngles target_rad{};
    int joint_count = 0;
    WalkPhase phase = WalkPhase::kInitialising;
    Support support = Support::kDouble;
    bool dt_rejected = false;       ///< zero/negative/non-finite dt: zero velocities sent
    bool dt_clamped = false;        ///< dt above engine.max_dt_s: processed as max_dt_s
    bool command_rejected = false;  ///< non-finite command: treated as stand
    bool ik_limited = false;        ///< a leg target was out of reach or at a joint limit
    WalkDebug debug;
  };

  /// The engine, or why the parameters are unusable.
  static std::variant<WalkEngine, ParamErrors> create(const WalkParams& params);

  /// One agent cycle (dt_s ≈ 0.02 s on SimSpark).
  Output update(const Input& input, double dt_s);
  Output update(const WalkCommand& command, const MeasuredState& measured, double dt_s) {
    return update(Input{command, measured}, dt_s);
  }
  /// Standing in double support at the origin of a fresh G; the next update
  /// blends from the measured joints to the stand.
  void reset();

  /// Replaces the parameters and resets (call while standing). The preview
  /// gains are recomputed only if the preview parameters changed.
  ParamErrors set_params(const WalkParams& params);
  /// Replaces the parameters without a reset, standing or walking (e.g. a blend
  /// between per-motion sets): every stage keeps its state; steps starting
  /// within planner.commit_lead_s keep their plan, later ones are re-planned.
  /// The robot type, preview.dt_s and preview.horizon_s cannot change this way.
  /// Continuity is the caller's: small changes per cycle move the torso smoothly.
  ParamErrors retune(const WalkParams& params);

  const WalkParams& params() const { return params_; }
  const PreviewGains& gains() const { return preview_.gains(); }
  const nao::RobotModel& model() const { return model_; }
  const FootPlanner& planner() const { return planner_; }
  const ZmpReference& zmp_reference() const { return zmp_; }
  double tick_s() const { return params_.preview.dt_s; }

 private:
  /// Both soles and the torso heading at the current preview tick, G.
  struct FeetAtTick {
    std::array<Eigen::Isometry3d, 2> T_ground_sole{Eigen::Isometry3d::Identity(),
                                                   Eigen::Isometry3d::Identity()};
    double torso_yaw_rad = 0.0;  ///< halfway between the two soles' headings
    WalkPhase phase = WalkPhase::kStanding;
    Support support = Support::kDouble;
  };
  /// The heading hold's output: the walk vector for the planner and why.
  struct HeadingHold {
    WalkCommand planner_command;    ///< the command with the correction added
    double error_rad = 0.0;         ///< commanded-turn integral minus measured yaw
    double correction_radps = 0.0;  ///< turn rate added to the command
  };

  WalkEngine(const WalkParams& params, PreviewGains gains);
  /// The last output with every velocity zero (a bad dt holds the joints).
  Output rejected_dt() const;
  /// Adds the heading hold's turn rate (EngineParams::heading_gain_per_s).
  HeadingHold hold_heading(const WalkCommand& command, const MeasuredState& m, double dt_s);
  /// ZMP reference and preview controller over the preview ticks that dt_s covers.
  const PreviewController::Output& run_preview(const FootstepPlan& plan, double dt_s);
  /// Feet at the current tick: support fixed, the other one on its Bézier.
  FeetAtTick feet_at_tick(const FootstepPlan& plan, bool initialising, double dt_s);
  /// Both soles where they stand when no step is under way at `tick`.
  static FeetAtTick standing_feet(const FootstepPlan& plan, std::int64_t tick, bool initialising);
  /// Whole-body pose and leg IK for the cart's CoM, the feet and the balance.
  PoseSolver::Output solve_pose(const PreviewController::Output& cart, const FeetAtTick& feet,
                                const ActiveBalance::Output& balance, double dt_s);
  /// The start-up blend from the measured joints to the stand, applied to `target`.
  void blend_from_measured(nao::JointAngles& target, double dt_s);
  /// odometry_ from the planned torso motion, the measured heading and (when
  /// EngineParams::kinematic_odometry) the measured legs.
  void track_odometry(const MeasuredState& m, const Eigen::Isometry3d& T_ground_body,
                      double torso_yaw_rad, Support support, bool initialising);
  /// Torso pose from the measured legs and the sole on the ground, G.
  Pose2 legged_odometry(const MeasuredState& m, Support planned_support,
                        const Pose2& heading_source);

  WalkParams params_;
  nao::RobotModel model_;
  FootPlanner planner_;
  ZmpReference zmp_;
  PreviewController preview_;
  SwingFoot swing_;
  ActiveBalance balance_;
  PoseSolver pose_;
  JointController joints_;

  std::int64_t tick_ = 0;
  double tick_remainder_s_ = 0.0;
  bool started_ = false;
  double blend_elapsed_s_ = 0.0;
  nao::JointAngles blend_from_{};
  // Heading hold and odometry.
  bool have_yaw_ = false;
  double yaw_offset_rad_ = 0.0;  ///< measured yaw minus G heading at the first valid sample
  double yaw_ref_rad_ = 0.0;     ///< integral of the commanded (rate-limited) turn, G
  nao::LegGeometry legs_;
  // Legged odometry: the sole the torso is measured from, and where it is.
  bool have_anchor_ = false;
  nao::Side anchor_side_ = nao::Side::kLeft;
  Pose2 anchor_sole_;
  bool have_plan_pose_ = false;
  Pose2 last_plan_pose_;
  Pose2 odometry_;
  Output last_;
};

}  // namespace rc3d::walk
