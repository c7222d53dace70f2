// Vision (protocol.md §5.8): SimSpark's RestrictedVisionPerceptor over the scene graph
// (each body's pose after the last step): flags, goal posts, ball, the visible parts of
// every robot with an identity, the field lines clipped to the view, the noise of
// §5.8.5 and the optional ground truth. With the noise off, vision_exact.cpp computes
// it as the stock perceptor does, in float, number for number.

#include "conversions.hpp"
#include "world_impl.hpp"

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/perception.hpp"

#include <Eigen/Core>

#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <string_view>
#include <utility>

namespace rc3d::sim {
namespace {

using detail::Robot;
using detail::Segment;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using nao::BodyId;
using V = nao::VisionSpec;

constexpr double kPi = std::numbers::pi;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kDegToRad = kPi / 180.0;

/// Vision-visible parts in the order the server lists them (parser::BodyPart order).
constexpr std::array<BodyId, parser::kBodyPartCount> kVisibleParts{
    BodyId::kHead, BodyId::kRLowerArm, BodyId::kLLowerArm, BodyId::kRFoot, BodyId::kLFoot};

/// Distance of SimSpark's image plane in front of the camera (RestrictedVisionPerceptor).
constexpr double kFocalLength_m = 0.1;

/// The borders of the view rectangle on the image plane (camera x right, z up), each
/// from its first to its second corner, in the order SenseLine tries them.
using ViewBorders = std::array<std::array<Eigen::Vector2d, 2>, 4>;

/// Where the camera-frame segment [a, b] crosses the borders of the view
/// rectangle (SimSpark's SenseLine): the segment is cut at the image plane
/// y = kFocalLength_m if it reaches behind it, projected onto that plane and
/// intersected with each border in the given order; every crossing is mapped
/// back onto the 3D segment. Returns the number of crossings (at most 2) written
/// to `out`; 0 if the segment lies behind the camera.
int view_crossings(Vector3d a, Vector3d b, const ViewBorders& borders,
                   std::array<Vector3d, 2>& out) {
  const double f = kFocalLength_m;
  if (a.y() < f && b.y() >= f)
    a = b + (a - b) * ((f - b.y()) / (a.y() - b.y()));
  else if (b.y() < f && a.y() >= f)
    b = a + (b - a) * ((f - a.y()) / (b.y() - a.y()));
  if (!(a.y() > 0 && b.y() > 0)) return 0;
  const Eigen::Vector2d pa(a.x() * f / a.y(), a.z() * f / a.y());
  const Eigen::Vector2d pb(b.x() * f / b.y(), b.z() * f / b.y());
  const Eigen::Vector2d r = pb - pa;
  int n = 0;
  for (const auto& border : borders) {
    if (n == 2) break;
    const Eigen::Vector2d q = border[0];
    const Eigen::Vector2d v = border[1] - border[0];
    const double den = r.x() * v.y() - r.y() * v.x();
    if (std::abs(den) < 1e-15) continue;  // parallel
    const Eigen::Vector2d qp = q - pa;
    const double s = (qp.x() * v.y() - qp.y() * v.x()) / den;  // along the projected segment
    const double u = (qp.x() * r.y() - qp.y() * r.x()) / den;  // along the border
    if (s < 0 || s > 1 || u < 0 || u > 1) continue;
    const Eigen::Vector2d ip = pa + s * r;
    // The point P = a + t (b − a) of the 3D segment that projects onto ip:
    // P.x·f = ip.x·P.y (or the z equation, whichever is better conditioned).
    const Vector3d d = b - a;
    const double den_x = f * d.x() - ip.x() * d.y();
    const double den_z = f * d.z() - ip.y() * d.y();
    const double t = std::abs(den_x) > std::abs(den_z) ? (ip.x() * a.y() - f * a.x()) / den_x
                                                       : (ip.y() * a.y() - f * a.z()) / den_z;
    out[static_cast<std::size_t>(n++)] = a + t * d;
  }
  return n;
}

/// The observer's camera in the scene graph for one vision cycle with the noise on:
/// where a world point appears (camera frame, polar), whether it is in view, and the
/// cycle's noise draws, one generator and one gaussian for the whole cycle in the
/// order landmarks, ball, players, lines.
class Camera {
 public:
  explicit Camera(Robot& observer)
      : cam_(observer.scene_p_world[static_cast<std::size_t>(nao::index(BodyId::kHead))]),
        R_head_world_(observer.scene_R_world_head.transpose()),
        calibration_m_(observer.calibration_m),
        rng_(observer.rng) {}

