// The referee's self-collision check (nao-model.md §6.4; not physics): SimSpark's
// BoxCollider test in float between the box colliders of one robot, and the effectors
// the game layer freezes while two boxes collide.

#include "rc3d/sim/self_collision.hpp"
#include "rc3d/sim/world.hpp"

#include "conversions.hpp"
#include "world_impl.hpp"

#include <ode/ode.h>

#include <array>
#include <cmath>
#include <vector>

namespace rc3d::sim {
namespace {

using nao::BodyId;
using nao::JointId;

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

std::vector<SelfCollision> World::self_collisions(RobotId id, double tolerance_m) const {
  const Impl::Robot& r = impl_->get(id);
  std::vector<BodyId> boxes(kRefereeBoxes.begin(), kRefereeBoxes.end());
  if (r.model.has(BodyId::kLToe)) {
    boxes.push_back(BodyId::kLToe);
    boxes.push_back(BodyId::kRToe);
  }
  auto obb = [&r](BodyId b) {
    dBodyID body = r.body(b);
    const Eigen::Vector3f size = r.model.body(b).size_m.cast<float>();
    return RefereeBox{detail::to_eigen(dBodyGetPosition(body)).cast<float>(),
                      detail::rotation_of(body).cast<float>(), size * 0.5f};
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

}  // namespace rc3d::sim
