#pragma once
// The numbers SimSpark's scene files hand to ODE when they build a NAO
// (rsg/agent/nao/nao_hetero.rsg, naoneckhead.rsg, naoarm.rsg, naoleg.rsg,
// naolegtoe.rsg of rcssserver3d 0.7.3), computed the way its RubySceneImporter
// computes them, so that simserver-lite's robot starts bit for bit where the
// stock server's does (FIDELITY.md, "Creation, bit for bit").
//
// The rule: every `(eval ...)` in an rsg file is a Ruby expression over the
// *text* of earlier values; its double result is cast to float and printed with
// C++'s default 6 significant digits (zeitgeist GCValue::GetString), and that
// text is what the next expression or the node's float setter reads. So type 3's
// thigh sits at z = 1.31713, not at 1.5 - 0.115 - 0.067868424, and every hinge
// turns at most 6.13955 rad/s (3.14159265 · 1.95428), not 351.77°/s.

#include "rc3d/nao/model.hpp"

#include <Eigen/Core>

#include <array>

namespace rc3d::sim {

/// One rsg `(eval ...)` result as the next step reads it: float, 6 significant digits.
double rsg_eval(double ruby_value);

/// What the scene files hand the physics for one robot, before any init or beam.
struct RsgRobot {
  /// Body centres in the world (the rsg's setLocalPos values; torso at (0, -1, 1.5)).
  std::array<Eigen::Vector3d, nao::kBodyCount> position_m{};
  std::array<double, nao::kBodyCount> mass_kg{};
  /// Box lengths, sphere radius (x) or capsule radius and length (x, y).
  std::array<Eigen::Vector3d, nao::kBodyCount> size_m{};
  /// Hinge anchors relative to the joint's first body (its child), as the rsg writes them.
  std::array<Eigen::Vector3d, nao::kJointCount> anchor_local_m{};
  /// setJointMaxSpeed1: HingeEffector clamps every command to it.
  std::array<double, nao::kJointCount> max_speed_radps{};
};

/// The rsg numbers of a robot of the model's type. Values are the decimal numbers
/// the rsg text holds (not yet rounded to float).
RsgRobot rsg_robot(const nao::RobotModel& model);

}  // namespace rc3d::sim
