// Contacts (nao-model.md §6): the collision pass over SimSpark's hash spaces, the
// surface of each colliding pair, the contact joints with the feedback that foot
// pressure reads, and the robots that touched the ball.

#include "rc3d/sim/contact.hpp"

#include "conversions.hpp"
#include "float_emulation.hpp"
#include "world_impl.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace rc3d::sim {
namespace {

using detail::as_float;
using detail::GeomKind;
using detail::GeomTag;

/// ODE contact parameters of a mixed pair surface.
dSurfaceParameters to_ode(const nao::SurfaceSpec& m) {
  dSurfaceParameters s{};
  s.mode = 0;
  s.mu = std::isinf(m.mu) ? dInfinity : as_float(m.mu);
  if (m.bounce) {
    s.mode |= dContactBounce;
    s.bounce = as_float(m.bounce_value);
    s.bounce_vel = as_float(m.bounce_min_vel_mps);
  }
  if (m.soft_erp) {
    s.mode |= dContactSoftERP;
    s.soft_erp = as_float(m.soft_erp_value);
  }
  if (m.soft_cfm) {
    s.mode |= dContactSoftCFM;
    s.soft_cfm = as_float(m.soft_cfm_value);
  }
  if (m.slip) {
    s.mode |= dContactSlip1 | dContactSlip2;
    s.slip1 = as_float(m.slip_value);
    s.slip2 = as_float(m.slip_value);
  }
  return s;
}

}  // namespace

nao::SurfaceSpec mix_surfaces(const nao::SurfaceSpec& a, const nao::SurfaceSpec& b) {
  // ContactJointHandlerImp::MixValues: float arguments, the mean in float.
  auto mix = [](bool on_a, double va, bool on_b, double vb) -> double {
    if (on_a && on_b) {
      const volatile float mean = (static_cast<float>(va) + static_cast<float>(vb)) / 2.0f;
      return mean;
    }
    return as_float(on_a ? va : vb);
  };
  nao::SurfaceSpec m;
  m.bounce = a.bounce || b.bounce;
  m.bounce_value = m.bounce ? mix(a.bounce, a.bounce_value, b.bounce, b.bounce_value) : 0;
  m.bounce_min_vel_mps =
      m.bounce ? mix(a.bounce, a.bounce_min_vel_mps, b.bounce, b.bounce_min_vel_mps) : 0;
  m.soft_erp = a.soft_erp || b.soft_erp;
  m.soft_erp_value =
      m.soft_erp ? mix(a.soft_erp, a.soft_erp_value, b.soft_erp, b.soft_erp_value) : 0;
  m.soft_cfm = a.soft_cfm || b.soft_cfm;
  m.soft_cfm_value =
      m.soft_cfm ? mix(a.soft_cfm, a.soft_cfm_value, b.soft_cfm, b.soft_cfm_value) : 0;
  m.slip = a.slip || b.slip;
  m.slip_value = m.slip ? mix(a.slip, a.slip_value, b.slip, b.slip_value) : 0;
  // mu1/2 + mu2/2 as SimSpark writes it; ∞ stays ∞ (ODE dInfinity).
  m.mu = a.mu * 0.5 + b.mu * 0.5;
  return m;
}

void World::Impl::near_callback(void* data, dGeomID g1, dGeomID g2) {
  auto* self = static_cast<Impl*>(data);
  if (dGeomIsSpace(g1) || dGeomIsSpace(g2)) {
    // Robot space against anything: every geom of it against the other side,
    // never within the space (no self-collision, nao-model.md §6.1).
    dSpaceCollide2(g1, g2, data, &near_callback);
    return;
  }
  self->collide_pair(g1, g2);
}

void World::Impl::collide_pair(dGeomID g1, dGeomID g2) {
  dBodyID b1 = dGeomGetBody(g1);
  dBodyID b2 = dGeomGetBody(g2);
  if (b1 == nullptr && b2 == nullptr) return;
  if (b1 != nullptr && b2 != nullptr && dAreConnectedExcluding(b1, b2, dJointTypeContact)) return;
  const auto* t1 = static_cast<const GeomTag*>(dGeomGetData(g1));
  const auto* t2 = static_cast<const GeomTag*>(dGeomGetData(g2));
  std::array<dContactGeom, nao::WorldSettings::kMaxContactsPerPair> cg{};
  const int n = dCollide(g1, g2, static_cast<int>(cg.size()), cg.data(), sizeof(dContactGeom));
  if (n <= 0) return;
  const dSurfaceParameters surface = to_ode(mix_surfaces(*t1->surface, *t2->surface));
  // A robot body against the ball: a touch for the referee (kick-off -> PlayOn).
  for (const auto& [a, b] : {std::pair{t1, t2}, std::pair{t2, t1}}) {
    if (a->kind != GeomKind::kBall || b->kind != GeomKind::kRobot || b->robot == nullptr) continue;
    if (std::find(ball_contacts.begin(), ball_contacts.end(), b->robot->id) == ball_contacts.end())
      ball_contacts.push_back(b->robot->id);
  }
  // Two robots: the referee's touch groups and charging records. Feet and toes carry no
  // AgentCollisionHandler in the stock robot (their FRP sensor index is set).
  const bool robots = t1->kind == GeomKind::kRobot && t2->kind == GeomKind::kRobot &&
                      t1->robot != nullptr && t2->robot != nullptr && t1->robot != t2->robot;
  for (int i = 0; robots && i < n; ++i)
    robot_contacts.push_back({t1->robot->id, t2->robot->id, t1->sensor < 0, t2->sensor < 0,
                              detail::to_eigen(cg[static_cast<std::size_t>(i)].pos)});
  for (int i = 0; i < n; ++i) {
    dContact c{};
    c.surface = surface;
    c.geom = cg[static_cast<std::size_t>(i)];
    dJointID j = dJointCreateContact(world, contacts, &c);
    dJointAttach(j, b1, b2);
    // Joint feedback on foot/toe contacts only (nao-model.md §7), and only when the
    // foot is the pair's first geom: SimSpark calls the first collider's handler
    // (CT_DIRECT) and not the second's (ContactJointHandler is not symmetric), so a
    // foot that comes second, under the ball or another robot's foot, feels nothing
    // (stock recordings ut_kick, beam_half: the ball under a foot gives no FRP).
    if (t1->sensor < 0) continue;
    dJointFeedback& fb = feedback.emplace_back();
    dJointSetFeedback(j, &fb);
    sensor_contacts.push_back({&fb, t1->robot, t1->sensor, detail::to_eigen(c.geom.pos)});
  }
}

void World::Impl::empty_contacts() {
  dJointGroupEmpty(contacts);
  feedback.clear();
  sensor_contacts.clear();
}

}  // namespace rc3d::sim
