// The self-collision rule (docs/referee.md §4.9; nao-model.md §6.4): two boxes of one
// robot that collide by the stock box test freeze the effectors they name for 1 s, a
// joint may freeze again 3 s after its last freeze, and every freeze is a foul record.
// The freeze times belong to (unum, team), the frozen effectors to the robot, as in the
// stock referee.
#include "referee_impl.hpp"

namespace rc3d::sim::referee {

void Referee::Impl::analyse_self_collisions(Pitch& p, Team team, RefereeOutput& out) {
  if (team == Team::kNone) return;
  const float now = state.time_s();
  const float refreeze_after =
      params.self_collision_joint_frozen_time_s + params.self_collision_joint_thaw_time_s;
  for (const Agent& a : p.team(team)) {
    PlayerRecord& rec = player(a);
    for (const SelfCollision& hit :
         p.world().self_collisions(a.robot, params.self_collisions_tolerance_m)) {
      ++rec.self_collisions;
      if (!params.foul_on_self_collisions) continue;
      std::vector<nao::JointId> joints = self_collision_joints(hit.a, a.type);
      const std::vector<nao::JointId> more = self_collision_joints(hit.b, a.type);
      joints.insert(joints.end(), more.begin(), more.end());
      // The effectors disabled are those of the first agent with this (unum, team).
      const Agent* owner = p.find(a.team, a.unum);
      bool froze = false;
      for (const nao::JointId joint : joints) {
        float& frozen_at = rec.joint_frozen_at_s[static_cast<std::size_t>(nao::index(joint))];
        if (!(now - frozen_at > refreeze_after)) continue;
        froze = true;
        frozen_at = now;
        robot(owner->robot).disabled_joints.set(static_cast<std::size_t>(nao::index(joint)));
      }
      if (!froze) continue;
      add_foul(FoulType::kSelfCollision, a);
      out.freezes.push_back({a.robot, a.team, a.unum, hit.a, hit.b, now});
    }
  }
}

void Referee::Impl::update_self_collisions(Pitch& p, bool reset) {
  if (!params.foul_on_self_collisions) return;
  const float now = state.time_s();
  const float forget_after =
      params.self_collision_joint_frozen_time_s + params.self_collision_joint_thaw_time_s;
  for (const Agent& a : p.all()) {
    PlayerRecord& rec = player(a);
    RobotRecord& robot_rec = robot(a.robot);
    for (std::size_t j = 0; j < rec.joint_frozen_at_s.size(); ++j) {
      float& frozen_at = rec.joint_frozen_at_s[j];
      if (frozen_at < 0) continue;
      if (reset || now - frozen_at >= params.self_collision_joint_frozen_time_s)
        robot_rec.disabled_joints.reset(j);
      if (reset || now - frozen_at >= forget_after) frozen_at = -1000.0f;
    }
  }
}

}  // namespace rc3d::sim::referee
