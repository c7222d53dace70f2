// Vision with the noise off, number for number as the stock server computes it:
// SimSpark's RestrictedVisionPerceptor (DynamicAxisPercept, CheckVisuable, SenseLine)
// with `(addNoise false)`, in its single-precision arithmetic. The scene graph holds
// every pose as salt's float Matrix (copied from ODE after each step); the perceptor
// subtracts, rotates (Matrix::InverseRotate), measures (Vector3f::Length) and takes
// angles (atan2f, then salt's gNormalizeRad / gRadToDeg / gNormalizeDeg in double) in
// the order below, and cuts lines at the view's border with salt's TLine2 /
// TLineSegment2 and the law of sines (acosf, sinf). A print to 2 decimals shows a
// last-bit difference whenever a value lies near a rounding midpoint, so the order of
// every operation is the perceptor's. Protocol: protocol.md §5.8.

#include "conversions.hpp"
#include "world_impl.hpp"

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/sim/rsg_numbers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace rc3d::sim {
namespace {

using detail::Robot;
using nao::BodyId;
using V = nao::VisionSpec;
using F3 = std::array<float, 3>;  ///< salt's Vector3f
using F2 = std::array<float, 2>;  ///< salt's Vector2f

constexpr double kPi = std::numbers::pi;  ///< salt's gPI (M_PI)
constexpr double kRadToDeg = 180.0 / kPi;
constexpr float kFocalLength_m = 0.1F;  ///< SenseLine's image plane in front of the camera

F3 minus(const F3& a, const F3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
F3 plus(const F3& a, const F3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
F3 times(const F3& a, float s) { return {a[0] * s, a[1] * s, a[2] * s}; }
/// Vector3f::Length: the squares summed left to right, sqrt in float.
float length(const F3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
float length(float x, float y) { return std::sqrt(x * x + y * y); }

F3 to_float(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

/// atan2f's result through gNormalizeRad<float> (the loop subtracts in double and
/// stores in float) and gRadToDeg<double>.
double degrees_of(float rad) {
  float a = rad;
  while (a > kPi) a = static_cast<float>(a - 2 * kPi);
  while (a < -kPi) a = static_cast<float>(a + 2 * kPi);
  return static_cast<double>(a) * kRadToDeg;
}
double normalize_deg(double a) {
  while (a > 180) a -= 360;
  while (a < -180) a += 360;
  return a;
}

/// ObjectData's mDist, mTheta, mPhi (float): distance, angle to the left of straight
/// ahead and elevation, degrees, of a camera-frame vector (x right, y ahead, z up).
struct FloatPolar {
  float distance_m;
  float theta_deg;
  float phi_deg;
};

FloatPolar polar_of(const F3& v) {
  return FloatPolar{
      .distance_m = length(v),
      .theta_deg = static_cast<float>(normalize_deg(degrees_of(std::atan2(v[1], v[0])) - 90)),
      .phi_deg = static_cast<float>(degrees_of(std::atan2(v[2], length(v[0], v[1])))),
  };
}

/// The view test of DynamicAxisPercept and CheckVisuable: half the view cones as
/// the perceptor's integers (60°), the float angles compared with them.
bool in_cone(const FloatPolar& p) {
  constexpr auto kHalfH = static_cast<float>(static_cast<int>(V::kHorizontalViewCone_deg) >> 1);
  constexpr auto kHalfV = static_cast<float>(static_cast<int>(V::kVerticalViewCone_deg) >> 1);
  return !(std::abs(p.theta_deg) > kHalfH) && !(std::abs(p.phi_deg) > kHalfV);
}
/// CheckVisuable: more than 0.1 m away (float distance against the double 0.1) and in
/// the cones.
bool visible(const FloatPolar& p) { return !(p.distance_m <= V::kMinDistance_m) && in_cone(p); }

parser::Polar to_polar(const FloatPolar& p) {
  // Exact in double; the writer's float(rad · 180/π) gives the same floats back.
  return parser::Polar{.distance_m = p.distance_m,
                       .theta_rad = static_cast<double>(p.theta_deg) / kRadToDeg,
                       .phi_rad = static_cast<double>(p.phi_deg) / kRadToDeg};
}

/// salt's TLine2 a·y + b·x + c = 0 through two points, and TLineSegment2's
/// Intersection with another segment (both IsBetween tests), in float.
struct Line2 {
  F2 p0, p1;
  float a, b, c;

  Line2(const F2& from, const F2& to) : p0(from), p1(to) {
    const float dx = to[0] - from[0];
    if (std::abs(dx) < std::numeric_limits<float>::epsilon()) {
      a = 0.0F;
      b = 1.0F;
    } else {
      a = 1.0F;
      b = -(to[1] - from[1]) / dx;
    }
    c = -a * to[1] - b * to[0];
  }
  float y_given_x(float x) const { return a == 0 ? 0.0F : -(b * x + c) / a; }
  bool between(const F2& p) const {
    return p[0] <= std::max(p0[0], p1[0]) && p[0] >= std::min(p0[0], p1[0]) &&
           p[1] <= std::max(p0[1], p1[1]) && p[1] >= std::min(p0[1], p1[1]);
  }
  std::optional<F2> intersection(const Line2& other) const {
    const float det = other.a * b - a * other.b;
    if (std::abs(det) < std::numeric_limits<float>::epsilon()) return std::nullopt;
    F2 p{};
    if (a == 0) {
      p[0] = -c / b;
      p[1] = other.y_given_x(p[0]);
    } else if (other.a == 0) {
      p[0] = -other.c / other.b;
      p[1] = y_given_x(p[0]);
    } else {
      p[0] = (a * other.c - other.a * c) / det;
      p[1] = y_given_x(p[0]);
    }
    if (!between(p) || !other.between(p)) return std::nullopt;
    return p;
  }
};

/// The view rectangle's borders on the image plane, as SenseLine builds them: top,
/// bottom, left, right.
std::array<Line2, 4> view_borders() {
  const double half_h_rad = V::kHorizontalViewCone_deg * 0.5 * (kPi / 180.0);
  const double half_v_rad = V::kVerticalViewCone_deg * 0.5 * (kPi / 180.0);
  const F2 ru{static_cast<float>(std::tan(half_h_rad) * kFocalLength_m),
              static_cast<float>(std::tan(half_v_rad) * kFocalLength_m)};
  const F2 rb{ru[0], -ru[1]};
  const F2 lu{-ru[0], ru[1]};
  const F2 lb{-ru[0], -ru[1]};
  return {Line2(lu, ru), Line2(lb, rb), Line2(lu, lb), Line2(ru, rb)};
}

/// One line end seen by SenseLine: its camera-frame point and polar numbers.
struct LineEnd {
  F3 p;
  FloatPolar pol;
  bool seen;
};

/// SenseLine's cut of a line with an end out of view: the segment is cut at the image
/// plane if it reaches behind it, projected, and crossed with the borders in order;
/// each crossing is carried back onto the 3D segment by the law of sines in the
/// triangle camera, end point, crossing. Two crossings replace both ends (in that
/// order), one the end out of view.
void cut_at_border(LineEnd& begin, LineEnd& end, const std::array<Line2, 4>& borders) {
  constexpr float f = kFocalLength_m;
  F3 bp3 = begin.p;
  F3 ep3 = end.p;
  if (bp3[1] < f && ep3[1] >= f) {
    const float t = (f - ep3[1]) / (bp3[1] - ep3[1]);
    bp3 = plus(ep3, times(minus(bp3, ep3), t));
  } else if (ep3[1] < f && bp3[1] >= f) {
    const float t = (f - bp3[1]) / (ep3[1] - bp3[1]);
    ep3 = plus(bp3, times(minus(ep3, bp3), t));
  }
  if (!(bp3[1] > 0 && ep3[1] > 0)) return;
  const F2 bp{bp3[0] * f / bp3[1], bp3[2] * f / bp3[1]};
  const F2 ep{ep3[0] * f / ep3[1], ep3[2] * f / ep3[1]};
  const Line2 projected(bp, ep);
  const float cb = length(bp3);
  const float ce = length(ep3);
  const float be = length(minus(bp3, ep3));
  const float ceb = std::acos((be * be + ce * ce - cb * cb) / (2 * be * ce));
  const F3 ef{ep[0], f, ep[1]};
  const float cef = length(ef);
  std::array<F3, 2> x{};
  int n = 0;
  for (std::size_t i = 0; i < borders.size() && n < 2; ++i) {
    const std::optional<F2> ip = projected.intersection(borders[i]);
    if (!ip) continue;
    const F3 xf{(*ip)[0], f, (*ip)[1]};
    const float cxf = length(xf);
    const float xfef = length(minus(xf, ef));
    const float xfcef = std::acos((cxf * cxf + cef * cef - xfef * xfef) / (2 * cxf * cef));
    const auto cxe = static_cast<float>(kPi - ceb - xfcef);
    const float ex = ce / std::sin(cxe) * std::sin(xfcef);
    x[static_cast<std::size_t>(n++)] = plus(ep3, times(minus(bp3, ep3), ex / be));
  }
  auto replace = [](LineEnd& e, const F3& p) { e = LineEnd{p, polar_of(p), true}; };
  if (n == 2) {
    replace(begin, x[0]);
    replace(end, x[1]);
  } else if (n == 1) {
    replace(begin.seen ? end : begin, x[0]);
  }
}

/// The observer's camera as the perceptor reads it from the scene graph.
class FloatCamera {
 public:
  explicit FloatCamera(const Robot& observer)
      : pos_(to_float(
            observer.scene_p_world[static_cast<std::size_t>(nao::index(BodyId::kHead))])) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        m_[static_cast<std::size_t>(4 * c + r)] =
            static_cast<float>(observer.scene_R_world_head(r, c));  // column-major, as salt
  }
  /// Matrix::InverseRotate of a world-frame difference.
  F3 inverse_rotate(const F3& v) const {
    return {v[0] * m_[0] + v[1] * m_[1] + v[2] * m_[2], v[0] * m_[4] + v[1] * m_[5] + v[2] * m_[6],
            v[0] * m_[8] + v[1] * m_[9] + v[2] * m_[10]};
  }
  /// DynamicAxisPercept for one object: too close by its world-frame distance, then
  /// out of the cones by the camera-frame angles.
  std::optional<parser::Polar> object(const Eigen::Vector3d& p_world) const {
    const F3 rel = minus(to_float(p_world), pos_);
    if (length(rel) <= V::kMinDistance_m) return std::nullopt;
    const FloatPolar pol = polar_of(inverse_rotate(rel));
    if (!in_cone(pol)) return std::nullopt;
    return to_polar(pol);
  }
  /// SetupLines, CheckVisuable and SenseLine for one field line.
  std::optional<parser::SeenLine> line(const F3& a_world, const F3& b_world,
                                       const std::array<Line2, 4>& borders) const {
    auto end_of = [&](const F3& p_world) {
      const F3 p = inverse_rotate(minus(p_world, pos_));
      const FloatPolar pol = polar_of(p);
      return LineEnd{p, pol, visible(pol)};
    };
    LineEnd begin = end_of(a_world);
    LineEnd end = end_of(b_world);
    if (!(begin.seen && end.seen)) cut_at_border(begin, end, borders);
    if (!(begin.seen && end.seen)) return std::nullopt;
    return parser::SeenLine{to_polar(begin.pol), to_polar(end.pol)};
  }

 private:
  F3 pos_;
  std::array<float, 16> m_{};
};

/// A field line's end as the scene holds it: the rsg's number (the centre circle's
/// vertices come from `(eval ...)`, 6 significant digits) read into a float. The
/// circle's 180° vertex is `(eval 0.0)` in the rsg where the cosine table leaves
/// 2.4e-16.
F3 scene_point(const Eigen::Vector3d& p_m) {
  auto rsg = [](double v) { return std::abs(v) < 1e-9 ? 0.0F : static_cast<float>(rsg_eval(v)); };
  return {rsg(p_m.x()), rsg(p_m.y()), rsg(p_m.z())};
}

}  // namespace

void World::Impl::see_exact(const Robot& r, parser::Vision& out) const {
  const FloatCamera camera(r);
  for (const nao::Landmark& lm : nao::kLandmarks)
    out.landmarks[detail::landmark_index(lm.name)] = camera.object(detail::to_eigen(lm.p_world_m));
  out.landmarks[static_cast<std::size_t>(parser::Landmark::kBall)] = camera.object(scene_ball_m);
  detail::see_players(robots, out, [&](const Eigen::Vector3d& p) { return camera.object(p); });
  const std::array<Line2, 4> borders = view_borders();
  for (const detail::Segment& seg : lines)
    if (const auto seen = camera.line(scene_point(seg.a), scene_point(seg.b), borders))
      out.lines.push_back(*seen);
}

}  // namespace rc3d::sim
