// Moves from outside the physics (protocol.md §6.2, §10.4): init and beam
// (SoccerBase::MoveAndRotateAgent), the trainer's and the referee's translations
// (MoveAgent), pushes and ball moves (MoveBall), each in the stock server's float
// arithmetic and with its timing against the accelerometer and the scene graph.

#include "rc3d/sim/placement.hpp"
#include "rc3d/sim/world.hpp"

#include "conversions.hpp"
#include "float_emulation.hpp"
#include "world_impl.hpp"

#include "rc3d/nao/world.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <numbers>

namespace rc3d::sim {
namespace {

using detail::as_float;
using detail::kCreationOrder;
using detail::to_eigen;
using Eigen::Vector3d;
using nao::BodyId;

constexpr double kPi = std::numbers::pi;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kDegToRad = kPi / 180.0;

bool all_finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

double world_yaw_from_beam(double rot_deg, TeamSide side) {
  const double yaw = rot_deg * kDegToRad;
  return side == TeamSide::kRight ? yaw + kPi : yaw;
}
double world_yaw_from_trainer_move(double rot_deg) {
  return (rot_deg + 90.0) * kDegToRad;
}
double world_yaw_for_side(TeamSide side) {
  return side == TeamSide::kRight ? kPi : 0.0;
}

bool World::place_robot(RobotId id, double x_m, double y_m, double z_m, double yaw_rad,
                        PlacementTiming timing, BodyWake wake) {
  Impl::Robot* r = impl_->find(id);
  if (r == nullptr || !all_finite({x_m, y_m, z_m, yaw_rad})) return false;
  if (timing == PlacementTiming::kAfterAccelerometerSample && !r->acc_sampled_early) {
    impl_->sample_accelerometer(*r);  // the sample of the next step(), taken before the beam
    r->acc_sampled_early = true;
  }
  // SimSpark updates the scene graph in node order before each step: the torso's
  // RigidBody (with its DragController) comes before StaticMeshInitEffector,
  // Accelerometer and BeamEffector inside the AgentAspect of nao.rsg /
  // nao_hetero.rsg; every other body follows the AgentAspect. So the torso's drag
  // of the next step is taken from its velocity before an init or beam zeroes it,
  // the other bodies' drag from the zeroed velocities (stock recording beam_repeat:
  // the torso's yaw rate after each beam, ~1 % of it).
  if (!r->torso_drag_early) {
    detail::add_drag(r->body(BodyId::kTorso), nao::kLinearDrag_Nspm, nao::kAngularDrag_Nmsprad);
    r->torso_drag_early = true;
  }
  // Torso forward (+y) along the heading: R_world_torso = Rz(yaw − π/2), the
  // "angle" of SimSpark (beam or init angle + GameStateAspect::RequestInitOrientation,
  // −90° for the left team).
  const double angle_deg = std::remainder(yaw_rad * kRadToDeg - 90.0, 360.0);
  const detail::SinglePrecisionMove move(r->body(BodyId::kTorso), Vector3d(x_m, y_m, z_m),
                                         angle_deg);
  // MoveAndRotateAgent walks the robot's RigidBody nodes in scene order (the
  // creation order): each move puts the body's geom first in the robot's space.
  for (BodyId body : kCreationOrder) {
    dBodyID b = r->body(body);
    if (b == nullptr) continue;
    move.apply(b);
    dBodySetLinearVel(b, 0, 0, 0);
    dBodySetAngularVel(b, 0, 0, 0);
    if (wake == BodyWake::kWake) dBodyEnable(b);
  }
  // The scene graph shows a placement only from the next step on, which the server
  // always makes before a percept; taking it now lets a caller of perceive() look
  // before stepping. translate_robot (the referee's move after a step) does not.
  impl_->sync_scene_graph(*r);
  return true;
}

bool World::translate_robot(RobotId id, double x_m, double y_m, double z_m, BodyWake wake) {
  Impl::Robot* r = impl_->find(id);
  if (r == nullptr || !all_finite({x_m, y_m, z_m})) return false;
  // SoccerBase::MoveAgent, in salt's float Vector3f: pos + (body − torso), the torso
  // position taken from the scene graph (the AgentAspect's world transform).
  const std::array<float, 3> target{static_cast<float>(x_m), static_cast<float>(y_m),
                                    static_cast<float>(z_m)};
  const Vector3d& torso = r->scene_p_world[static_cast<std::size_t>(nao::index(BodyId::kTorso))];
  const std::array<float, 3> agent{static_cast<float>(torso.x()), static_cast<float>(torso.y()),
                                   static_cast<float>(torso.z())};
  for (BodyId body : kCreationOrder) {
    dBodyID b = r->body(body);
    if (b == nullptr) continue;
    const dReal* c = dBodyGetPosition(b);
    std::array<double, 3> p{};
    for (std::size_t k = 0; k < 3; ++k) {
      const volatile float moved = target[k] + (static_cast<float>(c[k]) - agent[k]);
      p[k] = moved;
    }
    dBodySetPosition(b, p[0], p[1], p[2]);
    dBodySetLinearVel(b, 0, 0, 0);
    dBodySetAngularVel(b, 0, 0, 0);
    if (wake == BodyWake::kWake) dBodyEnable(b);
  }
  return true;
}

bool World::push_robot(RobotId id, const Eigen::Vector3d& impulse_world_ns) {
  Impl::Robot* r = impl_->find(id);
  if (r == nullptr || !impulse_world_ns.allFinite()) return false;
  dBodyID torso = r->body(BodyId::kTorso);
  dMass mass;
  dBodyGetMass(torso, &mass);
  const Vector3d v = to_eigen(dBodyGetLinearVel(torso)) + impulse_world_ns / mass.mass;
  dBodySetLinearVel(torso, v.x(), v.y(), v.z());
  for (dBodyID b : r->bodies)
    if (b != nullptr) dBodyEnable(b);
  return true;
}

bool World::place_ball(const Vector3d& p_world_m, const Vector3d& v_world_mps, SceneGraph scene) {
  if (!p_world_m.allFinite() || !v_world_mps.allFinite()) return false;
  dBodyID b = impl_->ball_body;
  // SoccerBase::MoveBall: salt's float Vector3f.
  dBodySetPosition(b, as_float(p_world_m.x()), as_float(p_world_m.y()), as_float(p_world_m.z()));
  dBodySetLinearVel(b, as_float(v_world_mps.x()), as_float(v_world_mps.y()),
                    as_float(v_world_mps.z()));
  dBodySetAngularVel(b, 0, 0, 0);
  dBodyEnable(b);
  if (scene == SceneGraph::kUpdateNow) impl_->scene_ball_m = to_eigen(dBodyGetPosition(b));
  return true;
}

}  // namespace rc3d::sim