  /// Camera-frame position of a world point. The calibration error is a constant
  /// world-frame offset of the camera position (SimSpark subtracts it from the
  /// camera position before rotating into the head frame).
  Vector3d rel(const Vector3d& p_world) const {
    return R_head_world_ * (p_world - cam_ + calibration_m_);
  }
  static parser::Polar polar_of(const Vector3d& p) {
    parser::Polar pol;
    pol.distance_m = p.norm();
    pol.theta_rad = std::atan2(-p.x(), p.y());
    pol.phi_rad = std::atan2(p.z(), std::hypot(p.x(), p.y()));
    return pol;
  }
  /// More than 0.1 m away and inside the 120°×120° view.
  static bool in_view(const parser::Polar& pol) {
    return pol.distance_m > V::kMinDistance_m &&
           std::abs(pol.theta_rad * kRadToDeg) <= V::kHorizontalViewCone_deg / 2 &&
           std::abs(pol.phi_rad * kRadToDeg) <= V::kVerticalViewCone_deg / 2;
  }
  void add_noise(parser::Polar& pol) {
    pol.distance_m += gauss_(rng_) * V::kDistanceSigma * pol.distance_m / 100.0;
    pol.theta_rad += gauss_(rng_) * V::kThetaSigma_deg * kDegToRad;
    pol.phi_rad += gauss_(rng_) * V::kPhiSigma_deg * kDegToRad;
  }
  /// An object: visible iff in view, tested before the gaussian noise (protocol.md
  /// §5.8, §5.8.5). As in SimSpark the reported distance is the one without the
  /// calibration offset; only the angles (and the visibility test) see the offset.
  std::optional<parser::Polar> object(const Vector3d& p_world) {
    parser::Polar pol = polar_of(rel(p_world));
    if (!in_view(pol)) return std::nullopt;
    pol.distance_m = (p_world - cam_).norm();
    add_noise(pol);
    return pol;
  }

