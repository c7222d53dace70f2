#include "rc3d/sim/world.hpp"

#include "rc3d/sim/contact.hpp"
#include "rc3d/sim/rsg_numbers.hpp"

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/perception.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <deque>
#include <initializer_list>
#include <numbers>
#include <random>
#include <utility>

namespace rc3d::sim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using nao::BodyId;
using nao::JointId;

constexpr double kPi = std::numbers::pi;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kDegToRad = kPi / 180.0;

Vector3d to_eigen(const dReal* v) {
  return {v[0], v[1], v[2]};
}
Vector3d to_eigen(const nao::Vec3& v) {
  return {v.x, v.y, v.z};
}
parser::Vec3 to_parser(const Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

/// ODE rotation (3x4, row-major) to Eigen.
Matrix3d rotation_of(dBodyID body) {
  const dReal* r = dBodyGetRotation(body);
  Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i * 4 + j];
  return m;
}

/// An ODE vector as salt's Vector3f.
std::array<float, 3> float_vector(const dReal* v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

/// SimSpark's SoccerBase::MoveAndRotateAgent (init and beam), with its arithmetic:
/// salt's single-precision Vector3f / Matrix. Every body pose is read into floats,
/// turned by mat = Rz(angle) · R_torso⁻¹ about the torso and written back, so a
/// placement rounds every body position (≈ 5e-7 m at x = −5 m) and rotation to
/// float: the joints of a robot beamed every cycle see that rounding every cycle
/// (which stock recording beam_repeat shows, e.g. when a joint at its stop starts a
/// step just inside or just outside it). The products and sums are in salt's order
/// (Matrix::operator*, Matrix::Rotate) so that the rounding is the same.
class SinglePrecisionMove {
 public:
  using M3 = std::array<std::array<float, 3>, 3>;
  using V3 = std::array<float, 3>;

  SinglePrecisionMove(dBodyID torso, const Vector3d& p_new_m, double angle_deg) {
    agent_pos_ = float_vector(dBodyGetPosition(torso));
    pos_ = {static_cast<float>(p_new_m.x()), static_cast<float>(p_new_m.y()),
            static_cast<float>(p_new_m.z())};
    M3 body_r = rotation(torso);  // InvertRotationMatrix: the transpose
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) std::swap(body_r[i][j], body_r[j][i]);
    // Matrix::RotationZ(gDegToRad(angle)): a float angle, float(cos), float(sin).
    const float a = static_cast<float>(static_cast<float>(angle_deg) * (M_PI / 180.0));
    const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
    const M3 rz{{{c, -s, 0.0f}, {s, c, 0.0f}, {0.0f, 0.0f, 1.0f}}};
    mat_ = multiply(rz, body_r);
  }

  void apply(dBodyID b) const {
    const V3 p = float_vector(dBodyGetPosition(b));
    const V3 d{p[0] - agent_pos_[0], p[1] - agent_pos_[1], p[2] - agent_pos_[2]};
    V3 turned{};
    for (int i = 0; i < 3; ++i)
      turned[i] = d[0] * mat_[i][0] + d[1] * mat_[i][1] + d[2] * mat_[i][2];
    dBodySetPosition(b, pos_[0] + turned[0], pos_[1] + turned[1], pos_[2] + turned[2]);
    const M3 R = multiply(mat_, rotation(b));
    dMatrix3 ode;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) ode[i * 4 + j] = R[i][j];
      ode[i * 4 + 3] = 0;
    }
    dBodySetRotation(b, ode);
  }

 private:
  static M3 rotation(dBodyID b) {
    const dReal* r = dBodyGetRotation(b);
    M3 m{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = static_cast<float>(r[i * 4 + j]);
    return m;
  }
  /// salt::Matrix::operator*: r(i,j) = Σ_k a(i,k)·b(k,j), k = 0..3 (the 4th term is
  /// +0 for rotations and changes nothing).
  static M3 multiply(const M3& a, const M3& b) {
    M3 r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
    return r;
  }

  V3 agent_pos_{};
  V3 pos_{};
  M3 mat_{};
};

/// A body's salt Matrix (ODE's 3x4 rotation, `pos` as its translation) after
/// InvertRotationMatrix: the transpose, translation −Rotate(pos); every product and sum
/// left to right in float, as salt's Matrix::Rotate and Matrix · Vector3f.
class SaltInverse {
 public:
  SaltInverse(dBodyID body, const std::array<float, 3>& pos) {
    const dReal* R = dBodyGetRotation(body);
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) inv_[i][j] = static_cast<float>(R[j * 4 + i]);
    const std::array<float, 3> p = rotate(pos);
    for (std::size_t i = 0; i < 3; ++i) t_[i] = -p[i];
  }
  /// The perceptors' matrix: ODE's zero padding (R[3], R[7], R[11]) as translation.
  /// It matters for the sign of zero: a frozen robot's ω = +0 prints "0.00".
  static SaltInverse of_rotation(dBodyID body) {
    const dReal* R = dBodyGetRotation(body);
    return SaltInverse(body, {static_cast<float>(R[3]), static_cast<float>(R[7]),
                              static_cast<float>(R[11])});
  }
  std::array<float, 3> rotate(const std::array<float, 3>& v) const {
    std::array<float, 3> out{};
    for (std::size_t i = 0; i < 3; ++i)
      out[i] = v[0] * inv_[i][0] + v[1] * inv_[i][1] + v[2] * inv_[i][2];
    return out;
  }
  std::array<float, 3> transform(const std::array<float, 3>& v) const {
    std::array<float, 3> out = rotate(v);
    for (std::size_t i = 0; i < 3; ++i) out[i] += t_[i];
    return out;
  }

 private:
  std::array<std::array<float, 3>, 3> inv_{};
  std::array<float, 3> t_{};
};

parser::Vec3 to_parser(const std::array<float, 3>& v) {
  return parser::Vec3{v[0], v[1], v[2]};
}

/// SimSpark's GyroRatePerceptor: invRot · ω in float.
parser::Vec3 gyro_rate_radps(dBodyID torso) {
  return to_parser(
      SaltInverse::of_rotation(torso).transform(float_vector(dBodyGetAngularVel(torso))));
}

/// SimSpark's DragController: force −k_lin·v and torque −k_ang·ω, from the body's
/// velocities at the time it runs.
void add_drag(dBodyID b, double k_lin, double k_ang) {
  // In float, as DragController: Vector3f(velocity) · float(k) · −1.
  auto drag = [](const dReal* v, double k, int i) {
    return -1.0f * (static_cast<float>(v[i]) * static_cast<float>(k));
  };
  const dReal* v = dBodyGetLinearVel(b);
  const dReal* w = dBodyGetAngularVel(b);
  dBodyAddForce(b, drag(v, k_lin, 0), drag(v, k_lin, 1), drag(v, k_lin, 2));
  dBodyAddTorque(b, drag(w, k_ang, 0), drag(w, k_ang, 1), drag(w, k_ang, 2));
}

/// A number as SimSpark hands it to ODE: its physics interface (World, RigidBody,
/// Joint, ContactJointHandler, effectors) takes float, so every parameter and
/// command reaches ODE rounded to single precision.
///
/// The float goes through a volatile: GCC 12's -O2 full redundancy elimination
/// (-ftree-fre) dropped the double -> float -> double round trip of a contact's
/// bounce here (the ODE trace showed 0.8 where the stock server passes 0.8f).
double as_float(double x) {
  const volatile float f = static_cast<float>(x);
  return f;
}

