#pragma once
// The soccer code's plane geometry: points on the own team field frame F
// (rc3d/nao/frames.hpp: x towards the opponent goal, y left, origin at the centre
// spot), the robot's pose on it, and the field's landmarks of play.

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "rc3d/agent/field_pose.hpp"
#include "rc3d/nao/world.hpp"

namespace rc3d::soccer {

using agent::Pose2;
using Vec2 = Eigen::Vector2d;

inline double wrap_angle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

/// A point of the robot frame (x forward, y left; the level frame's ground plane)
/// on the field, for a robot at `pose`.
inline Vec2 to_field(const Pose2& pose, const Vec2& p_robot) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  return {pose.x_m + c * p_robot.x() - s * p_robot.y(), pose.y_m + s * p_robot.x() + c * p_robot.y()};
}

/// A field point in the frame of a robot at `pose`.
inline Vec2 to_robot(const Pose2& pose, const Vec2& p_field) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const double dx = p_field.x() - pose.x_m, dy = p_field.y() - pose.y_m;
  return {c * dx + s * dy, -s * dx + c * dy};
}

inline Vec2 position(const Pose2& pose) { return {pose.x_m, pose.y_m}; }

/// Bearing of `to` from `from`, rad.
inline double bearing(const Vec2& from, const Vec2& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

using Field = nao::Field;
/// Centre of the goal lines, own team frame.
inline const Vec2 kOwnGoal_m{-Field::kHalfLength_m, 0.0};
inline const Vec2 kTheirGoal_m{Field::kHalfLength_m, 0.0};

/// Inside the own penalty area (goal line to kPenaltyDepth_m, +-kPenaltyHalfWidth_m).
inline bool in_own_penalty_area(const Vec2& p, double margin_m = 0.0) {
  return p.x() < -Field::kHalfLength_m + Field::kPenaltyDepth_m + margin_m &&
         std::abs(p.y()) < Field::kPenaltyHalfWidth_m + margin_m;
}

}  // namespace rc3d::soccer
