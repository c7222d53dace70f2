// The world as the stock referee sees it (pitch.hpp).
#include "pitch.hpp"

namespace rc3d::sim::referee {

Pitch::Pitch(World& world, const std::vector<AgentEntry>& entries, std::vector<std::string>& log)
    : world_(world), log_(log) {
  for (const AgentEntry& e : entries) {
    ++connected_;
    if (e.robot && world.has_robot(*e.robot)) all_.push_back({*e.robot, e.team, e.unum, e.type});
  }
}

std::vector<Agent> Pitch::team(Team team) const {
  std::vector<Agent> list;
  for (const Agent& a : all_)
    if (a.team == team) list.push_back(a);
  return list;
}

const Agent* Pitch::find(Team team, int unum) const {
  for (const Agent& a : all_)
    if (a.team == team && a.unum == unum) return &a;
  return nullptr;
}

const Agent* Pitch::find(RobotId robot) const {
  for (const Agent& a : all_)
    if (a.robot == robot) return &a;
  return nullptr;
}

salt::Vec3f Pitch::torso_body(const Agent& a) const {
  return to_float(world_.body_pose(a.robot, nao::BodyId::kTorso).p_world_m);
}

salt::Vec3f Pitch::torso_transform(const Agent& a) const {
  return to_float(world_.scene_position(a.robot, nao::BodyId::kTorso));
}

salt::Vec3f Pitch::torso_velocity(const Agent& a) const {
  return to_float(world_.ground_truth(a.robot).v_torso_world_mps);
}

salt::Box2f Pitch::collider_rect(const Agent& a) const {
  // The colliders' current positions already include this update's moves, which is
  // what the stock's scene-graph box translated by (body − transform) gives, up to
  // float rounding.
  const Aabb box = world_.robot_collider_centres(a.robot);
  return salt::Box2f::spanning(to_float(box.min_world_m).xy(), to_float(box.max_world_m).xy());
}

salt::Box3f Pitch::bounding_box(const Agent& a) const {
  const Aabb box = world_.robot_bounds(a.robot);
  salt::Box3f out;
  out.encapsulate(to_float(box.min_world_m));
  out.encapsulate(to_float(box.max_world_m));
  // The torso's selection marker is a StaticMesh in the stock box too (nao_hetero.rsg:
  // a Cylinder of radius 1 and length 1 scaled 0.2 0.2 0.02 under AgentState): the
  // 8 corners of its mesh box, turned with the torso. It is the robot's widest part
  // when upright (±0.2 m around the torso, the arms reach about ±0.14 m).
  const Pose torso = world_.body_pose(a.robot, nao::BodyId::kTorso);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d local((corner & 1) != 0 ? 0.2 : -0.2, (corner & 2) != 0 ? 0.2 : -0.2,
                                (corner & 4) != 0 ? 0.01 : -0.01);
    out.encapsulate(to_float(Eigen::Vector3d(torso.p_world_m + torso.R_world_body * local)));
  }
  return out;
}

void Pitch::move(const Agent& a, salt::Vec3f pos) {
  world_.translate_robot(a.robot, pos.x, pos.y, pos.z, BodyWake::kKeep);
}

salt::Vec3f Pitch::ball_body() const {
  return to_float(world_.ball().p_world_m);
}

salt::Vec3f Pitch::ball_velocity() const {
  return to_float(world_.ball().v_world_mps);
}

void Pitch::move_ball(salt::Vec3f pos) {
  world_.place_ball(Eigen::Vector3d(pos.x, pos.y, pos.z), Eigen::Vector3d::Zero(),
                    SceneGraph::kAtNextStep);
}

}  // namespace rc3d::sim::referee
