// What the World tells the game layer, the runner and the monitor about the physics
// (never sent to agents): a robot's ground truth, a body's pose, the ball, and the
// boxes around a robot's colliders that the referee tests.

#include "rc3d/sim/ground_truth.hpp"
#include "rc3d/sim/world.hpp"

#include "conversions.hpp"
#include "world_impl.hpp"

#include "rc3d/parser/perception.hpp"

#include <ode/ode.h>

#include <cassert>
#include <cmath>
#include <utility>

namespace rc3d::sim {
namespace {

using detail::rotation_of;
using detail::to_eigen;
using Eigen::Vector3d;
using nao::BodyId;

/// The box enclosing `box_of(g)` (a geom's lo and hi corners) over a robot's colliders.
template <typename Geoms, typename BoxOf>
Aabb enclose_geoms(const Geoms& geoms, BoxOf box_of) {
  Aabb box;
  bool first = true;
  for (dGeomID g : geoms) {
    if (g == nullptr) continue;
    const auto [lo, hi] = box_of(g);
    box.min_world_m = first ? lo : Vector3d(box.min_world_m.cwiseMin(lo));
    box.max_world_m = first ? hi : Vector3d(box.max_world_m.cwiseMax(hi));
    first = false;
  }
  return box;
}

}  // namespace

GroundTruth World::ground_truth(RobotId id) const {
  const Impl::Robot& r = impl_->get(id);
  GroundTruth gt;
  gt.time_s = time_s();
  dBodyID torso = r.body(BodyId::kTorso);
  gt.torso = Pose{to_eigen(dBodyGetPosition(torso)), rotation_of(torso)};
  gt.v_torso_world_mps = to_eigen(dBodyGetLinearVel(torso));
  Vector3d com = Vector3d::Zero();
  double mass = 0;
  for (int i = 0; i < r.model.body_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    dBodyID b = r.bodies[k];
    if (b == nullptr) continue;
    com += r.model.bodies[k].mass_kg * to_eigen(dBodyGetPosition(b));
    mass += r.model.bodies[k].mass_kg;
  }
  gt.com_world_m = com / mass;
  const Vector3d fwd = gt.torso.R_world_body.col(1);
  gt.yaw_rad = std::atan2(fwd.y(), fwd.x());
  auto foot = [&r](BodyId body, std::size_t sensor) {
    FootTruth f;
    dBodyID b = r.body(body);
    f.pose = Pose{to_eigen(dBodyGetPosition(b)), rotation_of(b)};
    f.in_contact = r.frp[sensor].contact;
    f.force_world_N = f.in_contact ? r.frp[sensor].force_world : Vector3d::Zero();
    return f;
  };
  using S = parser::FootSensor;
  gt.left_foot = foot(BodyId::kLFoot, static_cast<std::size_t>(S::kLeftFoot));
  gt.right_foot = foot(BodyId::kRFoot, static_cast<std::size_t>(S::kRightFoot));
  if (r.model.has(BodyId::kLToe)) {
    gt.left_toe = foot(BodyId::kLToe, static_cast<std::size_t>(S::kLeftToe));
    gt.right_toe = foot(BodyId::kRToe, static_cast<std::size_t>(S::kRightToe));
  }
  gt.ball_world_m = to_eigen(dBodyGetPosition(impl_->ball_body));
  return gt;
}

Vector3d World::scene_position(RobotId id, BodyId body) const {
  const Impl::Robot& r = impl_->get(id);
  assert(r.body(body) != nullptr);
  return r.scene_p_world[static_cast<std::size_t>(nao::index(body))];
}

Pose World::body_pose(RobotId id, BodyId body) const {
  const Impl::Robot& r = impl_->get(id);
  dBodyID b = r.body(body);
  assert(b != nullptr);
  return Pose{to_eigen(dBodyGetPosition(b)), rotation_of(b)};
}

BallTruth World::ball() const {
  return BallTruth{to_eigen(dBodyGetPosition(impl_->ball_body)),
                   to_eigen(dBodyGetLinearVel(impl_->ball_body))};
}

Vector3d World::scene_ball_position() const {
  return impl_->scene_ball_m;
}

Aabb World::robot_bounds(RobotId id) const {
  return enclose_geoms(impl_->get(id).geoms, [](dGeomID g) {
    dReal a[6];
    dGeomGetAABB(g, a);
    return std::pair{Vector3d(a[0], a[2], a[4]), Vector3d(a[1], a[3], a[5])};
  });
}

Aabb World::robot_collider_centres(RobotId id) const {
  return enclose_geoms(impl_->get(id).geoms, [](dGeomID g) {
    const Vector3d c = to_eigen(dGeomGetPosition(g));
    return std::pair{c, c};
  });
}

}  // namespace rc3d::sim
