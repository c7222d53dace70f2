#pragma once
// Private to rc3d_sim_referee: the stock referee's vector and box arithmetic (salt's
// Vector2f/Vector3f, AABB2/AABB3, BoundingSphere), in single precision and in salt's
// order of operations, so that every threshold decides as in the stock server.

#include <cmath>
#include <limits>

namespace rc3d::sim::referee::salt {

struct Vec2f {
  float x = 0, y = 0;
  float square_length() const { return x * x + y * y; }
  float length() const { return std::sqrt(square_length()); }
  /// salt's Normalize: multiply by float(1 / length) (NaN for the zero vector).
  Vec2f normalized() const {
    const float inv = 1.0f / length();
    return {x * inv, y * inv};
  }
  Vec2f operator+(Vec2f o) const { return {x + o.x, y + o.y}; }
  Vec2f operator-(Vec2f o) const { return {x - o.x, y - o.y}; }
  Vec2f operator*(float f) const { return {x * f, y * f}; }
};

struct Vec3f {
  float x = 0, y = 0, z = 0;
  float square_length() const { return x * x + y * y + z * z; }
  float length() const { return std::sqrt(square_length()); }
  Vec3f normalized() const {
    const float inv = 1.0f / length();
    return {x * inv, y * inv, z * inv};
  }
  Vec2f xy() const { return {x, y}; }
  Vec3f operator+(Vec3f o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3f operator-(Vec3f o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3f operator*(float f) const { return {x * f, y * f, z * f}; }
  Vec3f operator/(float f) const { return {x / f, y / f, z / f}; }
  float operator[](int i) const { return i == 0 ? x : i == 1 ? y : z; }
};

/// The 2-D distance sqrt(dx·dx + dy·dy) in float, as the referee writes it inline.
inline float distance_xy(Vec3f a, Vec3f b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y));
}

/// salt::AABB2: min/max sorted, Contains and Intersects inclusive.
struct Box2f {
  Vec2f min{std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
  Vec2f max{-std::numeric_limits<float>::max(), -std::numeric_limits<float>::max()};

  /// The box spanned by two corners in any order.
  static Box2f spanning(Vec2f a, Vec2f b) {
    Box2f box;
    box.encapsulate(a);
    box.encapsulate(b);
    return box;
  }
  void encapsulate(Vec2f v) {
    min.x = v.x < min.x ? v.x : min.x;
    min.y = v.y < min.y ? v.y : min.y;
    max.x = v.x > max.x ? v.x : max.x;
    max.y = v.y > max.y ? v.y : max.y;
  }
  bool contains(Vec2f v) const {
    return v.x >= min.x && v.x <= max.x && v.y >= min.y && v.y <= max.y;
  }
  bool intersects(const Box2f& b) const {
    return !(min.x > b.max.x || max.x < b.min.x || min.y > b.max.y || max.y < b.min.y);
  }
  void translate(Vec2f v) {
    min = min + v;
    max = max + v;
  }
};

/// salt::AABB3.
struct Box3f {
  Vec3f min{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
            std::numeric_limits<float>::max()};
  Vec3f max{-std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
            -std::numeric_limits<float>::max()};

  void encapsulate(Vec3f v) {
    min = {v.x < min.x ? v.x : min.x, v.y < min.y ? v.y : min.y, v.z < min.z ? v.z : min.z};
    max = {v.x > max.x ? v.x : max.x, v.y > max.y ? v.y : max.y, v.z > max.z ? v.z : max.z};
  }
  void translate(Vec3f v) {
    min = min + v;
    max = max + v;
  }
};

/// salt::BoundingSphere::Intersects(AABB3): the squared distance from the centre to
/// the box, summed axis by axis in float, against radius² (radius·radius in float).
inline bool sphere_intersects(Vec3f centre, float radius, const Box3f& b) {
  const float radius_sq = radius * radius;
  float distance = 0.0f;
  for (int t = 0; t < 3; ++t) {
    const float c = centre[t];
    const float lo = b.min[t];
    const float hi = b.max[t];
    if (c < lo) {
      distance += (c - lo) * (c - lo);
      if (distance > radius_sq) return false;
    } else if (c > hi) {
      distance += (c - hi) * (c - hi);
      if (distance > radius_sq) return false;
    }
  }
  return true;
}

}  // namespace rc3d::sim::referee::salt
