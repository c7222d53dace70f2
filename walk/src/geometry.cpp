#include "rc3d/walk/geometry.hpp"

#include <algorithm>
#include <limits>

namespace rc3d::walk {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Andrew's monotone chain on at most 8 points.
ConvexPolygon hull(std::array<Eigen::Vector2d, 8> pts, int n) {
  std::sort(pts.begin(), pts.begin() + n, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::array<Eigen::Vector2d, 16> h{};
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  ConvexPolygon poly;
  poly.count = std::min(k - 1, 8);
  for (int i = 0; i < poly.count; ++i) poly.vertices[i] = h[i];
  return poly;
}

}  // namespace

std::array<Eigen::Vector2d, 4> sole_corners(const Pose2& sole, double length_m, double width_m) {
  const double l = length_m / 2, w = width_m / 2;
  return {sole.apply({-l, -w}), sole.apply({l, -w}), sole.apply({l, w}), sole.apply({-l, w})};
}

double ConvexPolygon::signed_distance(const Eigen::Vector2d& p) const {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d& b = vertices[(i + 1) % count];
    const Eigen::Vector2d e = b - a;
    const double len = e.norm();
    if (len <= 0) continue;
    // Distance to the edge's line, positive on the inner (left) side.
    d = std::min(d, (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x())) / len);
  }
  return d;
}

ConvexPolygon support_polygon(const Pose2& sole, double length_m, double width_m) {
  const auto c = sole_corners(sole, length_m, width_m);
  ConvexPolygon poly;
  poly.count = 4;
  for (int i = 0; i < 4; ++i) poly.vertices[i] = c[i];
  return poly;
}

ConvexPolygon support_polygon(const Pose2& a, const Pose2& b, double length_m, double width_m) {
  std::array<Eigen::Vector2d, 8> pts{};
  const auto ca = sole_corners(a, length_m, width_m);
  const auto cb = sole_corners(b, length_m, width_m);
  for (int i = 0; i < 4; ++i) {
    pts[i] = ca[i];
    pts[4 + i] = cb[i];
  }
  return hull(pts, 8);
}

}  // namespace rc3d::walk