/// HingeJoint::SetAnchor: the rsg's anchor, given relative to the joint's first body
/// (its child), is turned into world coordinates by that body's float world
/// transform (identity rotation at creation): float(body position) + float(local
/// anchor), summed in float.
Vector3d float_anchor(const Vector3d& body_world_m, const Vector3d& local_m) {
  Vector3d a;
  for (int k = 0; k < 3; ++k) {
    const volatile float sum = static_cast<float>(body_world_m[k]) + static_cast<float>(local_m[k]);
    a[k] = sum;
  }
  return a;
}

/// A hinge axis as the rsg writes it and HingeJoint::SetAxis hands it to ODE (which
/// normalises it): components to 4 decimals (the hip yaw-pitch's 1/√2 is 0.7071 in
/// naoleg.rsg; every other axis is a unit vector of the frame), in float.
Vector3d rsg_axis(const Vector3d& unit) {
  Vector3d a;
  for (int k = 0; k < 3; ++k) a[k] = as_float(std::round(unit[k] * 1e4) / 1e4);
  return a;
}

/// salt's gDegToRad<float>: float(float(deg) · (π/180)).
double deg_to_rad_float(double deg) {
  return static_cast<float>(static_cast<float>(deg) * (M_PI / 180.0));
}

bool all_finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

/// ODE contact parameters of a mixed pair surface.
dSurfaceParameters to_ode(const nao::SurfaceSpec& m) {
  dSurfaceParameters s{};
  s.mode = 0;
  s.mu = std::isinf(m.mu) ? dInfinity : as_float(m.mu);
  if (m.bounce) {
    s.mode |= dContactBounce;
    s.bounce = as_float(m.bounce_value);
    s.bounce_vel = as_float(m.bounce_min_vel_mps);
  }
  if (m.soft_erp) {
    s.mode |= dContactSoftERP;
    s.soft_erp = as_float(m.soft_erp_value);
  }
  if (m.soft_cfm) {
    s.mode |= dContactSoftCFM;
    s.soft_cfm = as_float(m.soft_cfm_value);
  }
  if (m.slip) {
    s.mode |= dContactSlip1 | dContactSlip2;
    s.slip1 = as_float(m.slip_value);
    s.slip2 = as_float(m.slip_value);
  }
  return s;
}

/// The real server's body creation order (depth-first over nao.rsg): head, right
/// arm, left arm, right leg, left leg, toes after their foot.
constexpr std::array<BodyId, nao::kBodyCount> kCreationOrder{
    BodyId::kTorso,     BodyId::kNeck,   BodyId::kHead,      BodyId::kRShoulder,
    BodyId::kRUpperArm, BodyId::kRElbow, BodyId::kRLowerArm, BodyId::kLShoulder,
    BodyId::kLUpperArm, BodyId::kLElbow, BodyId::kLLowerArm, BodyId::kRHip1,
    BodyId::kRHip2,     BodyId::kRThigh, BodyId::kRShank,    BodyId::kRAnkle,
    BodyId::kRFoot,     BodyId::kRToe,   BodyId::kLHip1,     BodyId::kLHip2,
    BodyId::kLThigh,    BodyId::kLShank, BodyId::kLAnkle,    BodyId::kLFoot,
    BodyId::kLToe};
constexpr std::array<JointId, nao::kJointCount> kJointCreationOrder{
    JointId::kHeadYaw,    JointId::kHeadPitch,    JointId::kRShoulderPitch, JointId::kRShoulderRoll,
    JointId::kRElbowYaw,  JointId::kRElbowRoll,   JointId::kLShoulderPitch, JointId::kLShoulderRoll,
    JointId::kLElbowYaw,  JointId::kLElbowRoll,   JointId::kRHipYawPitch,   JointId::kRHipRoll,
    JointId::kRHipPitch,  JointId::kRKneePitch,   JointId::kRAnklePitch,    JointId::kRAnkleRoll,
    JointId::kRToePitch,  JointId::kLHipYawPitch, JointId::kLHipRoll,       JointId::kLHipPitch,
    JointId::kLKneePitch, JointId::kLAnklePitch,  JointId::kLAnkleRoll,     JointId::kLToePitch};

/// FootSensor index of a body, or -1.
int sensor_of(BodyId body) {
  switch (body) {
    case BodyId::kLFoot:
      return static_cast<int>(parser::FootSensor::kLeftFoot);
    case BodyId::kRFoot:
      return static_cast<int>(parser::FootSensor::kRightFoot);
    case BodyId::kLToe:
      return static_cast<int>(parser::FootSensor::kLeftToe);
    case BodyId::kRToe:
      return static_cast<int>(parser::FootSensor::kRightToe);
    default:
      return -1;
  }
}
constexpr std::array<BodyId, parser::kFootSensorCount> kSensorBody{BodyId::kLFoot, BodyId::kRFoot,
                                                                   BodyId::kLToe, BodyId::kRToe};

/// Vision-visible parts in the order the server lists them (parser::BodyPart order).
constexpr std::array<BodyId, parser::kBodyPartCount> kVisibleParts{
    BodyId::kHead, BodyId::kRLowerArm, BodyId::kLLowerArm, BodyId::kRFoot, BodyId::kLFoot};

/// The 21 field lines (protocol.md §5.8), world frame, z = 0, in the order the
/// captures show them: centre line, goal lines, side lines, penalty areas, circle.
struct Segment {
  Vector3d a, b;
};
std::vector<Segment> make_field_lines() {
  std::vector<Segment> lines;
  for (const nao::FieldLine& l : nao::field_lines())
    lines.push_back({to_eigen(l.a_m), to_eigen(l.b_m)});
  return lines;
}

/// Distance of SimSpark's image plane in front of the camera (RestrictedVisionPerceptor).
constexpr double kFocalLength_m = 0.1;

/// Where the camera-frame segment [a, b] crosses the borders of the view
/// rectangle (SimSpark's SenseLine): the segment is cut at the image plane
/// y = kFocalLength_m if it reaches behind it, projected onto that plane and
/// intersected with each border in the given order; every crossing is mapped
/// back onto the 3D segment. Returns the number of crossings (at most 2) written
/// to `out`; 0 if the segment lies behind the camera.
int view_crossings(Vector3d a, Vector3d b,
                   const std::array<std::array<Eigen::Vector2d, 2>, 4>& borders,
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

}  // namespace

// ---------------------------------------------------------------------------------

nao::SurfaceSpec mix_surfaces(const nao::SurfaceSpec& a, const nao::SurfaceSpec& b) {
  // ContactJointHandlerImp::MixValues: float arguments, the mean in float.
  auto mix = [](bool on_a, double va, bool on_b, double vb) -> double {
    if (on_a && on_b) {
      const volatile float mean = (static_cast<float>(va) + static_cast<float>(vb)) / 2.0f;
      return mean;
    }
    return as_float(on_a ? va : vb);
  };
  nao::SurfaceSpec m;
  m.bounce = a.bounce || b.bounce;
  m.bounce_value = m.bounce ? mix(a.bounce, a.bounce_value, b.bounce, b.bounce_value) : 0;
  m.bounce_min_vel_mps =
      m.bounce ? mix(a.bounce, a.bounce_min_vel_mps, b.bounce, b.bounce_min_vel_mps) : 0;
  m.soft_erp = a.soft_erp || b.soft_erp;
  m.soft_erp_value =
      m.soft_erp ? mix(a.soft_erp, a.soft_erp_value, b.soft_erp, b.soft_erp_value) : 0;
  m.soft_cfm = a.soft_cfm || b.soft_cfm;
  m.soft_cfm_value =
      m.soft_cfm ? mix(a.soft_cfm, a.soft_cfm_value, b.soft_cfm, b.soft_cfm_value) : 0;
  m.slip = a.slip || b.slip;
  m.slip_value = m.slip ? mix(a.slip, a.slip_value, b.slip, b.slip_value) : 0;
  // mu1/2 + mu2/2 as SimSpark writes it; ∞ stays ∞ (ODE dInfinity).
  m.mu = a.mu * 0.5 + b.mu * 0.5;
  return m;
}

