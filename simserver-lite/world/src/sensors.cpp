// The body perceptors (protocol.md §5.4-§5.7) as SimSpark computes them, in salt's
// float arithmetic: gyro, accelerometer, joint angles and foot pressure (FRP); and
// World::perceive, which hands them out with vision (vision.cpp).

#include "rc3d/sim/world.hpp"

#include "conversions.hpp"
#include "float_emulation.hpp"
#include "world_impl.hpp"

#include "rc3d/parser/perception.hpp"

#include <ode/ode.h>

#include <array>
#include <cmath>
#include <optional>

namespace rc3d::sim {
namespace {

using detail::float_vector;
using detail::FrpState;
using detail::SaltInverse;
using detail::to_parser;
using nao::BodyId;
using nao::JointId;

/// The body of each FootSensor (parser::FootSensor order).
constexpr std::array<BodyId, parser::kFootSensorCount> kSensorBody{BodyId::kLFoot, BodyId::kRFoot,
                                                                   BodyId::kLToe, BodyId::kRToe};

/// SimSpark's GyroRatePerceptor: invRot · ω in float.
parser::Vec3 gyro_rate_radps(dBodyID torso) {
  return to_parser(
      SaltInverse::of_rotation(torso).transform(float_vector(dBodyGetAngularVel(torso))));
}

/// The rest of ForceResistancePerceptor::Percept: the foot's scene-graph matrix
/// (its pose after the step, in float) inverted; centre = inv · (Σ pos·|f| / Σ |f|),
/// force = inv.Rotate(Σ f).
void frp_in_foot_frame(dBodyID foot, FrpState& s) {
  const SaltInverse inv(foot, float_vector(dBodyGetPosition(foot)));
  std::array<float, 3> centre{};
  for (std::size_t k = 0; k < 3; ++k) centre[k] = s.sum_weighted_point_world[k] / s.sum_force_norm;
  const std::array<float, 3> c = inv.transform(centre);
  const std::array<float, 3> f = inv.rotate(s.sum_force_world);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    s.point_foot[e] = c[i];
    s.force_foot[e] = f[i];
    s.force_world[e] = s.sum_force_world[i];
  }
}

/// Every field of See emptied: a vision cycle fills them, any other leaves them so.
void clear_vision(parser::Vision& v) {
  for (auto& lm : v.landmarks) lm.reset();
  v.players.clear();
  v.lines.clear();
  v.dropped_lines = 0;
  v.players_before_landmarks = 0;
  v.my_pos_m.reset();
  v.my_orien_rad.reset();
  v.ball_pos_m.reset();
}

}  // namespace

void World::Impl::sample_accelerometer(Robot& r) {
  // Accelerometer::PrePhysicsUpdateInternal in salt's float Vector3f:
  // acc = (v − v_last) / 0.02f − g (the world's float gravity), then invRot · acc.
  dBodyID torso = r.body(BodyId::kTorso);
  const std::array<float, 3> v = float_vector(dBodyGetLinearVel(torso));
  const std::array<float, 3> g{0.0f, 0.0f, static_cast<float>(nao::WorldSettings::kGravityZ_mps2)};
  const auto dt = static_cast<float>(kStep_s);
  std::array<float, 3> a{};
  for (std::size_t k = 0; k < 3; ++k) {
    const volatile float rate = (v[k] - r.v_prev_torso[k]) / dt;
    a[k] = rate - g[k];
  }
  r.v_prev_torso = v;
  r.acc_torso = to_parser(SaltInverse::of_rotation(torso).transform(a));
}

void World::Impl::read_foot_pressure() {
  for (auto& r : robots)
    for (FrpState& f : r->frp) {
      f.contact = false;
      f.sum_force_world = {};
      f.sum_weighted_point_world = {};
      f.sum_force_norm = 0;
    }
  // ForceResistancePerceptor keeps its contacts with push_front and sums them
  // newest first, in salt's float Vector3f: force += f1, |f1| = sqrt(x² + y² + z²),
  // centre += pos · |f1|.
  for (auto c = sensor_contacts.rbegin(); c != sensor_contacts.rend(); ++c) {
    FrpState& s = c->robot->frp[static_cast<std::size_t>(c->sensor)];
    s.contact = true;
    const std::array<float, 3> f = float_vector(c->feedback->f1);
    const float square = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
    const auto length = static_cast<float>(std::sqrt(square));
    for (std::size_t k = 0; k < 3; ++k) {
      s.sum_force_world[k] += f[k];
      s.sum_weighted_point_world[k] +=
          static_cast<float>(c->p_world[static_cast<Eigen::Index>(k)]) * length;
    }
    s.sum_force_norm += length;
  }
  for (auto& r : robots)
    for (std::size_t i = 0; i < r->frp.size(); ++i) {
      FrpState& s = r->frp[i];
      if (!s.contact) {
        // SimSpark forgets the last reading when a step has no contact.
        s.point_foot.setZero();
        s.force_foot.setZero();
        s.force_world.setZero();
        s.has_value = false;
        continue;
      }
      if (s.sum_force_norm == 0) continue;  // contacts, zero force (asleep): keep last (§5.7)
      frp_in_foot_frame(r->body(kSensorBody[i]), s);
      s.has_value = true;
    }
}

void World::perceive(RobotId id, bool vision_cycle, parser::Perception& out) {
  Impl::Robot& r = impl_->get(id);
  dBodyID torso = r.body(BodyId::kTorso);
  out.gyro_radps = gyro_rate_radps(torso);
  out.acc_mps2 = r.acc_torso;
  for (int i = 0; i < nao::kJointCount; ++i) {
    const JointId j = nao::joint_at(i);
    out.joint_angle_rad[static_cast<std::size_t>(i)] =
        r.model.has(j) ? std::optional<double>(dJointGetHingeAngle(r.joint(j))) : std::nullopt;
  }
  for (std::size_t i = 0; i < r.frp.size(); ++i) {
    const FrpState& s = r.frp[i];
    if (s.contact && r.model.has(kSensorBody[i]))
      out.foot_pressure[i] =
          parser::ForceResistance{to_parser(s.point_foot), to_parser(s.force_foot)};
    else
      out.foot_pressure[i].reset();
  }
  out.has_vision = vision_cycle;
  clear_vision(out.vision);
  if (vision_cycle) impl_->see(r, out.vision);
}

}  // namespace rc3d::sim
