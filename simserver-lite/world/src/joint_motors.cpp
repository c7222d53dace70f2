// The hinge effector (protocol.md §6.1) as SimSpark's HingeEffector applies it to a
// joint motor, and the joints' angles and target velocities.

#include "rc3d/sim/world.hpp"

#include "world_impl.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rc3d::sim {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace

JointCommandResult World::set_joint_velocity(RobotId id, nao::JointId joint, double v_radps) {
  Impl::Robot* r = impl_->find(id);
  if (r == nullptr || !r->model.has(joint)) return JointCommandResult::kNoSuchJoint;
  if (!std::isfinite(v_radps)) return JointCommandResult::kNotFinite;
  const nao::JointSpec& spec = r->model.joint(joint);
  dJointID j = r->joint(joint);
  // SimSpark's HingeEffector wakes body 1 on any non-zero command, limit or not,
  // and only if it is disabled (dBodyEnable also restarts ODE's idle count).
  dBodyID child = r->body(spec.child);
  if (v_radps != 0.0 && !dBodyIsEnabled(child)) dBodyEnable(child);
  // 0.7.3 limit rule (protocol.md §6.1): only strictly inside (min, max), in degrees,
  // as HingeEffector: the float angle (HingeJoint::GetAngle) against the float stops
  // converted back in double.
  const float angle_deg = static_cast<float>(dJointGetHingeAngle(j) * kRadToDeg);
  const double lo_deg = dJointGetHingeParam(j, dParamLoStop) * 180.0 / M_PI;
  const double hi_deg = dJointGetHingeParam(j, dParamHiStop) * 180.0 / M_PI;
  if (!(angle_deg < hi_deg && angle_deg > lo_deg)) return JointCommandResult::kIgnoredAtLimit;
  // The command and the clamp in float (HingeAction's velocity, setJointMaxSpeed1).
  const float commanded = static_cast<float>(v_radps);
  const float max_speed =
      static_cast<float>(r->rsg.max_speed_radps[static_cast<std::size_t>(nao::index(joint))]);
  const float v = std::clamp(commanded, -max_speed, max_speed);
  dJointSetHingeParam(j, dParamVel, v);
  return v == commanded ? JointCommandResult::kApplied : JointCommandResult::kClamped;
}

double World::joint_angle(RobotId id, nao::JointId joint) const {
  const Impl::Robot& r = impl_->get(id);
  if (!r.model.has(joint)) return 0.0;
  return dJointGetHingeAngle(r.joint(joint));
}

double World::joint_target_velocity(RobotId id, nao::JointId joint) const {
  const Impl::Robot& r = impl_->get(id);
  if (!r.model.has(joint)) return 0.0;
  return dJointGetHingeParam(r.joint(joint), dParamVel);
}

}  // namespace rc3d::sim