double world_yaw_from_beam(double rot_deg, TeamSide side) {
  const double yaw = rot_deg * kDegToRad;
  return side == TeamSide::kRight ? yaw + kPi : yaw;
}
double world_yaw_from_trainer_move(double rot_deg) {
  return (rot_deg + 90.0) * kDegToRad;
}
double world_yaw_for_side(TeamSide side) {
  return side == TeamSide::kRight ? kPi : 0.0;
}

namespace {

bool is_left(BodyId b) {
  switch (b) {
    case BodyId::kLUpperArm:
    case BodyId::kLLowerArm:
    case BodyId::kLThigh:
    case BodyId::kLShank:
    case BodyId::kLFoot:
    case BodyId::kLToe:
      return true;
    default:
      return false;
  }
}
bool is_arm(BodyId b) {
  return b == BodyId::kLUpperArm || b == BodyId::kLLowerArm || b == BodyId::kRUpperArm ||
         b == BodyId::kRLowerArm;
}

/// Box colliders checked by the referee (nao-model.md §6.4); toes added for type 4.
constexpr std::array<BodyId, 11> kRefereeBoxes{
    BodyId::kTorso,     BodyId::kLUpperArm, BodyId::kLLowerArm, BodyId::kRUpperArm,
    BodyId::kRLowerArm, BodyId::kLThigh,    BodyId::kLShank,    BodyId::kLFoot,
    BodyId::kRThigh,    BodyId::kRShank,    BodyId::kRFoot};

/// Pairs the referee does not test: thigh–torso, shank–thigh, foot–shank, toe–foot.
bool excluded_pair(BodyId a, BodyId b) {
  auto is = [&](BodyId x, BodyId y) { return (a == x && b == y) || (a == y && b == x); };
  return is(BodyId::kLThigh, BodyId::kTorso) || is(BodyId::kRThigh, BodyId::kTorso) ||
         is(BodyId::kLShank, BodyId::kLThigh) || is(BodyId::kRShank, BodyId::kRThigh) ||
         is(BodyId::kLFoot, BodyId::kLShank) || is(BodyId::kRFoot, BodyId::kRShank) ||
         is(BodyId::kLToe, BodyId::kLFoot) || is(BodyId::kRToe, BodyId::kRFoot);
}

}  // namespace

bool stock_boxes_collide(const RefereeBox& a, const RefereeBox& b, float tolerance) {
  const Eigen::Vector3f d = b.centre - a.centre;
  auto separates = [&](const Eigen::Vector3f& plane) {
    float extent = 0.0f;
    for (int i = 0; i < 3; ++i) extent += std::fabs((a.axes.col(i) * a.half[i]).dot(plane));
    for (int i = 0; i < 3; ++i) extent += std::fabs((b.axes.col(i) * b.half[i]).dot(plane));
    return std::fabs(d.dot(plane)) + tolerance > extent;
  };
  for (int i = 0; i < 3; ++i)
    if (separates(a.axes.col(i))) return false;
  for (int i = 0; i < 3; ++i)
    if (separates(b.axes.col(i))) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (separates(a.axes.col(i).cross(b.axes.col(j)))) return false;
  return true;
}

std::vector<JointId> self_collision_joints(BodyId body, nao::RobotType type) {
  std::vector<JointId> joints;
  if (body == BodyId::kTorso) return joints;
  const bool left = is_left(body);
  if (is_arm(body)) {
    const JointId first = left ? JointId::kLShoulderPitch : JointId::kRShoulderPitch;
    for (int i = 0; i < 4; ++i) joints.push_back(nao::joint_at(nao::index(first) + i));
    return joints;
  }
  const JointId first = nao::first_leg_joint(left ? nao::Side::kLeft : nao::Side::kRight);
  for (int i = 0; i < nao::kLegJointCount; ++i)
    joints.push_back(nao::joint_at(nao::index(first) + i));
  if (type == nao::RobotType::kType4)
    joints.push_back(left ? JointId::kLToePitch : JointId::kRToePitch);
  return joints;
}

// ---------------------------------------------------------------------------------

namespace {

enum class GeomKind : std::uint8_t { kStatic, kBall, kRobot };

/// Stored as the ODE geom's user data.
struct GeomTag {
  GeomKind kind = GeomKind::kStatic;
  const nao::SurfaceSpec* surface = &nao::kDefaultSurface;
  struct Robot* robot = nullptr;
  int sensor = -1;  ///< FootSensor index for feet/toes
};

struct FrpState {
  bool contact = false;    ///< contacts in the last step
  bool has_value = false;  ///< a non-zero total force was ever measured
  Vector3d point_foot = Vector3d::Zero();
  Vector3d force_foot = Vector3d::Zero();
  Vector3d force_world = Vector3d::Zero();
  // accumulators of the current step (ForceResistancePerceptor::Percept, in float)
  std::array<float, 3> sum_force_world{};
  std::array<float, 3> sum_weighted_point_world{};
  float sum_force_norm = 0;
};

/// The rest of ForceResistancePerceptor::Percept: the foot's scene-graph matrix
/// (its pose after the step, in float) inverted; centre = inv · (Σ pos·|f| / Σ |f|),
/// force = inv.Rotate(Σ f).
void frp_in_foot_frame(dBodyID foot, FrpState& s) {
  const SaltInverse inv(foot, float_vector(dBodyGetPosition(foot)));
  std::array<float, 3> centre{};
  for (std::size_t k = 0; k < 3; ++k) centre[k] = s.sum_weighted_point_world[k] / s.sum_force_norm;
  const std::array<float, 3> c = inv.transform(centre);
  const std::array<float, 3> f = inv.rotate(s.sum_force_world);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    s.point_foot[e] = c[i];
    s.force_foot[e] = f[i];
    s.force_world[e] = s.sum_force_world[i];
  }
}

struct Robot {
  RobotId id;
  nao::RobotModel model;
  RsgRobot rsg;  ///< the numbers SimSpark's scene files give this robot's physics
  dSpaceID space = nullptr;
  std::array<dBodyID, nao::kBodyCount> bodies{};
  std::array<dGeomID, nao::kBodyCount> geoms{};
  std::array<GeomTag, nao::kBodyCount> tags{};
  std::array<dJointID, nao::kJointCount> joints{};

  std::uint64_t added_at_step = 0;  ///< World step count when the robot was built
  bool has_identity = false;
  std::string team;
  int unum = 0;
  TeamSide side = TeamSide::kNone;

  /// The scene graph: every body's pose as SimSpark's PostPhysicsUpdate last copied
  /// it from ODE (creation, then after each step; a placement between steps is not
  /// in it). Vision reads it, as RestrictedVisionPerceptor reads world transforms.
  std::array<Vector3d, nao::kBodyCount> scene_p_world{};
  Matrix3d scene_R_world_head = Matrix3d::Identity();
  std::array<float, 3> v_prev_torso{};  ///< Accelerometer's mLastVel (float)
  parser::Vec3 acc_torso{};
  bool acc_sampled_early = false;  ///< a beam already took this cycle's sample
  bool torso_drag_early = false;   ///< a placement already applied this cycle's torso drag
  std::array<FrpState, parser::kFootSensorCount> frp{};

  Vector3d calibration_m = Vector3d::Zero();
  std::mt19937_64 rng;

  dBodyID body(BodyId b) const { return bodies[static_cast<std::size_t>(nao::index(b))]; }
  dJointID joint(JointId j) const { return joints[static_cast<std::size_t>(nao::index(j))]; }
};

