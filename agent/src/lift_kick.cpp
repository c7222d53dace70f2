// The lifted long kick (LiftKickParams, kick_keyframes.hpp): sole poses in body
// axes -> leg IK -> joint targets of a KeyframeSequence, like the IK kick, with a
// pitched wind-up, a sole pitch at the swing's lowest point (contact), and the
// torso's lean and the support leg's extension growing along the swing.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "kick_poses.hpp"
#include "rc3d/agent/kick_keyframes.hpp"

namespace rc3d::agent {
namespace {

using nao::Side;
using namespace kick_poses;
using P = LiftKickParams;

constexpr std::array kLiftFields{
    Field<P>{"shift_s", &P::shift_s, Unit::kDuration},
    Field<P>{"shift_m", &P::shift_m, Unit::kLength},
    Field<P>{"shift_down_m", &P::shift_down_m, Unit::kLength},
    Field<P>{"windup_s", &P::windup_s, Unit::kDuration},
    Field<P>{"windup_back_m", &P::windup_back_m, Unit::kLength},
    Field<P>{"windup_up_m", &P::windup_up_m, Unit::kLength},
    Field<P>{"windup_toe_deg", &P::windup_toe_deg, Unit::kAngle},
    Field<P>{"swing_s", &P::swing_s, Unit::kDuration},
    Field<P>{"contact_up_m", &P::contact_up_m, Unit::kLength},
    Field<P>{"contact_toe_deg", &P::contact_toe_deg, Unit::kAngle},
    Field<P>{"follow_forward_m", &P::follow_forward_m, Unit::kLength},
    Field<P>{"follow_up_m", &P::follow_up_m, Unit::kLength},
    Field<P>{"follow_toe_deg", &P::follow_toe_deg, Unit::kAngle},
    Field<P>{"swing_in_m", &P::swing_in_m, Unit::kLength},
    Field<P>{"lean_deg", &P::lean_deg, Unit::kAngle},
    Field<P>{"extend_m", &P::extend_m, Unit::kLength},
    Field<P>{"retract_s", &P::retract_s, Unit::kDuration},
    Field<P>{"lower_s", &P::lower_s, Unit::kDuration},
    Field<P>{"unshift_s", &P::unshift_s, Unit::kDuration},
    Field<P>{"ball_forward_m", &P::ball_forward_m, Unit::kLength},
    Field<P>{"ball_in_m", &P::ball_in_m, Unit::kLength},
};

/// The kicking sole at `along` (0 the wind-up, 1 the follow-through) of the swing:
/// its offset from the shifted sole (support sole axes) and its pitch (toes up > 0).
struct SwingPose {
  Eigen::Vector3d d_m;
  double toe_up_rad;
};

SwingPose swing_pose(const P& p, double out_y, double along) {
  const Eigen::Vector3d start(-p.windup_back_m, 0, p.windup_up_m);
  const Eigen::Vector3d end(p.follow_forward_m, -out_y * p.swing_in_m, p.follow_up_m);
  Eigen::Vector3d d = start + along * (end - start);
  // Lowest half way: a parabola in `along` from each end down to contact_up_m.
  const double from_mid = 2.0 * along - 1.0;
  const bool before = from_mid < 0;
  d.z() = p.contact_up_m + ((before ? start.z() : end.z()) - p.contact_up_m) * from_mid * from_mid;
  const double toe_end_deg = before ? p.windup_toe_deg : p.follow_toe_deg;
  const double toe_deg = p.contact_toe_deg + (toe_end_deg - p.contact_toe_deg) * std::abs(from_mid);
  return {d, toe_deg * kDeg};
}

}  // namespace

std::variant<LiftKickParams, KickParamsError> parse_lift_kick_params(std::string_view text,
                                                                     const LiftKickParams& base) {
  return parse_fields(text, base, kLiftFields);
}

std::string to_text(const LiftKickParams& p) { return fields_text(p, kLiftFields, "shape: lift\n"); }

int swing_samples(const LiftKickParams& p) {
  return std::max(2, static_cast<int>(std::lround(p.swing_s / kSwingSample_s)));
}

/// Found by ./run optimize kick for type 0 (docs/results/kick.md), rounded; the
/// other types use it.
LiftKickParams lift_kick_params(nao::RobotType /*type*/) {
  return LiftKickParams{.shift_s = 0.364,
                        .shift_m = 0.066,
                        .shift_down_m = -0.0223,
                        .windup_s = 0.425,
                        .windup_back_m = 0.0622,
                        .windup_up_m = 0.0186,
                        .windup_toe_deg = -17.6,
                        .swing_s = 0.114,
                        .contact_up_m = 0.0322,
                        .contact_toe_deg = -16.9,
                        .follow_forward_m = 0.186,
                        .follow_up_m = 0.0963,
                        .follow_toe_deg = 11.5,
                        .swing_in_m = 0.000638,
                        .lean_deg = -13.6,
                        .extend_m = -0.00465,
                        .retract_s = 0.331,
                        .lower_s = 0.373,
                        .unshift_s = 0.542,
                        .ball_forward_m = 0.124,
                        .ball_in_m = -0.025};
}

KeyframeSequence kick_keyframes(nao::RobotType type, KickFoot foot, const LiftKickParams& p) {
  const nao::LegGeometry g = nao::make_leg_geometry(nao::make_robot_model(type));
  const Side kick = foot == KickFoot::kRight ? Side::kRight : Side::kLeft;
  const auto k = static_cast<std::size_t>(nao::side_index(kick));
  const double out_y = kick == Side::kRight ? -1.0 : 1.0;  // body y toward the kicking side
  const SolePair shifted = shifted_soles(g, kick, p.shift_m, p.shift_down_m);
  // Both soles for the kicking sole at `d_m`, `toe_up_rad`, with the body leaned
  // forward by `lean_rad` (every sole pitched toes-up about the torso centre) and
  // raised by `extend_m` (every sole lower in body axes).
  const auto soles = [&](const Eigen::Vector3d& d_m, double toe_up_rad, double lean_rad,
                         double extend_m) {
    SolePair out = shifted;
    out[k] = moved(shifted[k], d_m, toe_up_rad);
    const Eigen::Isometry3d body =
        Eigen::AngleAxisd(-lean_rad, Eigen::Vector3d::UnitY()) *
        Eigen::Translation3d(0, 0, -extend_m);
    for (auto& sole : out) sole = body * sole;
    return out;
  };
  KeyframeSequence s;
  s.push_back(ik_frame(g, p.shift_s, shifted));
  const SwingPose windup = swing_pose(p, out_y, 0.0);
  s.push_back(ik_frame(g, p.windup_s, soles(windup.d_m, windup.toe_up_rad, 0.0, 0.0)));
  const int samples = swing_samples(p);
  for (int i = 1; i <= samples; ++i) {
    const double u = static_cast<double>(i) / samples;
    const double along = 0.5 - 0.5 * std::cos(std::numbers::pi * u);  // fastest at u = 1/2
    const SwingPose at = swing_pose(p, out_y, along);
    s.push_back(ik_frame(g, p.swing_s / samples,
                         soles(at.d_m, at.toe_up_rad, along * p.lean_deg * kDeg,
                               along * p.extend_m)));
  }
  s.push_back(ik_frame(g, p.retract_s, soles({0, 0, p.windup_up_m}, 0.0, 0.0, 0.0)));
  s.push_back(ik_frame(g, p.lower_s, shifted));
  s.push_back(stand_frame(p.unshift_s));
  return s;
}

Eigen::Vector2d kick_ball_position_m(nao::RobotType type, KickFoot foot,
                                     const LiftKickParams& p) {
  return ball_spot_m(type, foot, p.ball_forward_m, p.ball_in_m);
}

}  // namespace rc3d::agent
