// The World's lifecycle (the ODE world, the field's static geoms, the ball), its
// registry of robots and the physics step (protocol.md §2.2): drag, accelerometer,
// collision, dWorldStep, foot pressure, scene graph.

#include "rc3d/sim/world.hpp"

#include "conversions.hpp"
#include "float_emulation.hpp"
#include "world_impl.hpp"

#include "rc3d/nao/world.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <utility>

namespace rc3d::sim {

using detail::add_drag;
using detail::as_float;
using detail::to_eigen;
using nao::BodyId;

World::Impl::Impl(WorldParams p) : params(p) {
  dInitODE2(0);
  dAllocateODEDataForThread(dAllocateMaskAll);
  create_ode_world();
  create_static_geoms();
  create_ball();
}

void World::Impl::create_ode_world() {
  world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, as_float(nao::WorldSettings::kGravityZ_mps2));
  dWorldSetCFM(world, as_float(nao::WorldSettings::kCfm));
  dWorldSetContactSurfaceLayer(world, as_float(nao::WorldSettings::kContactSurfaceLayer_m));
  dWorldSetAutoDisableFlag(world, nao::WorldSettings::kAutoDisable ? 1 : 0);
  // SimSpark makes every Space a hash space (SpaceImp::CreateSpace), the scene's
  // top-level one too; its collide visits pairs in another order than a simple
  // space, and that order is the order of the contacts.
  space = dHashSpaceCreate(nullptr);
  dSpaceSetCleanup(space, 0);
  contacts = dJointGroupCreate(0);
  if (params.physics_threads > 1) {
    threading = dThreadingAllocateMultiThreadedImplementation();
    thread_pool = dThreadingAllocateThreadPool(static_cast<unsigned>(params.physics_threads - 1), 0,
                                               dAllocateFlagBasicData, nullptr);
    if (threading != nullptr && thread_pool != nullptr) {
      dThreadingThreadPoolServeMultiThreadedImplementation(thread_pool, threading);
      dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                           threading);
      dWorldSetStepIslandsProcessingMaxThreadCount(world,
                                                   static_cast<unsigned>(params.physics_threads));
    }
  }
}

void World::Impl::create_static_geoms() {
  dGeomID ground = dCreatePlane(space, 0, 0, 1, 0);
  dGeomSetData(ground, &ground_tag);
  static_geoms.push_back(ground);
  auto add_box = [this](const nao::StaticBox& b, double mirror_x) {
    dGeomID g = dCreateBox(space, b.size_m.x, b.size_m.y, b.size_m.z);
    dGeomSetPosition(g, mirror_x * b.centre_m.x, b.centre_m.y, b.centre_m.z);
    dGeomSetData(g, &static_tag);
    static_geoms.push_back(g);
  };
  for (double mirror : {1.0, -1.0})
    for (const auto& b : nao::kLeftGoalBoxes) add_box(b, mirror);
  for (const auto& b : nao::kWalls) add_box(b, 1.0);
}

void World::Impl::create_ball() {
  ball_body = dBodyCreate(world);
  dMass m;
  // ball.rsg through SimSpark's float interface, as the robot's bodies.
  dMassSetSphereTotal(&m, as_float(nao::Ball::kMass_kg), as_float(nao::Ball::kRadius_m));
  dBodySetMass(ball_body, &m);
  dBodySetPosition(ball_body, as_float(nao::Ball::kStart_m.x), as_float(nao::Ball::kStart_m.y),
                   as_float(nao::Ball::kStart_m.z));
  ball_geom = dCreateSphere(space, as_float(nao::Ball::kRadius_m));
  scene_ball_m = to_eigen(dBodyGetPosition(ball_body));
  dGeomSetBody(ball_geom, ball_body);
  dGeomSetData(ball_geom, &ball_tag);
}

World::Impl::~Impl() {
  for (auto& r : robots) destroy_robot(*r);
  robots.clear();
  dJointGroupDestroy(contacts);
  if (threading != nullptr) dThreadingImplementationShutdownProcessing(threading);
  if (thread_pool != nullptr) {
    dThreadingThreadPoolWaitIdleState(thread_pool);
    dThreadingFreeThreadPool(thread_pool);
  }
  dWorldSetStepThreadingImplementation(world, nullptr, nullptr);
  if (threading != nullptr) dThreadingFreeImplementation(threading);
  for (dGeomID g : static_geoms) dGeomDestroy(g);
  dGeomDestroy(ball_geom);
  dSpaceDestroy(space);
  dWorldDestroy(world);
  dCloseODE();
}