/// A contact of a foot/toe: its joint's feedback (valid after dWorldStep).
/// The foot is always body1: only the first geom's handler acts (below).
struct SensorContact {
  const dJointFeedback* feedback = nullptr;
  Robot* robot = nullptr;
  int sensor = -1;
  Vector3d p_world = Vector3d::Zero();
};

/// Index into parser::kLandmarkNames of a landmark name.
std::size_t landmark_index(std::string_view name) {
  for (std::size_t i = 0; i < parser::kLandmarkNames.size(); ++i)
    if (parser::kLandmarkNames[i] == name) return i;
  assert(false && "landmark name not in parser::kLandmarkNames");
  return 0;
}

}  // namespace

struct World::Impl {
  WorldParams params;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  std::vector<dGeomID> static_geoms;
  GeomTag ground_tag{GeomKind::kStatic, &nao::kGroundSurface, nullptr, -1};
  GeomTag static_tag{GeomKind::kStatic, &nao::kDefaultSurface, nullptr, -1};
  GeomTag ball_tag{GeomKind::kBall, &nao::kBallSurface, nullptr, -1};
  dBodyID ball_body = nullptr;
  dGeomID ball_geom = nullptr;
  std::vector<std::unique_ptr<Robot>> robots;
  std::uint32_t next_id = 1;
  std::uint64_t steps = 0;
  std::deque<dJointFeedback> feedback;  // deque: addresses stay valid while growing
  std::vector<SensorContact> sensor_contacts;
  /// Robots with a contact against the ball in the last step, in first-contact order.
  std::vector<RobotId> ball_contacts;
  std::vector<Segment> lines = make_field_lines();
  dThreadingImplementationID threading = nullptr;
  dThreadingThreadPoolID thread_pool = nullptr;

  explicit Impl(WorldParams p);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  Robot* find(RobotId id) const {
    for (const auto& r : robots)
      if (r->id == id) return r.get();
    return nullptr;
  }
  Robot& get(RobotId id) const {
    Robot* r = find(id);
    assert(r != nullptr);
    return *r;
  }

  Vector3d scene_ball_m = Vector3d::Zero();  ///< the ball in the scene graph

  void build_robot(Robot& r);
  /// SimSpark's PostPhysicsUpdate: the scene graph takes every body's pose from ODE.
  void sync_scene_graph();
  void sync_scene_graph(Robot& r);
  void destroy_robot(Robot& r);
  void collide_pair(dGeomID g1, dGeomID g2);
  static void near_callback(void* data, dGeomID g1, dGeomID g2);
  void pre_physics();
  void sample_accelerometer(Robot& r);
  void post_physics();
  void see(Robot& r, parser::Vision& out);
};

World::Impl::Impl(WorldParams p) : params(p) {
  dInitODE2(0);
  dAllocateODEDataForThread(dAllocateMaskAll);
  world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, as_float(nao::WorldSettings::kGravityZ_mps2));
  dWorldSetCFM(world, as_float(nao::WorldSettings::kCfm));
  dWorldSetContactSurfaceLayer(world, as_float(nao::WorldSettings::kContactSurfaceLayer_m));
  dWorldSetAutoDisableFlag(world, nao::WorldSettings::kAutoDisable ? 1 : 0);
  // SimSpark makes every Space a hash space (SpaceImp::CreateSpace), the scene's
  // top-level one too; its collide visits pairs in another order than a simple
  // space, and that order is the order of the contacts.
  space = dHashSpaceCreate(nullptr);
  dSpaceSetCleanup(space, 0);
  contacts = dJointGroupCreate(0);
  if (params.physics_threads > 1) {
    threading = dThreadingAllocateMultiThreadedImplementation();
    thread_pool = dThreadingAllocateThreadPool(static_cast<unsigned>(params.physics_threads - 1), 0,
                                               dAllocateFlagBasicData, nullptr);
    if (threading != nullptr && thread_pool != nullptr) {
      dThreadingThreadPoolServeMultiThreadedImplementation(thread_pool, threading);
      dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                           threading);
      dWorldSetStepIslandsProcessingMaxThreadCount(world,
                                                   static_cast<unsigned>(params.physics_threads));
    }
  }

  dGeomID ground = dCreatePlane(space, 0, 0, 1, 0);
  dGeomSetData(ground, &ground_tag);
  static_geoms.push_back(ground);
  auto add_box = [this](const nao::StaticBox& b, double mirror_x) {
    dGeomID g = dCreateBox(space, b.size_m.x, b.size_m.y, b.size_m.z);
    dGeomSetPosition(g, mirror_x * b.centre_m.x, b.centre_m.y, b.centre_m.z);
    dGeomSetData(g, &static_tag);
    static_geoms.push_back(g);
  };
  for (double mirror : {1.0, -1.0})
    for (const auto& b : nao::kLeftGoalBoxes) add_box(b, mirror);
  for (const auto& b : nao::kWalls) add_box(b, 1.0);

  ball_body = dBodyCreate(world);
  dMass m;
  // ball.rsg through SimSpark's float interface, as the robot's bodies below.
  dMassSetSphereTotal(&m, as_float(nao::Ball::kMass_kg), as_float(nao::Ball::kRadius_m));
  dBodySetMass(ball_body, &m);
  dBodySetPosition(ball_body, as_float(nao::Ball::kStart_m.x), as_float(nao::Ball::kStart_m.y),
                   as_float(nao::Ball::kStart_m.z));
  ball_geom = dCreateSphere(space, as_float(nao::Ball::kRadius_m));
  scene_ball_m = to_eigen(dBodyGetPosition(ball_body));
  dGeomSetBody(ball_geom, ball_body);
  dGeomSetData(ball_geom, &ball_tag);
}

World::Impl::~Impl() {
  for (auto& r : robots) destroy_robot(*r);
  robots.clear();
  dJointGroupDestroy(contacts);
  if (threading != nullptr) dThreadingImplementationShutdownProcessing(threading);
  if (thread_pool != nullptr) {
    dThreadingThreadPoolWaitIdleState(thread_pool);
    dThreadingFreeThreadPool(thread_pool);
  }
  dWorldSetStepThreadingImplementation(world, nullptr, nullptr);
  if (threading != nullptr) dThreadingFreeImplementation(threading);
  for (dGeomID g : static_geoms) dGeomDestroy(g);
  dGeomDestroy(ball_geom);
  dSpaceDestroy(space);
  dWorldDestroy(world);
  dCloseODE();
}

