#pragma once
// All walk parameters: one struct per stage, grouped in sections. Defaults are
// the paper's Table 1 where the paper gives a value. The parameter file format
// (rc3d_walk_params) uses the same section and key names.

#include "rc3d/walk/active_balance.hpp"
#include "rc3d/walk/foot_planner.hpp"
#include "rc3d/walk/joint_controller.hpp"
#include "rc3d/walk/param_spec.hpp"
#include "rc3d/walk/pose_solver.hpp"
#include "rc3d/walk/preview_controller.hpp"
#include "rc3d/walk/swing_foot.hpp"
#include "rc3d/walk/zmp_reference.hpp"

namespace rc3d::walk {

struct EngineParams {
  int robot_type = 0;         ///< nao_hetero type 0-4 (sets the model)
  double max_dt_s = 0.1;      ///< longer update intervals are clamped to this, s
  double init_blend_s = 0.6;  ///< after reset: blend from the measured joints to the stand, s
  /// Heading hold (beyond the paper): while walking, the measured trunk yaw
  /// (MeasuredState::trunk_yaw_rad) is kept on the integral of the commanded
  /// turn rate by adding heading_gain_per_s · error to the planner's turn rate.
  /// It cancels the yaw the feet slip on the ground (about 1 deg/s walking
  /// straight on ODE). 0 switches it off, 1/s.
  double heading_gain_per_s = 0.0;
  /// Cap of that added turn rate, rad/s.
  double heading_max_radps = 0.5;
  /// Legged odometry (beyond the paper): WalkDebug::odometry follows the torso
  /// through the measured joint angles from the sole in contact (FRP contacts,
  /// else the planned support) instead of replaying the plan, so it sees steps
  /// that land short. Needs MeasuredState::joints_valid.
  bool kinematic_odometry = false;

  static void fields(auto& p, auto&& visit) {
    visit(p.robot_type, ParamSpec{"robot_type", "1", 0, 4, "nao_hetero robot type"});
    visit(p.max_dt_s,
          ParamSpec{"max_dt_s", "s", 0.005, 1.0, "longer update intervals are clamped"});
    visit(p.init_blend_s,
          ParamSpec{"init_blend_s", "s", 0.0, 5.0, "after reset: measured pose to stand"});
    visit(p.heading_gain_per_s,
          ParamSpec{"heading_gain_per_s", "1/s", 0.0, 20.0, "heading hold on the measured yaw"});
    visit(p.heading_max_radps,
          ParamSpec{"heading_max_radps", "rad/s", 0.0, 3.0, "cap of the heading-hold turn rate"});
    visit(p.kinematic_odometry,
          ParamSpec{"kinematic_odometry", "", 0, 1, "odometry from the measured legs"});
  }
  bool operator==(const EngineParams&) const = default;
};

struct WalkParams {
  EngineParams engine;
  FootPlannerParams planner;
  ZmpParams zmp;
  PreviewParams preview;
  SwingParams swing;
  ActiveBalanceParams balance;
  PoseParams pose;
  JointControlParams joint_control;

  /// visit(section_name, section_params) for every section.
  static void sections(auto& p, auto&& visit) {
    visit("engine", p.engine);
    visit("planner", p.planner);
    visit("zmp", p.zmp);
    visit("preview", p.preview);
    visit("swing", p.swing);
    visit("balance", p.balance);
    visit("pose", p.pose);
    visit("joint_control", p.joint_control);
  }
  bool operator==(const WalkParams&) const = default;
};

/// Every range and cross-field check, including those that need the robot
/// model (foot spacing against the planner limits, ZMP offsets inside the sole,
/// the standing pose reachable). Empty when the parameters are usable.
ParamErrors validate(const WalkParams& params);

}  // namespace rc3d::walk