void World::Impl::sync_scene_graph() {
  scene_ball_m = to_eigen(dBodyGetPosition(ball_body));
  for (auto& r : robots) sync_scene_graph(*r);
}

void World::Impl::sync_scene_graph(Robot& r) {
  for (std::size_t i = 0; i < r.bodies.size(); ++i)
    if (r.bodies[i] != nullptr) r.scene_p_world[i] = to_eigen(dBodyGetPosition(r.bodies[i]));
  r.scene_R_world_head = detail::rotation_of(r.body(BodyId::kHead));
}

void World::Impl::pre_physics() {
  // Drag (nao-model.md §5.5) on every body, asleep or not, as SimSpark's
  // DragController does (the torso's maybe already, see place_robot).
  for (auto& r : robots) {
    for (dBodyID b : r->bodies) {
      if (b == nullptr || (b == r->body(BodyId::kTorso) && r->torso_drag_early)) continue;
      add_drag(b, nao::kLinearDrag_Nspm, nao::kAngularDrag_Nmsprad);
    }
    r->torso_drag_early = false;
  }
  add_drag(ball_body, nao::kBallLinearDrag_Nspm, nao::kBallAngularDrag_Nmsprad);

  // Accelerometer (protocol.md §5.5): a = R⁻¹((v_now − v_prev)/dt − g), sampled now.
  for (auto& r : robots) {
    if (r->acc_sampled_early) {
      r->acc_sampled_early = false;
      continue;
    }
    sample_accelerometer(*r);
  }
}

void World::Impl::post_physics() {
  read_foot_pressure();
  empty_contacts();
}

// ---------------------------------------------------------------------------------

World::World(WorldParams params) : impl_(std::make_unique<Impl>(params)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
const WorldParams& World::params() const {
  return impl_->params;
}

bool World::has_robot(RobotId id) const {
  return impl_->find(id) != nullptr;
}

std::vector<RobotId> World::robots() const {
  std::vector<RobotId> ids;
  for (const auto& r : impl_->robots) ids.push_back(r->id);
  return ids;
}

std::uint64_t World::steps_since_added(RobotId id) const {
  return impl_->steps - impl_->get(id).added_at_step;
}

nao::RobotType World::robot_type(RobotId id) const {
  return impl_->get(id).model.type;
}
const nao::RobotModel& World::robot_model(RobotId id) const {
  return impl_->get(id).model;
}

bool World::set_robot_identity(RobotId id, std::string team, int unum, TeamSide side) {
  Impl::Robot* r = impl_->find(id);
  if (r == nullptr) return false;
  r->has_identity = true;
  r->team = std::move(team);
  r->unum = unum;
  r->side = side;
  return true;
}

void World::step() {
  Impl& w = *impl_;
  // ODE's collision code needs per-thread data; the World may be stepped from a
  // thread other than the one that built it (a no-op once allocated).
  dAllocateODEDataForThread(dAllocateMaskAll);
  w.pre_physics();
  w.ball_contacts.clear();
  w.robot_contacts.clear();
  dSpaceCollide(w.space, &w, &Impl::near_callback);
  // The step length reaches ODE as SimSpark's float 0.02 (Simulation's step).
  dWorldStep(w.world, as_float(kStep_s));
  w.post_physics();
  w.sync_scene_graph();
  ++w.steps;
}

std::vector<RobotId> World::ball_contacts() const {
  std::vector<RobotId> out;
  for (const RobotId id : impl_->ball_contacts)
    if (impl_->find(id) != nullptr) out.push_back(id);  // removed since the step: gone
  return out;
}

std::vector<RobotContact> World::robot_contacts() const {
  std::vector<RobotContact> out;
  for (const RobotContact& c : impl_->robot_contacts)
    if (impl_->find(c.a) != nullptr && impl_->find(c.b) != nullptr) out.push_back(c);
  return out;
}

double World::time_s() const {
  return static_cast<double>(impl_->steps) * kStep_s;
}
std::uint64_t World::step_count() const {
  return impl_->steps;
}

}  // namespace rc3d::sim