void World::Impl::build_robot(Robot& r) {
  const nao::RobotModel& m = r.model;
  r.rsg = rsg_robot(m);
  const RsgRobot& rsg = r.rsg;
  r.space = dHashSpaceCreate(space);
  dSpaceSetCleanup(r.space, 0);

  for (BodyId id : kCreationOrder) {
    if (!m.has(id)) continue;
    const nao::BodySpec& spec = m.body(id);
    const auto i = static_cast<std::size_t>(nao::index(id));
    const double mass_kg = as_float(rsg.mass_kg[i]);
    const Vector3d size_m(as_float(rsg.size_m[i].x()), as_float(rsg.size_m[i].y()),
                          as_float(rsg.size_m[i].z()));
    dBodyID b = dBodyCreate(world);
    dMass mass;
    dGeomID g = nullptr;
    switch (spec.shape) {
      case nao::Shape::kBox:
        dMassSetBoxTotal(&mass, mass_kg, size_m.x(), size_m.y(), size_m.z());
        if (spec.has_collider) g = dCreateBox(r.space, size_m.x(), size_m.y(), size_m.z());
        break;
      case nao::Shape::kSphere:
        dMassSetSphereTotal(&mass, mass_kg, size_m.x());
        if (spec.has_collider) g = dCreateSphere(r.space, size_m.x());
        break;
      case nao::Shape::kCapsule:
        dMassSetCapsuleTotal(&mass, mass_kg, 3, size_m.x(), size_m.y());
        if (spec.has_collider) g = dCreateCapsule(r.space, size_m.x(), size_m.y());
        break;
    }
    dBodySetMass(b, &mass);
    // A float Transform holds the rsg's position text.
    const Vector3d& p = rsg.position_m[i];
    dBodySetPosition(b, as_float(p.x()), as_float(p.y()), as_float(p.z()));
    r.bodies[i] = b;
    if (g != nullptr) {
      dGeomSetBody(g, b);
      r.tags[i] = GeomTag{GeomKind::kRobot, &nao::kNaoSurface, &r, sensor_of(id)};
      dGeomSetData(g, &r.tags[i]);
      r.geoms[i] = g;
    }
  }

  for (JointId id : kJointCreationOrder) {
    if (!m.has(id)) continue;
    const nao::JointSpec& spec = m.joint(id);
    const auto i = static_cast<std::size_t>(nao::index(id));
    dJointID j = dJointCreateHinge(world, nullptr);
    dJointAttach(j, r.body(spec.child), r.body(spec.parent));
    const Vector3d a = float_anchor(rsg.position_m[static_cast<std::size_t>(nao::index(spec.child))],
                                    rsg.anchor_local_m[i]);
    dJointSetHingeAnchor(j, a.x(), a.y(), a.z());
    const Vector3d axis = rsg_axis(spec.axis_torso);
    dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
    // hingejoint.rsg: setLowStopDeg / setHighStopDeg and the motor parameters, in float.
    dJointSetHingeParam(j, dParamLoStop, deg_to_rad_float(spec.names.min_deg));
    dJointSetHingeParam(j, dParamHiStop, deg_to_rad_float(spec.names.max_deg));
    using H = nao::HingeMotor;
    dJointSetHingeParam(j, dParamFMax, as_float(H::kMaxTorque_Nm));
    dJointSetHingeParam(j, dParamCFM, as_float(H::kCfm));
    dJointSetHingeParam(j, dParamStopCFM, as_float(H::kStopCfm));
    dJointSetHingeParam(j, dParamStopERP, as_float(H::kStopErp));
    dJointSetHingeParam(j, dParamFudgeFactor, as_float(H::kFudgeFactor));
    dJointSetHingeParam(j, dParamBounce, as_float(H::kBounce));
    dJointSetHingeParam(j, dParamVel, 0.0);
    r.joints[i] = j;
  }
}

void World::Impl::sync_scene_graph() {
  scene_ball_m = to_eigen(dBodyGetPosition(ball_body));
  for (auto& r : robots) sync_scene_graph(*r);
}

void World::Impl::sync_scene_graph(Robot& r) {
  for (std::size_t i = 0; i < r.bodies.size(); ++i)
    if (r.bodies[i] != nullptr) r.scene_p_world[i] = to_eigen(dBodyGetPosition(r.bodies[i]));
  r.scene_R_world_head = rotation_of(r.body(BodyId::kHead));
}

void World::Impl::destroy_robot(Robot& r) {
  // Contact joints of the last step may reference the bodies: empty them first.
  dJointGroupEmpty(contacts);
  feedback.clear();
  sensor_contacts.clear();
  for (dJointID& j : r.joints)
    if (j != nullptr) {
      dJointDestroy(j);
      j = nullptr;
    }
  for (dGeomID& g : r.geoms)
    if (g != nullptr) {
      dGeomDestroy(g);
      g = nullptr;
    }
  for (dBodyID& b : r.bodies)
    if (b != nullptr) {
      dBodyDestroy(b);
      b = nullptr;
    }
  if (r.space != nullptr) dSpaceDestroy(r.space);
  r.space = nullptr;
}

void World::Impl::near_callback(void* data, dGeomID g1, dGeomID g2) {
  auto* self = static_cast<Impl*>(data);
  if (dGeomIsSpace(g1) || dGeomIsSpace(g2)) {
    // Robot space against anything: every geom of it against the other side,
    // never within the space (no self-collision, nao-model.md §6.1).
    dSpaceCollide2(g1, g2, data, &near_callback);
    return;
  }
  self->collide_pair(g1, g2);
}

void World::Impl::collide_pair(dGeomID g1, dGeomID g2) {
  dBodyID b1 = dGeomGetBody(g1);
  dBodyID b2 = dGeomGetBody(g2);
  if (b1 == nullptr && b2 == nullptr) return;
  if (b1 != nullptr && b2 != nullptr && dAreConnectedExcluding(b1, b2, dJointTypeContact)) return;
  const auto* t1 = static_cast<const GeomTag*>(dGeomGetData(g1));
  const auto* t2 = static_cast<const GeomTag*>(dGeomGetData(g2));
  std::array<dContactGeom, nao::WorldSettings::kMaxContactsPerPair> cg{};
  const int n = dCollide(g1, g2, static_cast<int>(cg.size()), cg.data(), sizeof(dContactGeom));
  if (n <= 0) return;
  const dSurfaceParameters surface = to_ode(mix_surfaces(*t1->surface, *t2->surface));
  // A robot body against the ball: a touch for the referee (kick-off -> PlayOn).
  for (const auto& [a, b] : {std::pair{t1, t2}, std::pair{t2, t1}}) {
    if (a->kind != GeomKind::kBall || b->kind != GeomKind::kRobot || b->robot == nullptr) continue;
    if (std::find(ball_contacts.begin(), ball_contacts.end(), b->robot->id) == ball_contacts.end())
      ball_contacts.push_back(b->robot->id);
  }
  for (int i = 0; i < n; ++i) {
    dContact c{};
    c.surface = surface;
    c.geom = cg[static_cast<std::size_t>(i)];
    dJointID j = dJointCreateContact(world, contacts, &c);
    dJointAttach(j, b1, b2);
    // Joint feedback on foot/toe contacts only (nao-model.md §7), and only when the
    // foot is the pair's first geom: SimSpark calls the first collider's handler
    // (CT_DIRECT) and not the second's (ContactJointHandler is not symmetric), so a
    // foot that comes second, under the ball or another robot's foot, feels nothing
    // (stock recordings ut_kick, beam_half: the ball under a foot gives no FRP).
    if (t1->sensor < 0) continue;
    dJointFeedback& fb = feedback.emplace_back();
    dJointSetFeedback(j, &fb);
    sensor_contacts.push_back({&fb, t1->robot, t1->sensor, to_eigen(c.geom.pos)});
  }
}

void World::Impl::pre_physics() {
  // Drag (nao-model.md §5.5) on every body, asleep or not, as SimSpark's
  // DragController does (the torso's maybe already, see place_robot).
  for (auto& r : robots) {
    for (dBodyID b : r->bodies) {
      if (b == nullptr || (b == r->body(BodyId::kTorso) && r->torso_drag_early)) continue;
      add_drag(b, nao::kLinearDrag_Nspm, nao::kAngularDrag_Nmsprad);
    }
    r->torso_drag_early = false;
  }
  add_drag(ball_body, nao::kBallLinearDrag_Nspm, nao::kBallAngularDrag_Nmsprad);

  // Accelerometer (protocol.md §5.5): a = R⁻¹((v_now − v_prev)/dt − g), sampled now.
  for (auto& r : robots) {
    if (r->acc_sampled_early) {
      r->acc_sampled_early = false;
      continue;
    }
    sample_accelerometer(*r);
  }
}

