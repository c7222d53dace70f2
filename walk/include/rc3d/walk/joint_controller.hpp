#pragma once
// Joint targets -> hinge velocity commands (rad/s), the server's effector
// (protocol.md §6.1), aware of its action latency.
//
// Timing (protocol.md §2.2): the percept read in cycle k shows the joints after
// physics step k-1; physics step k still runs with the command sent in cycle
// k-1; the command computed now acts during step k+1. With L = latency_cycles
// (1 on rcssserver3d) the angle at the end of the step this command drives is
//   q(end) = q_measured + Σ_{i=1..L} v(k-i)·dt + v(k)·dt,
// so the controller aims each joint at the target for that instant — the
// engine's targets run L cycles ahead of the measurement — and
//   v(k) = (q_ref(k) - q_ref(k-1))/dt + gain·(q_ref(k-1) - q_predicted)/dt,
//   q_predicted = q_measured + Σ_{i=1..L} v(k-i)·dt,
// which is dead-beat at gain 1. Commands are clamped to each joint's max speed,
// and targets are kept `limit_margin_rad` inside the joint range: at or beyond a
// limit the server ignores new commands and keeps the old velocity (0.7.3 rule).

#include "rc3d/nao/kinematics.hpp"
#include "rc3d/nao/model.hpp"
#include "rc3d/walk/param_spec.hpp"

#include <array>

namespace rc3d::walk {

struct JointControlParams {
  double position_gain = 1.0;  ///< share of the predicted error removed per cycle (1 = dead-beat)
  double limit_margin_rad = 0.01;  ///< targets stay this far inside every joint range, rad
  double speed_fraction = 1.0;     ///< share of each joint's max speed used
  int latency_cycles = 1;          ///< cycles between a command and the step it drives

  static void fields(auto& p, auto&& visit) {
    visit(p.position_gain, ParamSpec{"position_gain", "1", 0.0, 1.0, "error share per cycle"});
    visit(p.limit_margin_rad,
          ParamSpec{"limit_margin_rad", "rad", 0.0, 0.1, "distance kept from joint limits"});
    visit(p.speed_fraction, ParamSpec{"speed_fraction", "1", 0.05, 1.0, "max speed share"});
    visit(p.latency_cycles, ParamSpec{"latency_cycles", "1", 0, 4, "server action latency"});
  }
  ParamErrors validate(std::string_view section = "joint_control") const;
  bool operator==(const JointControlParams&) const = default;
};

class JointController {
 public:
  static constexpr int kMaxLatency = 4;

  struct Input {
    nao::JointAngles target_rad{};    ///< where each joint must be L+1 steps after the measurement
    nao::JointAngles measured_rad{};  ///< the percept's angles
    bool measured_valid = false;      ///< false: trust the own prediction
  };
  struct Output {
    nao::JointAngles velocity_radps{};  ///< commands, clamped to the joint max speeds
    nao::JointAngles target_rad{};      ///< targets after the limit margin
    nao::JointAngles predicted_rad{};   ///< angle expected when this command starts acting
    int joint_count = 0;
    bool ok = true;
  };

  JointController(const JointControlParams& params, const nao::RobotModel& model);

  Output update(const Input& input, double dt_s);
  /// Forget the command history (the server starts every joint at velocity 0).
  void reset();
  /// New gains, margins and speed share; the command history carries over.
  void retune(const JointControlParams& params, const nao::RobotModel& model);

 private:
  void set_limits(const nao::RobotModel& model);

  JointControlParams params_;
  int joint_count_;
  std::array<double, nao::kJointCount> min_rad_{};
  std::array<double, nao::kJointCount> max_rad_{};
  std::array<double, nao::kJointCount> max_speed_radps_{};
  /// Commands of the last cycles, newest first, with their dt.
  std::array<nao::JointAngles, kMaxLatency> history_{};
  std::array<double, kMaxLatency> history_dt_{};
  nao::JointAngles last_target_{};
  bool has_last_target_ = false;
};

}  // namespace rc3d::walk
