// The paper's walk engine (walk/) behind the agent's Motion interface.
#include "rc3d/agent/walk_motion.hpp"

#include <fstream>
#include <iomanip>

#include "rc3d/nao/kinematics.hpp"

namespace rc3d::agent {

WalkMotion::WalkMotion(walk::WalkEngine engine, nao::RobotType type,
                       std::optional<walk::MotionSets> sets)
    : engine_(std::move(engine)), joint_count_(nao::joint_count(type)), sets_(std::move(sets)) {}

void WalkMotion::reset() {
  if (sets_) {
    sets_->reset();
    (void)engine_.set_params(sets_->set(walk::Motion::kBase));  // resets the engine too
  } else {
    engine_.reset();
  }
  standing_ = true;
}

std::string WalkMotion::name() const {
  return sets_ ? "walk engine (Shafii et al., walk/), per-motion sets blended by the walk vector"
               : "walk engine (Shafii et al., walk/)";
}

MotionOutput WalkMotion::update(const MotionInput& in, double dt_s) {
  MotionOutput out;
  if (in.world == nullptr) return out;
  if (sets_) {
    // The walk vector asked for picks the sets, except for a stop while walking:
    // then the one the planner still walks (rate-limited, slowing down), so that
    // a stop from a sprint hands over to the base set, which stops well.
    const walk::WalkCommand basis =
        in.command.is_zero() && !standing_ ? walking_vector_ : in.command;
    const walk::MotionSets::Output blend = sets_->update({basis, standing_}, dt_s);
    // Every set is valid; a blend of them is too (the checks are convex), so a
    // refused blend only keeps the previous one.
    if (blend.changed) (void)engine_.retune(*blend.params);
  }
  const WorldState& w = *in.world;
  walk::MeasuredState m;
  m.joint_angle_rad = w.joint_angle_rad;
  m.joints_valid = true;
  for (int j = 0; j < joint_count_; ++j)
    m.joints_valid &= w.joint_seen[static_cast<std::size_t>(j)];
  m.trunk_roll_rad = w.trunk.roll_rad;
  m.trunk_pitch_rad = w.trunk.pitch_rad;
  m.trunk_valid = w.trunk.initialised;
  // Gyro-integrated heading: drifts slowly, which the engine's heading hold tolerates
  // (it holds the heading relative to the first sample after the reset at PlayOn).
  m.trunk_yaw_rad = w.trunk.yaw_rad;
  m.yaw_valid = w.trunk.initialised;
  m.left_foot_contact = w.foot(parser::FootSensor::kLeftFoot).in_contact;
  m.right_foot_contact = w.foot(parser::FootSensor::kRightFoot).in_contact;

  const walk::WalkEngine::Output r = engine_.update(in.command, m, dt_s);
  standing_ = r.phase == walk::WalkPhase::kStanding || r.phase == walk::WalkPhase::kInitialising;
  walking_vector_ = r.debug.walk_vector;
  for (int j = 0; j < joint_count_; ++j) {
    const auto i = static_cast<std::size_t>(j);
    out.velocity_radps[i] = r.velocity_radps[i];
  }
  const walk::WalkDebug& d = r.debug;
  out.debug.com_m = d.com_m;
  out.debug.zmp_ref_m = d.zmp_ref_m;
  out.debug.zmp_model_m = d.zmp_model_m;
  out.debug.left_foot_m =
      d.T_ground_sole[static_cast<std::size_t>(nao::side_index(nao::Side::kLeft))]
          .translation()
          .head<2>();
  out.debug.right_foot_m =
      d.T_ground_sole[static_cast<std::size_t>(nao::side_index(nao::Side::kRight))]
          .translation()
          .head<2>();
  out.debug.support = r.support == walk::Support::kDouble ? 0
                      : r.support == walk::Support::kLeft ? 1
                                                          : 2;
  out.odometry = d.odometry;
  return out;
}

bool WalkMotion::write_preview_gains(const std::string& path) const {
  std::ofstream f(path);
  if (!f) return false;
  const walk::PreviewGains& g = engine_.gains();
  const double dt = engine_.tick_s();
  f << std::setprecision(10) << "i,t_s,gain\n";
  for (std::size_t j = 0; j < g.G_p.size(); ++j)
    f << j + 1 << ',' << static_cast<double>(j + 1) * dt << ',' << g.G_p[j] << '\n';
  return static_cast<bool>(f);
}

}  // namespace rc3d::agent