void World::Impl::sample_accelerometer(Robot& r) {
  // Accelerometer::PrePhysicsUpdateInternal in salt's float Vector3f:
  // acc = (v − v_last) / 0.02f − g (the world's float gravity), then invRot · acc.
  dBodyID torso = r.body(BodyId::kTorso);
  const std::array<float, 3> v = float_vector(dBodyGetLinearVel(torso));
  const std::array<float, 3> g{0.0f, 0.0f, static_cast<float>(nao::WorldSettings::kGravityZ_mps2)};
  const auto dt = static_cast<float>(kStep_s);
  std::array<float, 3> a{};
  for (std::size_t k = 0; k < 3; ++k) {
    const volatile float rate = (v[k] - r.v_prev_torso[k]) / dt;
    a[k] = rate - g[k];
  }
  r.v_prev_torso = v;
  r.acc_torso = to_parser(SaltInverse::of_rotation(torso).transform(a));
}

void World::Impl::post_physics() {
  for (auto& r : robots)
    for (FrpState& f : r->frp) {
      f.contact = false;
      f.sum_force_world = {};
      f.sum_weighted_point_world = {};
      f.sum_force_norm = 0;
    }
  // ForceResistancePerceptor keeps its contacts with push_front and sums them
  // newest first, in salt's float Vector3f: force += f1, |f1| = sqrt(x² + y² + z²),
  // centre += pos · |f1|.
  for (auto c = sensor_contacts.rbegin(); c != sensor_contacts.rend(); ++c) {
    FrpState& s = c->robot->frp[static_cast<std::size_t>(c->sensor)];
    s.contact = true;
    const std::array<float, 3> f = float_vector(c->feedback->f1);
    const float square = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
    const auto length = static_cast<float>(std::sqrt(square));
    for (std::size_t k = 0; k < 3; ++k) {
      s.sum_force_world[k] += f[k];
      s.sum_weighted_point_world[k] += static_cast<float>(c->p_world[static_cast<Eigen::Index>(k)]) * length;
    }
    s.sum_force_norm += length;
  }
  for (auto& r : robots)
    for (std::size_t i = 0; i < r->frp.size(); ++i) {
      FrpState& s = r->frp[i];
      if (!s.contact) {
        // SimSpark forgets the last reading when a step has no contact.
        s.point_foot.setZero();
        s.force_foot.setZero();
        s.force_world.setZero();
        s.has_value = false;
        continue;
      }
      if (s.sum_force_norm == 0) continue;  // contacts, zero force (asleep): keep last (§5.7)
      frp_in_foot_frame(r->body(kSensorBody[i]), s);
      s.has_value = true;
    }
  dJointGroupEmpty(contacts);
  feedback.clear();
  sensor_contacts.clear();
}

void World::Impl::see(Robot& r, parser::Vision& out) {
  using V = nao::VisionSpec;
  const Vector3d cam = r.scene_p_world[static_cast<std::size_t>(nao::index(BodyId::kHead))];
  const Matrix3d& R_world_head = r.scene_R_world_head;
  const Matrix3d R_head_world = R_world_head.transpose();
  const bool noise = params.vision_noise;
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double half_h = V::kHorizontalViewCone_deg / 2;
  const double half_v = V::kVerticalViewCone_deg / 2;

  // Camera-frame position of a world point. The calibration error is a constant
  // world-frame offset of the camera position (SimSpark subtracts it from the
  // camera position before rotating into the head frame).
  auto rel = [&](const Vector3d& p_world) -> Vector3d {
    Vector3d d = p_world - cam;
    if (noise) d += r.calibration_m;
    return R_head_world * d;
  };
  auto polar_of = [](const Vector3d& p) {
    parser::Polar pol;
    pol.distance_m = p.norm();
    pol.theta_rad = std::atan2(-p.x(), p.y());
    pol.phi_rad = std::atan2(p.z(), std::hypot(p.x(), p.y()));
    return pol;
  };
  auto in_view = [&](const parser::Polar& pol) {
    return pol.distance_m > V::kMinDistance_m && std::abs(pol.theta_rad * kRadToDeg) <= half_h &&
           std::abs(pol.phi_rad * kRadToDeg) <= half_v;
  };
  auto add_noise = [&](parser::Polar& pol) {
    if (!noise) return;
    pol.distance_m += gauss(r.rng) * V::kDistanceSigma * pol.distance_m / 100.0;
    pol.theta_rad += gauss(r.rng) * V::kThetaSigma_deg * kDegToRad;
    pol.phi_rad += gauss(r.rng) * V::kPhiSigma_deg * kDegToRad;
  };
  // Objects: visible iff more than 0.1 m away and inside the 120°×120° view,
  // tested before the gaussian noise (protocol.md §5.8, §5.8.5). As in SimSpark
  // the reported distance is the one without the calibration offset; only the
  // angles (and the visibility test) see the offset.
  auto object = [&](const Vector3d& p_world) -> std::optional<parser::Polar> {
    parser::Polar pol = polar_of(rel(p_world));
    if (!in_view(pol)) return std::nullopt;
    pol.distance_m = (p_world - cam).norm();
    add_noise(pol);
    return pol;
  };

  for (const nao::Landmark& lm : nao::kLandmarks) {
    out.landmarks[landmark_index(lm.name)] = object(to_eigen(lm.p_world_m));
  }
  out.landmarks[static_cast<std::size_t>(parser::Landmark::kBall)] =
      object(scene_ball_m);

  for (const auto& other : robots) {
    if (!other->has_identity) continue;
    parser::SeenPlayer player;
    bool any = false;
    for (std::size_t k = 0; k < kVisibleParts.size(); ++k) {
      player.parts[k] =
          object(other->scene_p_world[static_cast<std::size_t>(nao::index(kVisibleParts[k]))]);
      any = any || player.parts[k].has_value();
    }
    if (!any) continue;
    player.team = other->team;
    player.id = other->unum;
    out.players.push_back(std::move(player));
  }
  out.players_before_landmarks = 0;

  // Lines, as SimSpark's RestrictedVisionPerceptor::SenseLine: a segment whose two
  // end points are in view is reported as is. Otherwise it is cut at the plane
  // 0.1 m in front of the camera, projected onto that image plane and intersected
  // with the borders of the view rectangle in the order top, bottom, left, right;
  // two crossings become the new end points in that order, one crossing replaces
  // the end point that is out of view, none drops the segment.
  const double w = std::tan(half_h * kDegToRad) * kFocalLength_m;
  const double h = std::tan(half_v * kDegToRad) * kFocalLength_m;
  const std::array<std::array<Eigen::Vector2d, 2>, 4> borders{{
      {Eigen::Vector2d(-w, h), Eigen::Vector2d(w, h)},    // top
      {Eigen::Vector2d(-w, -h), Eigen::Vector2d(w, -h)},  // bottom
      {Eigen::Vector2d(-w, h), Eigen::Vector2d(-w, -h)},  // left (robot's left: x < 0)
      {Eigen::Vector2d(w, h), Eigen::Vector2d(w, -h)},    // right
  }};
  for (const Segment& seg : lines) {
    Vector3d a = rel(seg.a);
    Vector3d b = rel(seg.b);
    bool see_a = in_view(polar_of(a));
    bool see_b = in_view(polar_of(b));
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
    if (!(see_a && see_b)) continue;
    parser::SeenLine line{polar_of(a), polar_of(b)};
    add_noise(line.begin);
    add_noise(line.end);
    out.lines.push_back(line);
  }

  if (params.ground_truth_in_see) {
    const double s = r.side == TeamSide::kRight ? -1.0 : 1.0;
    out.my_pos_m = parser::Vec3{s * cam.x(), s * cam.y(), cam.z()};
    // RestrictedVisionPerceptor: gArcTan2 of the head's float world matrix Up() (its
    // y column, flipped for the right team), in float; the writer's float(rad·180/π)
    // is then gRadToDeg<float>.
    const Vector3d fwd = R_world_head.col(1);
    const auto up_x = static_cast<float>(s * fwd.x());
    const auto up_y = static_cast<float>(s * fwd.y());
    const volatile float heading = std::atan2(up_y, up_x);
    out.my_orien_rad = heading;
    const Vector3d& ball = scene_ball_m;
    out.ball_pos_m = parser::Vec3{s * ball.x(), s * ball.y(), ball.z()};
  }
}

