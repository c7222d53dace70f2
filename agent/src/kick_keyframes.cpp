// The kick keyframes (kick_keyframes.hpp): sole poses in body axes -> leg IK ->
// joint targets of a KeyframeSequence.
#include "rc3d/agent/kick_keyframes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "kick_poses.hpp"

namespace rc3d::agent {
namespace {

using nao::Side;
using namespace kick_poses;

constexpr std::array kFields{
    Field<KickParams>{"shift_s", &KickParams::shift_s, Unit::kDuration},
    Field<KickParams>{"shift_m", &KickParams::shift_m, Unit::kLength},
    Field<KickParams>{"shift_down_m", &KickParams::shift_down_m, Unit::kLength},
    Field<KickParams>{"lift_s", &KickParams::lift_s, Unit::kDuration},
    Field<KickParams>{"lift_up_m", &KickParams::lift_up_m, Unit::kLength},
    Field<KickParams>{"lift_back_m", &KickParams::lift_back_m, Unit::kLength},
    Field<KickParams>{"swing_s", &KickParams::swing_s, Unit::kDuration},
    Field<KickParams>{"swing_forward_m", &KickParams::swing_forward_m, Unit::kLength},
    Field<KickParams>{"swing_up_m", &KickParams::swing_up_m, Unit::kLength},
    Field<KickParams>{"contact_up_m", &KickParams::contact_up_m, Unit::kLength},
    Field<KickParams>{"swing_in_m", &KickParams::swing_in_m, Unit::kLength},
    Field<KickParams>{"swing_toe_deg", &KickParams::swing_toe_deg, Unit::kAngle},
    Field<KickParams>{"lean_deg", &KickParams::lean_deg, Unit::kAngle},
    Field<KickParams>{"retract_s", &KickParams::retract_s, Unit::kDuration},
    Field<KickParams>{"lower_s", &KickParams::lower_s, Unit::kDuration},
    Field<KickParams>{"unshift_s", &KickParams::unshift_s, Unit::kDuration},
    Field<KickParams>{"ball_forward_m", &KickParams::ball_forward_m, Unit::kLength},
    Field<KickParams>{"ball_in_m", &KickParams::ball_in_m, Unit::kLength},
};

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
  return parse_fields(text, base, kFields);
}

std::string to_text(const KickParams& p) { return fields_text(p, kFields, ""); }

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

KickShape kick_params_for(nao::RobotType type, const KickRequest& request) {
  if (!request.distance_m || *request.distance_m > kPassMax_m) return lift_kick_params(type);
  KickParams p = long_kick_params(type);
  p.swing_s = pass_swing_s(type, *request.distance_m);
  return p;
}

KeyframeSequence kick_keyframes(nao::RobotType type, KickFoot foot, const KickParams& p) {
  const nao::LegGeometry g = nao::make_leg_geometry(nao::make_robot_model(type));
  const Side kick = foot == KickFoot::kRight ? Side::kRight : Side::kLeft;
  const auto k = static_cast<std::size_t>(nao::side_index(kick));
  const double out_y = kick == Side::kRight ? -1.0 : 1.0;  // body y toward the kicking side
  // Leaning forward by lean_deg pitches every sole toes-up in body axes about the torso centre.
  const Eigen::Isometry3d lean(Eigen::AngleAxisd(-p.lean_deg * kDeg, Eigen::Vector3d::UnitY()));
  SolePair shifted = shifted_soles(g, kick, p.shift_m, p.shift_down_m);
  for (auto& sole : shifted) sole = lean * sole;
  const auto with_kick = [&](const Eigen::Vector3d& d_m, double toe_up_rad) {
    SolePair soles = shifted;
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
  return ball_spot_m(type, foot, p.ball_forward_m, p.ball_in_m);
}

KeyframeSequence kick_keyframes(nao::RobotType type, KickFoot foot, const KickShape& shape) {
  return std::visit([&](const auto& p) { return kick_keyframes(type, foot, p); }, shape);
}

Eigen::Vector2d kick_ball_position_m(nao::RobotType type, KickFoot foot, const KickShape& shape) {
  return std::visit([&](const auto& p) { return kick_ball_position_m(type, foot, p); }, shape);
}

std::variant<KickShape, KickParamsError> parse_kick_shape(std::string_view text) {
  // The shape key picks the struct; without it the text is the IK kick's.
  const std::string_view shape = last_value(text, "shape").value_or("ik");
  if (shape != "lift" && shape != "ik")
    return KickParamsError{0, "shape: '" + std::string(shape) + "' is neither ik nor lift"};
  const bool lift = shape == "lift";
  if (lift) {
    auto r = parse_lift_kick_params(text, LiftKickParams{});
    if (auto* e = std::get_if<KickParamsError>(&r)) return *e;
    return KickShape{std::get<LiftKickParams>(r)};
  }
  auto r = parse_kick_params(text, KickParams{});
  if (auto* e = std::get_if<KickParamsError>(&r)) return *e;
  return KickShape{std::get<KickParams>(r)};
}

}  // namespace rc3d::agent
