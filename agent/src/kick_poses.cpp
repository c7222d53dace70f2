// The kick shapes' shared poses and parameter text (kick_poses.hpp).
#include "kick_poses.hpp"

#include "rc3d/nao/frames.hpp"

namespace rc3d::agent::kick_poses {
namespace {

using nao::Side;

/// The walk's stand (get_up_keyframes.cpp's last pose): hip pitch, knee, ankle pitch.
constexpr double kStandHipDeg = 40, kStandKneeDeg = -80, kStandAnkleDeg = 40;

}  // namespace

SolePair stand_soles(const nao::LegGeometry& g) {
  nao::LegAngles q{};
  q[nao::kLegHipPitch] = kStandHipDeg * kDeg;
  q[nao::kLegKneePitch] = kStandKneeDeg * kDeg;
  q[nao::kLegAnklePitch] = kStandAnkleDeg * kDeg;
  SolePair soles;
  for (const Side side : {Side::kLeft, Side::kRight})
    soles[static_cast<std::size_t>(nao::side_index(side))] = nao::to_walk(nao::leg_fk(g, side, q));
  return soles;
}

Keyframe ik_frame(const nao::LegGeometry& g, double duration_s, const SolePair& soles) {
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

Eigen::Isometry3d moved(const Eigen::Isometry3d& T, const Eigen::Vector3d& d_m,
                        double toe_up_rad) {
  Eigen::Isometry3d out = T;
  out.translation() += d_m;
  out.linear() = Eigen::AngleAxisd(-toe_up_rad, Eigen::Vector3d::UnitY()) * T.linear();
  return out;
}

SolePair shifted_soles(const nao::LegGeometry& g, Side kick, double shift_m, double down_m) {
  const double out_y = kick == Side::kRight ? -1.0 : 1.0;  // body y toward the kicking side
  SolePair soles = stand_soles(g);
  for (auto& sole : soles) sole = moved(sole, Eigen::Vector3d(0, out_y * shift_m, down_m));
  return soles;
}

Eigen::Vector2d ball_spot_m(nao::RobotType type, KickFoot foot, double forward_m, double in_m) {
  const nao::LegGeometry g = nao::make_leg_geometry(nao::make_robot_model(type));
  const Side kick = foot == KickFoot::kRight ? Side::kRight : Side::kLeft;
  const Eigen::Vector3d sole =
      stand_soles(g)[static_cast<std::size_t>(nao::side_index(kick))].translation();
  const double in_y = kick == Side::kRight ? 1.0 : -1.0;
  return {sole.x() + forward_m, sole.y() + in_y * in_m};
}

}  // namespace rc3d::agent::kick_poses
