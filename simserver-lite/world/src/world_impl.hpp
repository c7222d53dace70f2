#pragma once
// Private to rc3d_sim_world: the state of a World (its ODE objects, its robots, the
// scene graph vision reads) and the steps that the files of src/ implement, one concern
// each (README.md, "Files"). Every function here keeps the stock server's order of ODE
// calls; which file holds it changes nothing.

#include "rc3d/sim/rsg_numbers.hpp"
#include "rc3d/sim/world.hpp"

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/perception.hpp"

#include <ode/ode.h>

#include <Eigen/Core>

#include <array>
#include <cassert>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace rc3d::sim {
namespace detail {

enum class GeomKind : std::uint8_t { kStatic, kBall, kRobot };

struct Robot;

/// Stored as the ODE geom's user data.
struct GeomTag {
  GeomKind kind = GeomKind::kStatic;
  const nao::SurfaceSpec* surface = &nao::kDefaultSurface;
  Robot* robot = nullptr;
  int sensor = -1;  ///< FootSensor index for feet/toes
};

/// One foot (or toe) pressure sensor (ForceResistancePerceptor).
struct FrpState {
  bool contact = false;    ///< contacts in the last step
  bool has_value = false;  ///< a non-zero total force was ever measured
  Eigen::Vector3d point_foot = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_foot = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();
  // accumulators of the current step (ForceResistancePerceptor::Percept, in float)
  std::array<float, 3> sum_force_world{};
  std::array<float, 3> sum_weighted_point_world{};
  float sum_force_norm = 0;
};

/// One NAO: its ODE objects, identity, the scene graph of its bodies and the state of
/// its perceptors.
struct Robot {
  RobotId id;
  nao::RobotModel model;
  RsgRobot rsg;  ///< the numbers SimSpark's scene files give this robot's physics
  dSpaceID space = nullptr;
  std::array<dBodyID, nao::kBodyCount> bodies{};
  std::array<dGeomID, nao::kBodyCount> geoms{};
  std::array<GeomTag, nao::kBodyCount> tags{};
  std::array<dJointID, nao::kJointCount> joints{};

  std::uint64_t added_at_step = 0;  ///< World step count when the robot was built
  bool has_identity = false;
  std::string team;
  int unum = 0;
  TeamSide side = TeamSide::kNone;

  /// The scene graph: every body's pose as SimSpark's PostPhysicsUpdate last copied
  /// it from ODE (creation, then after each step; a placement between steps is not
  /// in it). Vision reads it, as RestrictedVisionPerceptor reads world transforms.
  std::array<Eigen::Vector3d, nao::kBodyCount> scene_p_world{};
  Eigen::Matrix3d scene_R_world_head = Eigen::Matrix3d::Identity();
  std::array<float, 3> v_prev_torso{};  ///< Accelerometer's mLastVel (float)
  parser::Vec3 acc_torso{};
  bool acc_sampled_early = false;  ///< a beam already took this cycle's sample
  bool torso_drag_early = false;   ///< a placement already applied this cycle's torso drag
  std::array<FrpState, parser::kFootSensorCount> frp{};

  Eigen::Vector3d calibration_m = Eigen::Vector3d::Zero();
  std::mt19937_64 rng;