// ---------------------------------------------------------------------------------

World::World(WorldParams params) : impl_(std::make_unique<Impl>(params)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
const WorldParams& World::params() const {
  return impl_->params;
}

RobotId World::add_robot(nao::RobotType type) {
  auto r = std::make_unique<Robot>();
  r->id = RobotId{impl_->next_id++};
  r->model = nao::make_robot_model(type);
  // Per-robot generator: the draws of one robot do not depend on the others.
  std::seed_seq seq{static_cast<std::uint32_t>(impl_->params.seed),
                    static_cast<std::uint32_t>(impl_->params.seed >> 32), r->id.value};
  r->rng.seed(seq);
  if (impl_->params.vision_noise) {
    const double c = nao::VisionSpec::kCalibrationError_m;
    std::uniform_real_distribution<double> u(-c, c);
    const double cx = u(r->rng), cy = u(r->rng), cz = u(r->rng);
    r->calibration_m = Vector3d(cx, cy, cz);
  }
  impl_->build_robot(*r);
  impl_->sync_scene_graph(*r);  // the rsg's Transforms hold the creation pose
  r->added_at_step = impl_->steps;
  const RobotId id = r->id;
  impl_->robots.push_back(std::move(r));
  return id;
}

bool World::remove_robot(RobotId id) {
  auto& v = impl_->robots;
  auto it = std::find_if(v.begin(), v.end(), [id](const auto& r) { return r->id == id; });
  if (it == v.end()) return false;
  impl_->destroy_robot(**it);
  v.erase(it);
  return true;
}

bool World::has_robot(RobotId id) const {
  return impl_->find(id) != nullptr;
}

std::vector<RobotId> World::robots() const {
  std::vector<RobotId> ids;
  for (const auto& r : impl_->robots) ids.push_back(r->id);
  return ids;
}

std::uint64_t World::steps_since_added(RobotId id) const {
  return impl_->steps - impl_->get(id).added_at_step;
}

nao::RobotType World::robot_type(RobotId id) const {
  return impl_->get(id).model.type;
}
const nao::RobotModel& World::robot_model(RobotId id) const {
  return impl_->get(id).model;
}

bool World::set_robot_identity(RobotId id, std::string team, int unum, TeamSide side) {
  Robot* r = impl_->find(id);
  if (r == nullptr) return false;
  r->has_identity = true;
  r->team = std::move(team);
  r->unum = unum;
  r->side = side;
  return true;
}

bool World::place_robot(RobotId id, double x_m, double y_m, double z_m, double yaw_rad,
                        PlacementTiming timing, BodyWake wake) {
  Robot* r = impl_->find(id);
  if (r == nullptr || !all_finite({x_m, y_m, z_m, yaw_rad})) return false;
  if (timing == PlacementTiming::kAfterAccelerometerSample && !r->acc_sampled_early) {
    impl_->sample_accelerometer(*r);  // the sample of the next step(), taken before the beam
    r->acc_sampled_early = true;
  }
  // SimSpark updates the scene graph in node order before each step: the torso's
  // RigidBody (with its DragController) comes before StaticMeshInitEffector,
  // Accelerometer and BeamEffector inside the AgentAspect of nao.rsg /
  // nao_hetero.rsg; every other body follows the AgentAspect. So the torso's drag
  // of the next step is taken from its velocity before an init or beam zeroes it,
  // the other bodies' drag from the zeroed velocities (stock recording beam_repeat:
  // the torso's yaw rate after each beam, ~1 % of it).
  if (!r->torso_drag_early) {
    add_drag(r->body(BodyId::kTorso), nao::kLinearDrag_Nspm, nao::kAngularDrag_Nmsprad);
    r->torso_drag_early = true;
  }
  // Torso forward (+y) along the heading: R_world_torso = Rz(yaw − π/2), the
  // "angle" of SimSpark (beam or init angle + GameStateAspect::RequestInitOrientation,
  // −90° for the left team).
  const double angle_deg = std::remainder(yaw_rad * kRadToDeg - 90.0, 360.0);
  const SinglePrecisionMove move(r->body(BodyId::kTorso), Vector3d(x_m, y_m, z_m), angle_deg);
  // MoveAndRotateAgent walks the robot's RigidBody nodes in scene order (the
  // creation order): each move puts the body's geom first in the robot's space.
  for (BodyId id : kCreationOrder) {
    dBodyID b = r->body(id);
    if (b == nullptr) continue;
    move.apply(b);
    dBodySetLinearVel(b, 0, 0, 0);
    dBodySetAngularVel(b, 0, 0, 0);
    if (wake == BodyWake::kWake) dBodyEnable(b);
  }
  // The scene graph shows a placement only from the next step on, which the server
  // always makes before a percept; taking it now lets a caller of perceive() look
  // before stepping. translate_robot (the referee's move after a step) does not.
  impl_->sync_scene_graph(*r);
  return true;
}

bool World::translate_robot(RobotId id, double x_m, double y_m, double z_m, BodyWake wake) {
  Robot* r = impl_->find(id);
  if (r == nullptr || !all_finite({x_m, y_m, z_m})) return false;
  // SoccerBase::MoveAgent, in salt's float Vector3f: pos + (body − torso).
  const std::array<float, 3> target{static_cast<float>(x_m), static_cast<float>(y_m),
                                    static_cast<float>(z_m)};
  const std::array<float, 3> agent = float_vector(dBodyGetPosition(r->body(BodyId::kTorso)));
  for (BodyId id : kCreationOrder) {
    dBodyID b = r->body(id);
    if (b == nullptr) continue;
    const dReal* c = dBodyGetPosition(b);
    std::array<double, 3> p{};
    for (std::size_t k = 0; k < 3; ++k) {
      const volatile float moved = target[k] + (static_cast<float>(c[k]) - agent[k]);
      p[k] = moved;
    }
    dBodySetPosition(b, p[0], p[1], p[2]);
    dBodySetLinearVel(b, 0, 0, 0);
    dBodySetAngularVel(b, 0, 0, 0);
    if (wake == BodyWake::kWake) dBodyEnable(b);
  }
  return true;
}

bool World::push_robot(RobotId id, const Eigen::Vector3d& impulse_world_ns) {
  Robot* r = impl_->find(id);
  if (r == nullptr || !impulse_world_ns.allFinite()) return false;
  dBodyID torso = r->body(BodyId::kTorso);
  dMass mass;
  dBodyGetMass(torso, &mass);
  const Vector3d v = to_eigen(dBodyGetLinearVel(torso)) + impulse_world_ns / mass.mass;
  dBodySetLinearVel(torso, v.x(), v.y(), v.z());
  for (dBodyID b : r->bodies)
    if (b != nullptr) dBodyEnable(b);
  return true;
}

JointCommandResult World::set_joint_velocity(RobotId id, JointId joint, double v_radps) {
  Robot* r = impl_->find(id);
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

double World::joint_angle(RobotId id, JointId joint) const {
  const Robot& r = impl_->get(id);
  if (!r.model.has(joint)) return 0.0;
  return dJointGetHingeAngle(r.joint(joint));
}

double World::joint_target_velocity(RobotId id, JointId joint) const {
  const Robot& r = impl_->get(id);
  if (!r.model.has(joint)) return 0.0;
  return dJointGetHingeParam(r.joint(joint), dParamVel);
}

namespace {

/// The box enclosing `box_of(g)` (a geom's lo and hi corners) over a robot's colliders.
template <typename Geoms, typename BoxOf>
Aabb enclose_geoms(const Geoms& geoms, BoxOf box_of) {
  Aabb box;
  bool first = true;
  for (dGeomID g : geoms) {
    if (g == nullptr) continue;
    const auto [lo, hi] = box_of(g);
    box.min_world_m = first ? lo : Vector3d(box.min_world_m.cwiseMin(lo));
    box.max_world_m = first ? hi : Vector3d(box.max_world_m.cwiseMax(hi));
    first = false;
  }
  return box;
}

}  // namespace

Aabb World::robot_bounds(RobotId id) const {
  return enclose_geoms(impl_->get(id).geoms, [](dGeomID g) {
    dReal a[6];
    dGeomGetAABB(g, a);
    return std::pair{Vector3d(a[0], a[2], a[4]), Vector3d(a[1], a[3], a[5])};
  });
}

Aabb World::robot_collider_centres(RobotId id) const {
  return enclose_geoms(impl_->get(id).geoms, [](dGeomID g) {
    const Vector3d c = to_eigen(dGeomGetPosition(g));
    return std::pair{c, c};
  });
}

std::vector<SelfCollision> World::self_collisions(RobotId id, double tolerance_m) const {
  const Robot& r = impl_->get(id);
  std::vector<BodyId> boxes(kRefereeBoxes.begin(), kRefereeBoxes.end());
  if (r.model.has(BodyId::kLToe)) {
    boxes.push_back(BodyId::kLToe);
    boxes.push_back(BodyId::kRToe);
  }
  auto obb = [&r](BodyId b) {
    dBodyID body = r.body(b);
    const Eigen::Vector3f size = r.model.body(b).size_m.cast<float>();
    return RefereeBox{to_eigen(dBodyGetPosition(body)).cast<float>(),
                      rotation_of(body).cast<float>(), size * 0.5f};
  };
  std::vector<SelfCollision> out;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      if (excluded_pair(boxes[i], boxes[j])) continue;
      if (stock_boxes_collide(obb(boxes[i]), obb(boxes[j]), static_cast<float>(tolerance_m)))
        out.push_back({boxes[i], boxes[j]});
    }
  return out;
}

Pose World::body_pose(RobotId id, BodyId body) const {
  const Robot& r = impl_->get(id);
  dBodyID b = r.body(body);
  assert(b != nullptr);
  return Pose{to_eigen(dBodyGetPosition(b)), rotation_of(b)};
}

bool World::place_ball(const Vector3d& p_world_m, const Vector3d& v_world_mps, SceneGraph scene) {
  if (!p_world_m.allFinite() || !v_world_mps.allFinite()) return false;
  dBodyID b = impl_->ball_body;
  // SoccerBase::MoveBall: salt's float Vector3f.
  dBodySetPosition(b, as_float(p_world_m.x()), as_float(p_world_m.y()), as_float(p_world_m.z()));
  dBodySetLinearVel(b, as_float(v_world_mps.x()), as_float(v_world_mps.y()),
                    as_float(v_world_mps.z()));
  dBodySetAngularVel(b, 0, 0, 0);
  dBodyEnable(b);
  if (scene == SceneGraph::kUpdateNow) impl_->scene_ball_m = to_eigen(dBodyGetPosition(b));
  return true;
}

BallTruth World::ball() const {
  return BallTruth{to_eigen(dBodyGetPosition(impl_->ball_body)),
                   to_eigen(dBodyGetLinearVel(impl_->ball_body))};
}

void World::step() {
  Impl& w = *impl_;
  // ODE's collision code needs per-thread data; the World may be stepped from a
  // thread other than the one that built it (a no-op once allocated).
  dAllocateODEDataForThread(dAllocateMaskAll);
  w.pre_physics();
  w.ball_contacts.clear();
  dSpaceCollide(w.space, &w, &Impl::near_callback);
  // The step length reaches ODE as SimSpark's float 0.02 (Simulation's step).
  dWorldStep(w.world, as_float(kStep_s));
  w.post_physics();
  w.sync_scene_graph();
  ++w.steps;
}

std::vector<RobotId> World::ball_contacts() const {
  std::vector<RobotId> out;
  for (const RobotId id : impl_->ball_contacts)
    if (impl_->find(id) != nullptr) out.push_back(id);  // removed since the step: gone
  return out;
}

double World::time_s() const {
  return static_cast<double>(impl_->steps) * kStep_s;
}
std::uint64_t World::step_count() const {
  return impl_->steps;
}

void World::perceive(RobotId id, bool vision_cycle, parser::Perception& out) {
  Robot& r = impl_->get(id);
  dBodyID torso = r.body(BodyId::kTorso);
  out.gyro_radps = gyro_rate_radps(torso);
  out.acc_mps2 = r.acc_torso;
  for (int i = 0; i < nao::kJointCount; ++i) {
    const JointId j = nao::joint_at(i);
    out.joint_angle_rad[static_cast<std::size_t>(i)] =
        r.model.has(j) ? std::optional<double>(dJointGetHingeAngle(r.joint(j))) : std::nullopt;
  }
  for (std::size_t i = 0; i < r.frp.size(); ++i) {
    const FrpState& s = r.frp[i];
    if (s.contact && r.model.has(kSensorBody[i]))
      out.foot_pressure[i] =
          parser::ForceResistance{to_parser(s.point_foot), to_parser(s.force_foot)};
    else
      out.foot_pressure[i].reset();
  }
  out.has_vision = vision_cycle;
  parser::Vision& v = out.vision;
  for (auto& lm : v.landmarks) lm.reset();
  v.players.clear();
  v.lines.clear();
  v.dropped_lines = 0;
  v.players_before_landmarks = 0;
  v.my_pos_m.reset();
  v.my_orien_rad.reset();
  v.ball_pos_m.reset();
  if (vision_cycle) impl_->see(r, v);
}

GroundTruth World::ground_truth(RobotId id) const {
  const Robot& r = impl_->get(id);
  GroundTruth gt;
  gt.time_s = time_s();
  dBodyID torso = r.body(BodyId::kTorso);
  gt.torso = Pose{to_eigen(dBodyGetPosition(torso)), rotation_of(torso)};
  gt.v_torso_world_mps = to_eigen(dBodyGetLinearVel(torso));
  Vector3d com = Vector3d::Zero();
  double mass = 0;
  for (int i = 0; i < r.model.body_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    dBodyID b = r.bodies[k];
    if (b == nullptr) continue;
    com += r.model.bodies[k].mass_kg * to_eigen(dBodyGetPosition(b));
    mass += r.model.bodies[k].mass_kg;
  }
  gt.com_world_m = com / mass;
  const Vector3d fwd = gt.torso.R_world_body.col(1);
  gt.yaw_rad = std::atan2(fwd.y(), fwd.x());
  auto foot = [&r](BodyId body, std::size_t sensor) {
    FootTruth f;
    dBodyID b = r.body(body);
    f.pose = Pose{to_eigen(dBodyGetPosition(b)), rotation_of(b)};
    f.in_contact = r.frp[sensor].contact;
    f.force_world_N = f.in_contact ? r.frp[sensor].force_world : Vector3d::Zero();
    return f;
  };
  using S = parser::FootSensor;
  gt.left_foot = foot(BodyId::kLFoot, static_cast<std::size_t>(S::kLeftFoot));
  gt.right_foot = foot(BodyId::kRFoot, static_cast<std::size_t>(S::kRightFoot));
  if (r.model.has(BodyId::kLToe)) {
    gt.left_toe = foot(BodyId::kLToe, static_cast<std::size_t>(S::kLeftToe));
    gt.right_toe = foot(BodyId::kRToe, static_cast<std::size_t>(S::kRightToe));
  }
  gt.ball_world_m = to_eigen(dBodyGetPosition(impl_->ball_body));
  return gt;
}

}  // namespace rc3d::sim
