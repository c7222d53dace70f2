#include "rc3d/agent/world_model.hpp"

namespace rc3d::agent {
namespace {
Eigen::Vector3d eigen(const parser::Vec3& v) {
  return {v.x, v.y, v.z};
}
}  // namespace

WorldModel::WorldModel(const Params& params)
    : params_(params), filter_(params.orientation), fall_(params.fall) {
  reset();
}

void WorldModel::reset(double yaw_rad) {
  filter_.reset(yaw_rad);
  fall_.reset();
  state_ = WorldState{};
  state_.trunk = filter_.output();
}

const WorldState& WorldModel::update(const parser::Perception& p, double dt_s) {
  WorldState& s = state_;
  ++s.cycles;
  if (p.time_s) s.server_time_s = *p.time_s;

  if (p.game_state) {
    const parser::GameState& gs = *p.game_state;
    if (gs.unum) s.game.unum = gs.unum;
    if (gs.team) s.game.side = gs.team;
    s.game.play_mode = gs.play_mode;
    s.game.game_time_s = gs.game_time_s;
    s.game.score_left = gs.score_left;
    s.game.score_right = gs.score_right;
  }

  OrientationFilter::Input imu;
  if (p.gyro_radps) imu.gyro_radps = s.gyro_radps = eigen(*p.gyro_radps);
  if (p.acc_mps2) imu.acc_mps2 = s.acc_mps2 = eigen(*p.acc_mps2);
  s.trunk = filter_.update(imu, dt_s);
  s.fall = fall_.update({s.trunk.tilt_rad, s.acc_mps2}, dt_s);

  for (std::size_t i = 0; i < s.joint_angle_rad.size(); ++i) {
    if (p.joint_angle_rad[i]) {
      s.joint_angle_rad[i] = *p.joint_angle_rad[i];
      s.joint_seen[i] = true;
    }
  }

  for (std::size_t i = 0; i < s.feet.size(); ++i) {
    FootContact& foot = s.feet[i];
    if (const auto& frp = p.foot_pressure[i]) {
      foot.force_n = eigen(frp->force_n);
      foot.point_m = eigen(frp->point_m);
      foot.in_contact = foot.force_n.z() > params_.contact_force_n;
    } else {
      foot = FootContact{};
    }
  }

  if (p.has_vision && p.vision.my_pos_m) {
    Pose2 pose;
    pose.x_m = p.vision.my_pos_m->x;
    pose.y_m = p.vision.my_pos_m->y;
    pose.yaw_rad = p.vision.my_orien_rad.value_or(s.trunk.yaw_rad);
    s.vision_pose = pose;
    s.vision_pose_time_s = s.server_time_s;
  }
  return s;
}

}  // namespace rc3d::agent
