// The kick keyframes (kick_keyframes.hpp): sole poses in body axes -> leg IK ->
// joint targets of a KeyframeSequence.
#include "rc3d/agent/kick_keyframes.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

#include "rc3d/nao/frames.hpp"
#include "rc3d/nao/kinematics.hpp"

namespace rc3d::agent {
namespace {

using nao::JointId;
using nao::Side;
constexpr double kDeg = std::numbers::pi / 180.0;

/// The walk's stand (get_up_keyframes.cpp's last pose): hip pitch, knee, ankle pitch.
constexpr double kStandHipDeg = 40, kStandKneeDeg = -80, kStandAnkleDeg = 40;

enum class Unit { kDuration, kLength, kAngle };
struct Field {
  std::string_view key;
  double KickParams::*member;
  Unit unit;
};
constexpr std::array kFields{
    Field{"shift_s", &KickParams::shift_s, Unit::kDuration},
    Field{"shift_m", &KickParams::shift_m, Unit::kLength},
    Field{"shift_down_m", &KickParams::shift_down_m, Unit::kLength},
    Field{"lift_s", &KickParams::lift_s, Unit::kDuration},
    Field{"lift_up_m", &KickParams::lift_up_m, Unit::kLength},
    Field{"lift_back_m", &KickParams::lift_back_m, Unit::kLength},
    Field{"swing_s", &KickParams::swing_s, Unit::kDuration},
    Field{"swing_forward_m", &KickParams::swing_forward_m, Unit::kLength},
    Field{"swing_up_m", &KickParams::swing_up_m, Unit::kLength},
    Field{"contact_up_m", &KickParams::contact_up_m, Unit::kLength},
    Field{"swing_in_m", &KickParams::swing_in_m, Unit::kLength},
    Field{"swing_toe_deg", &KickParams::swing_toe_deg, Unit::kAngle},
    Field{"lean_deg", &KickParams::lean_deg, Unit::kAngle},
    Field{"retract_s", &KickParams::retract_s, Unit::kDuration},
    Field{"lower_s", &KickParams::lower_s, Unit::kDuration},
    Field{"unshift_s", &KickParams::unshift_s, Unit::kDuration},
    Field{"ball_forward_m", &KickParams::ball_forward_m, Unit::kLength},
    Field{"ball_in_m", &KickParams::ball_in_m, Unit::kLength},
};

bool in_range(Unit u, double v) {
  switch (u) {
    case Unit::kDuration:
      return v >= 0.02 && v <= 2.0;
    case Unit::kLength:
      return v >= -0.2 && v <= 0.2;
    case Unit::kAngle:
      return v >= -45.0 && v <= 45.0;
  }
  return false;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

/// The stand's soles in body axes, per nao::side_index.
std::array<Eigen::Isometry3d, 2> stand_soles(const nao::LegGeometry& g) {
  nao::LegAngles q{};
  q[nao::kLegHipPitch] = kStandHipDeg * kDeg;
  q[nao::kLegKneePitch] = kStandKneeDeg * kDeg;
  q[nao::kLegAnklePitch] = kStandAnkleDeg * kDeg;
  std::array<Eigen::Isometry3d, 2> soles;
  for (const Side side : {Side::kLeft, Side::kRight})
    soles[static_cast<std::size_t>(nao::side_index(side))] = nao::to_walk(nao::leg_fk(g, side, q));
  return soles;
}

/// One keyframe from two sole poses (body axes) through the leg IK, arms hanging.
Keyframe ik_frame(const nao::LegGeometry& g, double duration_s,
                  const std::array<Eigen::Isometry3d, 2>& soles) {
  Keyframe k;
  k.duration_s = duration_s;
  for (const Side side : {Side::kLeft, Side::kRight}) {
    const auto& T_body_sole = soles[static_cast<std::size_t>(nao::side_index(side))];
    const nao::LegIkResult ik = nao::leg_ik(g, side, nao::to_model(T_body_sole));
    for (int i = 0; i < nao::kLegJointCount; ++i)
      k.targets.push_back({nao::leg_joint_id(side, i), ik.angles[static_cast<std::size_t>(i)]});
  }
  return k;
}

Keyframe stand_frame(double duration_s) {
  Keyframe k;
  k.duration_s = duration_s;
  k.hold_until_still_max_s = 1.0;
  for (const Side side : {Side::kLeft, Side::kRight}) {
    const std::array<double, nao::kLegJointCount> q{
        0, 0, kStandHipDeg, kStandKneeDeg, kStandAnkleDeg, 0};
    for (int i = 0; i < nao::kLegJointCount; ++i)
      k.targets.push_back({nao::leg_joint_id(side, i), q[static_cast<std::size_t>(i)] * kDeg});
  }
  return k;
}

/// `T` moved by `d_m` (body axes) and pitched by `toe_up_rad` about the sole's origin.
Eigen::Isometry3d moved(const Eigen::Isometry3d& T, const Eigen::Vector3d& d_m,
                        double toe_up_rad = 0.0) {
  Eigen::Isometry3d out = T;
  out.translation() += d_m;
  out.linear() = Eigen::AngleAxisd(-toe_up_rad, Eigen::Vector3d::UnitY()) * T.linear();
  return out;
}

/// The long kick's shape with slower swings and the ball travel each gave, type 0
/// in process (the same on seeds 1-3; docs/results/kick.md), fastest first.
struct PassPoint {
  double swing_s, distance_m;
};
constexpr std::array kPassTable{PassPoint{0.16, 3.0}, PassPoint{0.22, 2.86}, PassPoint{0.3, 2.26},
                                PassPoint{0.4, 1.41}, PassPoint{0.5, 0.4}};

}  // namespace

int swing_samples(const KickParams& p) {
  return std::max(2, static_cast<int>(std::lround(p.swing_s / kSwingSample_s)));
}

std::variant<KickParams, KickParamsError> parse_kick_params(std::string_view text,
                                                            const KickParams& base) {
  KickParams p = base;
  int line_no = 0;
  while (!text.empty()) {
    ++line_no;
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view{} : text.substr(eol + 1);
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) return KickParamsError{line_no, "expected 'key: value'"};
    const std::string_view key = trim(line.substr(0, colon));
    const std::string_view value = trim(line.substr(colon + 1));
    const auto field =
        std::find_if(kFields.begin(), kFields.end(), [&](const Field& f) { return f.key == key; });
    if (field == kFields.end())
      return KickParamsError{line_no, "unknown key '" + std::string(key) + "'"};
    double v = 0.0;
    const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
    if (r.ec != std::errc() || r.ptr != value.data() + value.size() || !std::isfinite(v))
      return KickParamsError{line_no,
                             std::string(key) + ": '" + std::string(value) + "' is not a number"};
    if (!in_range(field->unit, v))
      return KickParamsError{line_no,
                             std::string(key) + ": " + std::string(value) + " is out of range"};
    p.*(field->member) = v;
  }
  return p;
}

std::string to_text(const KickParams& p) {
  std::ostringstream os;
  os.precision(6);
  for (const Field& f : kFields) os << f.key << ": " << p.*(f.member) << "\n";
  return os.str();
}

/// Found by ./run optimize kick for type 0 (12 generations x 12 x 2 seeds from a
/// hand-set start, 9.6 min; docs/results/kick.md), rounded; the other types use it.
KickParams long_kick_params(nao::RobotType /*type*/) {
  return KickParams{.shift_s = 0.365,
                    .shift_m = 0.0544,
                    .shift_down_m = -0.017,
                    .lift_s = 0.324,
                    .lift_up_m = 0.0241,
                    .lift_back_m = 0.0687,
                    .swing_s = 0.16,
                    .swing_forward_m = 0.172,
                    .swing_up_m = 0.0835,
                    .contact_up_m = 0.0369,
                    .swing_in_m = 0.0128,
                    .swing_toe_deg = 1.58,
                    .lean_deg = -0.53,
                    .retract_s = 0.198,
                    .lower_s = 0.231,
                    .unshift_s = 0.407,
                    .ball_forward_m = 0.134,
                    .ball_in_m = -0.0189};
}

double pass_swing_s(nao::RobotType /*type*/, double distance_m) {
  const auto& t = kPassTable;
  if (distance_m >= t.front().distance_m) return t.front().swing_s;
  if (distance_m <= t.back().distance_m) return t.back().swing_s;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const PassPoint a = t[i], b = t[i + 1];  // distances fall as the swing slows
    if (distance_m <= a.distance_m && distance_m >= b.distance_m) {
      const double s = (distance_m - a.distance_m) / (b.distance_m - a.distance_m);
      return a.swing_s + s * (b.swing_s - a.swing_s);
    }
  }
  return t.back().swing_s;
}

