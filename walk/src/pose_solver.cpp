#include "rc3d/walk/pose_solver.hpp"

#include "rc3d/nao/frames.hpp"

#include <algorithm>
#include <cmath>

namespace rc3d::walk {

using nao::JointId;
using nao::Side;

ParamErrors PoseParams::validate(std::string_view section) const {
  ParamErrors errors;
  check_ranges(*this, section, errors);
  return errors;
}

PoseSolver::PoseSolver(const PoseParams& params, const nao::RobotModel& model)
    : params_(params),
      model_(model),
      legs_(nao::make_leg_geometry(model)),
      torso_height_m_(model.standing_torso_height_m - params.torso_drop_m),
      torso_pitch_rad_(params.torso_pitch_rad) {
  set_fixed_joints();
  reset();
}

void PoseSolver::retune(const PoseParams& params) {
  params_ = params;  // torso height and lean follow in update()
  set_fixed_joints();
}

void PoseSolver::set_fixed_joints() {
  auto set = [this](JointId id, double v) {
    const nao::JointSpec& j = model_.joint(id);
    fixed_q_[static_cast<std::size_t>(nao::index(id))] = std::clamp(v, j.min_rad, j.max_rad);
  };
  set(JointId::kHeadYaw, 0.0);
  set(JointId::kHeadPitch, params_.head_pitch_rad);
  set(JointId::kLShoulderPitch, params_.shoulder_pitch_rad);
  set(JointId::kRShoulderPitch, params_.shoulder_pitch_rad);
  // Mirror convention of nao-model.md §3.1: outward is + on the left, - on the right.
  set(JointId::kLShoulderRoll, params_.shoulder_out_rad);
  set(JointId::kRShoulderRoll, -params_.shoulder_out_rad);
  set(JointId::kLElbowYaw, -params_.elbow_yaw_rad);
  set(JointId::kRElbowYaw, params_.elbow_yaw_rad);
  set(JointId::kLElbowRoll, -params_.elbow_flex_rad);
  set(JointId::kRElbowRoll, params_.elbow_flex_rad);
}

void PoseSolver::reset() {
  Input standing;
  for (Side side : {Side::kLeft, Side::kRight}) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const double x_model = legs_.hip_torso_m[static_cast<std::size_t>(nao::side_index(side))].x();
    T.translation() = Eigen::Vector3d(0.0, -x_model, 0.0);  // walk y = -model x
    standing.T_ground_sole[static_cast<std::size_t>(nao::side_index(side))] = T;
  }
  com_offset_m_ = Eigen::Vector3d::Zero();
  torso_height_m_ = model_.standing_torso_height_m - params_.torso_drop_m;
  torso_pitch_rad_ = params_.torso_pitch_rad;
  solve(standing, 10);
}

PoseSolver::Output PoseSolver::update(const Input& in, double dt_s) {
  const bool finite = in.com_m.allFinite() && std::isfinite(in.torso_yaw_rad) &&
                      std::isfinite(in.balance_roll_rad) && std::isfinite(in.balance_pitch_rad) &&
                      in.T_ground_sole[0].matrix().allFinite() &&
                      in.T_ground_sole[1].matrix().allFinite();
  if (!(std::isfinite(dt_s) && dt_s >= 0.0) || !finite) {
    Output out;
    out.ok = false;
    return out;
  }
  const auto approach = [dt_s](double from, double to, double rate) {
    return from + std::clamp(to - from, -rate * dt_s, rate * dt_s);
  };
  torso_height_m_ = approach(torso_height_m_, model_.standing_torso_height_m - params_.torso_drop_m,
                             kPostureRate_mps);
  torso_pitch_rad_ = approach(torso_pitch_rad_, params_.torso_pitch_rad, kLeanRate_radps);
  return solve(in, params_.com_iterations);
}

PoseSolver::Output PoseSolver::solve(const Input& in, int iterations) {
  Output out;
  out.q_rad = fixed_q_;
  const Eigen::Matrix3d R_yaw =
      Eigen::AngleAxisd(in.torso_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d R_ground_body =
      R_yaw *
      Eigen::AngleAxisd(torso_pitch_rad_, Eigen::Vector3d::UnitY()).toRotationMatrix();
  // Active balance, paper §2.3 eq. (11): the feet rotate about the CoM frame C.
  const Eigen::Matrix3d R_corr_t =
      nao::tilt_rotation(in.balance_roll_rad, in.balance_pitch_rad).transpose();
  for (int it = 0; it < iterations; ++it) {
    const Eigen::Vector3d p_torso(in.com_m.x() - com_offset_m_.x(),
                                  in.com_m.y() - com_offset_m_.y(), torso_height_m_);
    Eigen::Isometry3d T_ground_body = Eigen::Isometry3d::Identity();
    T_ground_body.linear() = R_ground_body;
    T_ground_body.translation() = p_torso;
    Eigen::Isometry3d T_ground_com = Eigen::Isometry3d::Identity();
    T_ground_com.linear() = R_yaw;
    T_ground_com.translation() = p_torso + com_offset_m_;
    Eigen::Isometry3d balance = Eigen::Isometry3d::Identity();
    balance.linear() = R_corr_t;
    const Eigen::Isometry3d T_body_ground = T_ground_body.inverse();
    const Eigen::Isometry3d about_com = T_ground_com * balance * T_ground_com.inverse();
    for (Side side : {Side::kLeft, Side::kRight}) {
      const std::size_t si = static_cast<std::size_t>(nao::side_index(side));
      const Eigen::Isometry3d T_body_sole = T_body_ground * about_com * in.T_ground_sole[si];
      out.ik[si] = nao::leg_ik(legs_, side, nao::to_model(T_body_sole));
      nao::set_leg_angles(out.q_rad, side, out.ik[si].angles);
    }
    const Eigen::Vector3d offset = R_ground_body * nao::to_walk(nao::com_torso(model_, out.q_rad));
    out.T_ground_body = T_ground_body;
    out.com_m = p_torso + offset;
    com_offset_m_ = offset;
  }
  out.ok = true;
  return out;
}

}  // namespace rc3d::walk
