#pragma once
// Planar poses and support polygons on the ground plane (frame G of rc3d/nao/frames.hpp).

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <numbers>

namespace rc3d::walk {

/// Wraps an angle to [-pi, pi), rad.
inline double wrap_angle(double a_rad) {
  a_rad = std::fmod(a_rad + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a_rad < 0) a_rad += 2.0 * std::numbers::pi;
  return a_rad - std::numbers::pi;
}

/// A pose on the ground plane of a z-up frame (G in the walk, the field F in
/// the agent): position (m) and heading of the forward axis (rad, CCW from x).
/// The project's one planar pose type.
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  Eigen::Vector2d position() const { return {x_m, y_m}; }
  /// A point given in this pose's frame, in the parent frame.
  Eigen::Vector2d apply(const Eigen::Vector2d& p_local) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {x_m + c * p_local.x() - s * p_local.y(), y_m + s * p_local.x() + c * p_local.y()};
  }
  /// this ⊕ other: `other` given in this pose's frame.
  Pose2 compose(const Pose2& other) const {
    const Eigen::Vector2d p = apply(other.position());
    return {p.x(), p.y(), wrap_angle(yaw_rad + other.yaw_rad)};
  }
  Pose2 inverse() const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {-c * x_m - s * y_m, s * x_m - c * y_m, wrap_angle(-yaw_rad)};
  }
  /// `other` expressed in this pose's frame (this⁻¹ ⊕ other).
  Pose2 relative(const Pose2& other) const { return inverse().compose(other); }
  bool is_finite() const {
    return std::isfinite(x_m) && std::isfinite(y_m) && std::isfinite(yaw_rad);
  }
};

/// Corners of a sole rectangle (length along its forward axis), CCW.
std::array<Eigen::Vector2d, 4> sole_corners(const Pose2& sole, double length_m, double width_m);

/// A convex polygon of up to 8 vertices, counter-clockwise.
struct ConvexPolygon {
  std::array<Eigen::Vector2d, 8> vertices{};
  int count = 0;

  /// Signed distance of `p` to the boundary: > 0 inside, < 0 outside, m.
  double signed_distance(const Eigen::Vector2d& p) const;
  bool contains(const Eigen::Vector2d& p, double tolerance_m = 1e-9) const {
    return signed_distance(p) >= -tolerance_m;
  }
};

/// Convex hull of one or two sole rectangles.
ConvexPolygon support_polygon(const Pose2& sole, double length_m, double width_m);
ConvexPolygon support_polygon(const Pose2& sole_a, const Pose2& sole_b, double length_m,
                              double width_m);

}  // namespace rc3d::walk