  dBodyID body(nao::BodyId b) const { return bodies[static_cast<std::size_t>(nao::index(b))]; }
  dJointID joint(nao::JointId j) const {
    return joints[static_cast<std::size_t>(nao::index(j))];
  }
};

/// A contact of a foot/toe: its joint's feedback (valid after dWorldStep).
/// The foot is always body1: only the first geom's handler acts (contacts.cpp).
struct SensorContact {
  const dJointFeedback* feedback = nullptr;
  Robot* robot = nullptr;
  int sensor = -1;
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
};

/// A field line (protocol.md §5.8), world frame, z = 0.
struct Segment {
  Eigen::Vector3d a, b;
};
/// The 21 field lines in the order the captures show them: centre line, goal lines,
/// side lines, penalty areas, circle.
std::vector<Segment> make_field_lines();

/// Index into parser::kLandmarkNames of a landmark name.
std::size_t landmark_index(std::string_view name);

/// Where one world point appears in the observer's view (nothing when out of it).
using SeeObject = std::function<std::optional<parser::Polar>(const Eigen::Vector3d&)>;
/// The visible parts of every robot with an identity (the observer's own too), in
/// the order of the robots' creation; a robot with no part in view is left out.
void see_players(const std::vector<std::unique_ptr<Robot>>& robots, parser::Vision& out,
                 const SeeObject& see);

/// The real server's body creation order (depth-first over nao.rsg): head, right
/// arm, left arm, right leg, left leg, toes after their foot. Placements walk the
/// bodies in this order too (the scene order).
inline constexpr std::array<nao::BodyId, nao::kBodyCount> kCreationOrder{
    nao::BodyId::kTorso,     nao::BodyId::kNeck,      nao::BodyId::kHead,
    nao::BodyId::kRShoulder, nao::BodyId::kRUpperArm, nao::BodyId::kRElbow,
    nao::BodyId::kRLowerArm, nao::BodyId::kLShoulder, nao::BodyId::kLUpperArm,
    nao::BodyId::kLElbow,    nao::BodyId::kLLowerArm, nao::BodyId::kRHip1,
    nao::BodyId::kRHip2,     nao::BodyId::kRThigh,    nao::BodyId::kRShank,
    nao::BodyId::kRAnkle,    nao::BodyId::kRFoot,     nao::BodyId::kRToe,
    nao::BodyId::kLHip1,     nao::BodyId::kLHip2,     nao::BodyId::kLThigh,
    nao::BodyId::kLShank,    nao::BodyId::kLAnkle,    nao::BodyId::kLFoot,
    nao::BodyId::kLToe};

}  // namespace detail

struct World::Impl {
  using Robot = detail::Robot;
  using GeomTag = detail::GeomTag;

  WorldParams params;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  std::vector<dGeomID> static_geoms;
  GeomTag ground_tag{detail::GeomKind::kStatic, &nao::kGroundSurface, nullptr, -1};
  GeomTag static_tag{detail::GeomKind::kStatic, &nao::kDefaultSurface, nullptr, -1};
  GeomTag ball_tag{detail::GeomKind::kBall, &nao::kBallSurface, nullptr, -1};
  dBodyID ball_body = nullptr;
  dGeomID ball_geom = nullptr;
  std::vector<std::unique_ptr<Robot>> robots;
  std::uint32_t next_id = 1;
  std::uint64_t steps = 0;
  std::deque<dJointFeedback> feedback;  // deque: addresses stay valid while growing
  std::vector<detail::SensorContact> sensor_contacts;
  /// Robots with a contact against the ball in the last step, in first-contact order.
  std::vector<RobotId> ball_contacts;
  /// Robot-against-robot contact points of the last step, in contact order.
  std::vector<RobotContact> robot_contacts;
  std::vector<detail::Segment> lines = detail::make_field_lines();
  dThreadingImplementationID threading = nullptr;
  dThreadingThreadPoolID thread_pool = nullptr;

  explicit Impl(WorldParams p);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  Robot* find(RobotId id) const {
    for (const auto& r : robots)
      if (r->id == id) return r.get();
    return nullptr;
  }
  Robot& get(RobotId id) const {
    Robot* r = find(id);
    assert(r != nullptr);
    return *r;
  }

  Eigen::Vector3d scene_ball_m = Eigen::Vector3d::Zero();  ///< the ball in the scene graph

  // world.cpp: the world's lifecycle and the step.
  void create_ode_world();
  void create_static_geoms();
  void create_ball();
  void pre_physics();
  void post_physics();
  /// SimSpark's PostPhysicsUpdate: the scene graph takes every body's pose from ODE.
  void sync_scene_graph();
  void sync_scene_graph(Robot& r);

  // robot_builder.cpp: a NAO's bodies, geoms and joints.
  void build_robot(Robot& r);
  void destroy_robot(Robot& r);

  // contacts.cpp: the collision pass and its contact joints.
  static void near_callback(void* data, dGeomID g1, dGeomID g2);
  void collide_pair(dGeomID g1, dGeomID g2);
  /// Destroy the last step's contact joints and forget their feedback.
  void empty_contacts();

  // sensors.cpp: accelerometer and foot pressure, sampled by the step.
  void sample_accelerometer(Robot& r);
  /// ForceResistancePerceptor of every foot after dWorldStep, from the contacts' feedback.
  void read_foot_pressure();

  // vision.cpp
  void see(Robot& r, parser::Vision& out);
  // vision_exact.cpp: the noise-off See as the stock server computes it, in float.
  void see_exact(const Robot& r, parser::Vision& out) const;
};

}  // namespace rc3d::sim