KickParams kick_params_for(nao::RobotType type, const KickRequest& request) {
  KickParams p = long_kick_params(type);
  if (request.distance_m) p.swing_s = pass_swing_s(type, *request.distance_m);
  return p;
}

KeyframeSequence kick_keyframes(nao::RobotType type, KickFoot foot, const KickParams& p) {
  const nao::LegGeometry g = nao::make_leg_geometry(nao::make_robot_model(type));
  const Side kick = foot == KickFoot::kRight ? Side::kRight : Side::kLeft;
  const auto k = static_cast<std::size_t>(nao::side_index(kick));
  const double out_y = kick == Side::kRight ? -1.0 : 1.0;  // body y toward the kicking side
  // Leaning forward by lean_deg pitches every sole toes-up in body axes about the torso centre.
  const Eigen::Isometry3d lean(Eigen::AngleAxisd(-p.lean_deg * kDeg, Eigen::Vector3d::UnitY()));
  std::array<Eigen::Isometry3d, 2> shifted = stand_soles(g);
  for (auto& sole : shifted)
    sole = lean * moved(sole, Eigen::Vector3d(0, out_y * p.shift_m, p.shift_down_m));
  const auto with_kick = [&](const Eigen::Vector3d& d_m, double toe_up_rad) {
    std::array<Eigen::Isometry3d, 2> soles = shifted;
    soles[k] = moved(shifted[k], d_m, toe_up_rad);
    return soles;
  };
  KeyframeSequence s;
  s.push_back(ik_frame(g, p.shift_s, shifted));
  const Eigen::Vector3d lift(-p.lift_back_m, 0, p.lift_up_m);
  s.push_back(ik_frame(g, p.lift_s, with_kick(lift, 0.0)));
  const Eigen::Vector3d end(p.swing_forward_m, -out_y * p.swing_in_m, p.swing_up_m);
  const int samples = swing_samples(p);
  for (int i = 1; i <= samples; ++i) {
    const double u = static_cast<double>(i) / samples;
    const double along = 0.5 - 0.5 * std::cos(std::numbers::pi * u);  // fastest at u = 1/2
    Eigen::Vector3d d = lift + along * (end - lift);
    // Lowest half way: a parabola in `along` from each end down to contact_up_m.
    const double from_mid = 2.0 * along - 1.0;
    const double end_z = from_mid < 0 ? lift.z() : end.z();
    d.z() = p.contact_up_m + (end_z - p.contact_up_m) * from_mid * from_mid;
    s.push_back(ik_frame(g, p.swing_s / samples, with_kick(d, along * p.swing_toe_deg * kDeg)));
  }
  s.push_back(ik_frame(g, p.retract_s, with_kick({0, 0, p.lift_up_m}, 0.0)));
  s.push_back(ik_frame(g, p.lower_s, shifted));
  s.push_back(stand_frame(p.unshift_s));
  return s;
}

Eigen::Vector2d kick_ball_position_m(nao::RobotType type, KickFoot foot, const KickParams& p) {
  const nao::LegGeometry g = nao::make_leg_geometry(nao::make_robot_model(type));
  const Side kick = foot == KickFoot::kRight ? Side::kRight : Side::kLeft;
  const Eigen::Vector3d sole =
      stand_soles(g)[static_cast<std::size_t>(nao::side_index(kick))].translation();
  const double in_y = kick == Side::kRight ? 1.0 : -1.0;
  return {sole.x() + p.ball_forward_m, sole.y() + in_y * p.ball_in_m};
}

}  // namespace rc3d::agent
