// A NAO in the ODE world, built as SimSpark's scene files build it (nao-model.md §2-§5,
// rsg_numbers.hpp): bodies, colliders and hinge joints in the stock server's creation
// order, every number through its float interface; and its removal.

#include "rc3d/sim/world.hpp"

#include "conversions.hpp"
#include "float_emulation.hpp"
#include "world_impl.hpp"

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/perception.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <utility>

namespace rc3d::sim {
namespace {

using detail::as_float;
using detail::kCreationOrder;
using detail::Robot;
using Eigen::Vector3d;
using nao::BodyId;
using nao::JointId;

/// The real server's joint creation order (the bodies' order, each joint with its child).
constexpr std::array<JointId, nao::kJointCount> kJointCreationOrder{
    JointId::kHeadYaw,    JointId::kHeadPitch,    JointId::kRShoulderPitch, JointId::kRShoulderRoll,
    JointId::kRElbowYaw,  JointId::kRElbowRoll,   JointId::kLShoulderPitch, JointId::kLShoulderRoll,
    JointId::kLElbowYaw,  JointId::kLElbowRoll,   JointId::kRHipYawPitch,   JointId::kRHipRoll,
    JointId::kRHipPitch,  JointId::kRKneePitch,   JointId::kRAnklePitch,    JointId::kRAnkleRoll,
    JointId::kRToePitch,  JointId::kLHipYawPitch, JointId::kLHipRoll,       JointId::kLHipPitch,
    JointId::kLKneePitch, JointId::kLAnklePitch,  JointId::kLAnkleRoll,     JointId::kLToePitch};

/// FootSensor index of a body, or -1.
int sensor_of(BodyId body) {
  switch (body) {
    case BodyId::kLFoot:
      return static_cast<int>(parser::FootSensor::kLeftFoot);
    case BodyId::kRFoot:
      return static_cast<int>(parser::FootSensor::kRightFoot);
    case BodyId::kLToe:
      return static_cast<int>(parser::FootSensor::kLeftToe);
    case BodyId::kRToe:
      return static_cast<int>(parser::FootSensor::kRightToe);
    default:
      return -1;
  }
}

/// Every body of the robot's type with its mass, its position and (if it has one) its
/// collider in the robot's space, in the real server's creation order.
void create_bodies(dWorldID world, Robot& r) {
  const nao::RobotModel& m = r.model;
  const RsgRobot& rsg = r.rsg;
  for (BodyId id : kCreationOrder) {
    if (!m.has(id)) continue;
    const nao::BodySpec& spec = m.body(id);
    const auto i = static_cast<std::size_t>(nao::index(id));
    const double mass_kg = as_float(rsg.mass_kg[i]);
    const Vector3d size_m(as_float(rsg.size_m[i].x()), as_float(rsg.size_m[i].y()),
                          as_float(rsg.size_m[i].z()));
    dBodyID b = dBodyCreate(world);
    dMass mass;
    dGeomID g = nullptr;
    switch (spec.shape) {
      case nao::Shape::kBox:
        dMassSetBoxTotal(&mass, mass_kg, size_m.x(), size_m.y(), size_m.z());
        if (spec.has_collider) g = dCreateBox(r.space, size_m.x(), size_m.y(), size_m.z());
        break;
      case nao::Shape::kSphere:
        dMassSetSphereTotal(&mass, mass_kg, size_m.x());
        if (spec.has_collider) g = dCreateSphere(r.space, size_m.x());
        break;
      case nao::Shape::kCapsule:
        dMassSetCapsuleTotal(&mass, mass_kg, 3, size_m.x(), size_m.y());
        if (spec.has_collider) g = dCreateCapsule(r.space, size_m.x(), size_m.y());
        break;
    }
    dBodySetMass(b, &mass);
    // A float Transform holds the rsg's position text.
    const Vector3d& p = rsg.position_m[i];
    dBodySetPosition(b, as_float(p.x()), as_float(p.y()), as_float(p.z()));
    r.bodies[i] = b;
    if (g != nullptr) {
      dGeomSetBody(g, b);
      r.tags[i] = detail::GeomTag{detail::GeomKind::kRobot, &nao::kNaoSurface, &r, sensor_of(id)};
      dGeomSetData(g, &r.tags[i]);
      r.geoms[i] = g;
    }
  }
}

/// Every hinge of the robot's type (anchor, axis, stops and motor as hingejoint.rsg
/// sets them), at rest, in the real server's creation order.
void create_joints(dWorldID world, Robot& r) {
  const nao::RobotModel& m = r.model;
  const RsgRobot& rsg = r.rsg;
  for (JointId id : kJointCreationOrder) {
    if (!m.has(id)) continue;
    const nao::JointSpec& spec = m.joint(id);
    const auto i = static_cast<std::size_t>(nao::index(id));
    dJointID j = dJointCreateHinge(world, nullptr);
    dJointAttach(j, r.body(spec.child), r.body(spec.parent));
    const Vector3d a = detail::float_anchor(
        rsg.position_m[static_cast<std::size_t>(nao::index(spec.child))], rsg.anchor_local_m[i]);
    dJointSetHingeAnchor(j, a.x(), a.y(), a.z());
    const Vector3d axis = detail::rsg_axis(spec.axis_torso);
    dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
    // hingejoint.rsg: setLowStopDeg / setHighStopDeg and the motor parameters, in float.
    dJointSetHingeParam(j, dParamLoStop, detail::deg_to_rad_float(spec.names.min_deg));
    dJointSetHingeParam(j, dParamHiStop, detail::deg_to_rad_float(spec.names.max_deg));
    using H = nao::HingeMotor;
    dJointSetHingeParam(j, dParamFMax, as_float(H::kMaxTorque_Nm));
    dJointSetHingeParam(j, dParamCFM, as_float(H::kCfm));
    dJointSetHingeParam(j, dParamStopCFM, as_float(H::kStopCfm));
    dJointSetHingeParam(j, dParamStopERP, as_float(H::kStopErp));
    dJointSetHingeParam(j, dParamFudgeFactor, as_float(H::kFudgeFactor));
    dJointSetHingeParam(j, dParamBounce, as_float(H::kBounce));
    dJointSetHingeParam(j, dParamVel, 0.0);
    r.joints[i] = j;
  }
}

}  // namespace

void World::Impl::build_robot(Robot& r) {
  r.rsg = rsg_robot(r.model);
  r.space = dHashSpaceCreate(space);
  dSpaceSetCleanup(r.space, 0);
  create_bodies(world, r);
  create_joints(world, r);
}

void World::Impl::destroy_robot(Robot& r) {
  // Contact joints of the last step may reference the bodies: empty them first.
  empty_contacts();
  for (dJointID& j : r.joints)
    if (j != nullptr) {
      dJointDestroy(j);
      j = nullptr;
    }
  for (dGeomID& g : r.geoms)
    if (g != nullptr) {
      dGeomDestroy(g);
      g = nullptr;
    }
  for (dBodyID& b : r.bodies)
    if (b != nullptr) {
      dBodyDestroy(b);
      b = nullptr;
    }
  if (r.space != nullptr) dSpaceDestroy(r.space);
  r.space = nullptr;
}

// ---------------------------------------------------------------------------------

RobotId World::add_robot(nao::RobotType type) {
  auto r = std::make_unique<Robot>();
  r->id = RobotId{impl_->next_id++};
  r->model = nao::make_robot_model(type);
  // Per-robot generator: the draws of one robot do not depend on the others.
  std::seed_seq seq{static_cast<std::uint32_t>(impl_->params.seed),
                    static_cast<std::uint32_t>(impl_->params.seed >> 32), r->id.value};
  r->rng.seed(seq);
  if (impl_->params.vision_noise) {
    const double c = nao::VisionSpec::kCalibrationError_m;
    std::uniform_real_distribution<double> u(-c, c);
    const double cx = u(r->rng), cy = u(r->rng), cz = u(r->rng);
    r->calibration_m = Vector3d(cx, cy, cz);
  }
  impl_->build_robot(*r);
  impl_->sync_scene_graph(*r);  // the rsg's Transforms hold the creation pose
  r->added_at_step = impl_->steps;
  const RobotId id = r->id;
  impl_->robots.push_back(std::move(r));
  return id;
}

bool World::remove_robot(RobotId id) {
  auto& v = impl_->robots;
  auto it = std::find_if(v.begin(), v.end(), [id](const auto& r) { return r->id == id; });
  if (it == v.end()) return false;
  impl_->destroy_robot(**it);
  v.erase(it);
  return true;
}

}  // namespace rc3d::sim
