#pragma once
// Whole-body joint targets from the walk's CoM and foot targets: places the
// torso so that the whole-body centre of mass (rc3d_nao FK, arms included) is
// at the cart-table CoM, applies the active-balance rotation about the CoM
// frame, and solves both legs with the analytic IK. Arms and head hold a pose.
//
// Hip yaw-pitch: the simulator's two lj1 hinges are independent motors, so each
// leg is solved with its own lj1 angle. The real NAO's coupling (both equal)
// would leave the feet one degree of freedom short: with it, a turning step
// cannot keep both soles flat and at their yaw at once. Independent angles give
// the exact foot poses; the torso yaw is kept at the mean of the feet yaws, so
// each lj1 only ever turns its own foot outward, which its range [-90°, 1°] allows.

#include <Eigen/Geometry>

#include "rc3d/nao/kinematics.hpp"
#include "rc3d/nao/model.hpp"
#include "rc3d/walk/param_spec.hpp"

#include <array>

namespace rc3d::walk {

struct PoseParams {
  double torso_drop_m = 0.055;          ///< torso centre below its straight-leg standing height, m
  double torso_pitch_rad = 0.0;         ///< intended lean forward of the torso, rad
  double shoulder_pitch_rad = -1.5708;  ///< both arms; -90° = hanging down, rad
  double shoulder_out_rad = 0.15;       ///< shoulder roll away from the torso, rad
  double elbow_yaw_rad = 0.0;           ///< right elbow yaw; the left one is mirrored, rad
  double elbow_flex_rad = 0.3;          ///< elbow roll bending the arm, rad
  double head_pitch_rad = 0.0;          ///< rad
  int com_iterations = 2;               ///< torso-placement iterations per cycle (warm-started)

  static void fields(auto& p, auto&& visit) {
    visit(p.torso_drop_m, ParamSpec{"torso_drop_m", "m", 0.0, 0.12, "crouch below standing"});
    visit(p.torso_pitch_rad, ParamSpec{"torso_pitch_rad", "rad", -0.3, 0.4, "torso lean"});
    visit(p.shoulder_pitch_rad,
          ParamSpec{"shoulder_pitch_rad", "rad", -2.0, 2.0, "arm pitch (-pi/2 down)"});
    visit(p.shoulder_out_rad, ParamSpec{"shoulder_out_rad", "rad", 0.0, 1.6, "arm outward"});
    visit(p.elbow_yaw_rad, ParamSpec{"elbow_yaw_rad", "rad", -2.0, 2.0, "arm twist"});
    visit(p.elbow_flex_rad, ParamSpec{"elbow_flex_rad", "rad", 0.0, 1.55, "elbow bend"});
    visit(p.head_pitch_rad, ParamSpec{"head_pitch_rad", "rad", -0.78, 0.78, "head pitch"});
    visit(p.com_iterations, ParamSpec{"com_iterations", "1", 1, 10, "CoM placement passes"});
  }
  ParamErrors validate(std::string_view section = "pose") const;
  bool operator==(const PoseParams&) const = default;
};

class PoseSolver {
 public:
  struct Input {
    Eigen::Vector2d com_m = Eigen::Vector2d::Zero();  ///< wanted CoM, G (horizontal), m
    /// Sole poses T_G_S in walk axes (x forward), per nao::side_index().
    std::array<Eigen::Isometry3d, 2> T_ground_sole{Eigen::Isometry3d::Identity(),
                                                   Eigen::Isometry3d::Identity()};
    double torso_yaw_rad = 0.0;     ///< heading of the torso, G
    double balance_roll_rad = 0.0;  ///< ActiveBalance output
    double balance_pitch_rad = 0.0;
  };
  struct Output {
    nao::JointAngles q_rad{};                                         ///< every joint's target, rad
    std::array<nao::LegIkResult, 2> ik{};                             ///< per side_index()
    Eigen::Isometry3d T_ground_body = Eigen::Isometry3d::Identity();  ///< torso, walk axes
    Eigen::Vector3d com_m = Eigen::Vector3d::Zero();                  ///< CoM of q_rad, G, m
    bool ok = true;
  };

  PoseSolver(const PoseParams& params, const nao::RobotModel& model);

  Output update(const Input& input, double dt_s);
  /// Warm start from the standing pose.
  void reset();
  /// New posture (crouch, lean, arms) while walking; the warm start carries over.
  /// The torso height and lean move to the new values at kPostureRate_mps and
  /// kLeanRate_radps (a jump of 1 cm in the crouch just before a step made the
  /// robot pitch over three steps later); the arms and head at once.
  void retune(const PoseParams& params);
  static constexpr double kPostureRate_mps = 0.05;
  static constexpr double kLeanRate_radps = 0.25;

  /// Torso centre height above the ground while walking, m (during a retune, on
  /// its way to the new one).
  double torso_height_m() const { return torso_height_m_; }
  /// Torso lean forward in use, rad (during a retune, on its way to the new one).
  double torso_pitch_rad() const { return torso_pitch_rad_; }
  const nao::LegGeometry& leg_geometry() const { return legs_; }

 private:
  Output solve(const Input& input, int iterations);
  void set_fixed_joints();

  PoseParams params_;
  nao::RobotModel model_;
  nao::LegGeometry legs_;
  double torso_height_m_;
  double torso_pitch_rad_;
  nao::JointAngles fixed_q_{};  ///< arms, head, toes
  /// CoM minus torso centre, G axes, from the last solution (warm start).
  Eigen::Vector3d com_offset_m_ = Eigen::Vector3d::Zero();
};

}  // namespace rc3d::walk