 private:
  Vector3d cam_;
  Matrix3d R_head_world_;
  Vector3d calibration_m_;
  std::mt19937_64& rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

/// The view rectangle's borders on the image plane: top, bottom, left, right.
ViewBorders view_borders() {
  const double w = std::tan(V::kHorizontalViewCone_deg / 2 * kDegToRad) * kFocalLength_m;
  const double h = std::tan(V::kVerticalViewCone_deg / 2 * kDegToRad) * kFocalLength_m;
  return {{
      {Eigen::Vector2d(-w, h), Eigen::Vector2d(w, h)},    // top
      {Eigen::Vector2d(-w, -h), Eigen::Vector2d(w, -h)},  // bottom
      {Eigen::Vector2d(-w, h), Eigen::Vector2d(-w, -h)},  // left (robot's left: x < 0)
      {Eigen::Vector2d(w, h), Eigen::Vector2d(w, -h)},    // right
  }};
}

/// One line as SimSpark's RestrictedVisionPerceptor::SenseLine: a segment whose two
/// end points are in view is reported as is. Otherwise it is cut at the plane
/// 0.1 m in front of the camera, projected onto that image plane and intersected
/// with the borders of the view rectangle in the order top, bottom, left, right;
/// two crossings become the new end points in that order, one crossing replaces
/// the end point that is out of view, none drops the segment.
std::optional<parser::SeenLine> see_line(Camera& camera, const Segment& seg,
                                         const ViewBorders& borders) {
  Vector3d a = camera.rel(seg.a);
  Vector3d b = camera.rel(seg.b);
  bool see_a = Camera::in_view(Camera::polar_of(a));
  bool see_b = Camera::in_view(Camera::polar_of(b));
  if (!(see_a && see_b)) {
    std::array<Vector3d, 2> crossings{};
    const int n = view_crossings(a, b, borders, crossings);
    if (n == 2) {
      a = crossings[0];
      b = crossings[1];
      see_a = see_b = true;
    } else if (n == 1) {
      if (!see_a) {
        a = crossings[0];
        see_a = true;
      } else {
        b = crossings[0];
        see_b = true;
      }
    }
  }
  if (!(see_a && see_b)) return std::nullopt;
  parser::SeenLine line{Camera::polar_of(a), Camera::polar_of(b)};
  camera.add_noise(line.begin);
  camera.add_noise(line.end);
  return line;
}

/// The real server's optional mypos, myorien and ballpos, in the observer's team frame.
void see_ground_truth(const Robot& r, const Vector3d& ball_world_m, parser::Vision& out) {
  const Vector3d cam = r.scene_p_world[static_cast<std::size_t>(nao::index(BodyId::kHead))];
  const double s = r.side == TeamSide::kRight ? -1.0 : 1.0;
  out.my_pos_m = parser::Vec3{s * cam.x(), s * cam.y(), cam.z()};
  // RestrictedVisionPerceptor: gArcTan2 of the head's float world matrix Up() (its
  // y column, flipped for the right team), in float; the writer's float(rad·180/π)
  // is then gRadToDeg<float>.
  const Vector3d fwd = r.scene_R_world_head.col(1);
  const auto up_x = static_cast<float>(s * fwd.x());
  const auto up_y = static_cast<float>(s * fwd.y());
  const volatile float heading = std::atan2(up_y, up_x);
  out.my_orien_rad = heading;
  out.ball_pos_m = parser::Vec3{s * ball_world_m.x(), s * ball_world_m.y(), ball_world_m.z()};
}

}  // namespace

namespace detail {

std::size_t landmark_index(std::string_view name) {
  for (std::size_t i = 0; i < parser::kLandmarkNames.size(); ++i)
    if (parser::kLandmarkNames[i] == name) return i;
  assert(false && "landmark name not in parser::kLandmarkNames");
  return 0;
}

void see_players(const std::vector<std::unique_ptr<Robot>>& robots, parser::Vision& out,
                 const SeeObject& see) {
  for (const auto& other : robots) {
    if (!other->has_identity) continue;
    parser::SeenPlayer player;
    bool any = false;
    for (std::size_t k = 0; k < kVisibleParts.size(); ++k) {
      const auto part = static_cast<std::size_t>(nao::index(kVisibleParts[k]));
      player.parts[k] = see(other->scene_p_world[part]);
      any = any || player.parts[k].has_value();
    }
    if (!any) continue;
    player.team = other->team;
    player.id = other->unum;
    out.players.push_back(std::move(player));
  }
  out.players_before_landmarks = 0;
}

std::vector<Segment> make_field_lines() {
  std::vector<Segment> lines;
  for (const nao::FieldLine& l : nao::field_lines())
    lines.push_back({to_eigen(l.a_m), to_eigen(l.b_m)});
  return lines;
}

}  // namespace detail

void World::Impl::see(Robot& r, parser::Vision& out) {
  if (params.vision_noise) {
    // With the noise on, the arithmetic stays in double: the noise (σ of 0.1° and
    // more) is 10^5 times a float rounding, and noisy runs stay as they were.
    Camera camera(r);
    for (const nao::Landmark& lm : nao::kLandmarks)
      out.landmarks[detail::landmark_index(lm.name)] =
          camera.object(detail::to_eigen(lm.p_world_m));
    out.landmarks[static_cast<std::size_t>(parser::Landmark::kBall)] = camera.object(scene_ball_m);
    detail::see_players(robots, out, [&](const Vector3d& p) { return camera.object(p); });
    const ViewBorders borders = view_borders();
    for (const Segment& seg : lines)
      if (const auto line = see_line(camera, seg, borders)) out.lines.push_back(*line);
  } else {
    see_exact(r, out);
  }
  if (params.ground_truth_in_see) see_ground_truth(r, scene_ball_m, out);
}

}  // namespace rc3d::sim
