#pragma once
// The simulated NAO of rcssserver3d 0.7.3 (nao_hetero.rsg, naorobottypes.rb), as
// data. Source: docs/nao-model.md; section numbers below refer to it.
//
// Frame: every vector here is in the torso frame T (rc3d/nao/frames.hpp: x =
// robot's right, y = forward, z = up) at zero joint angles.
// Units: SI (m, kg, rad, rad/s, N·m).

#include <Eigen/Core>

#include "rc3d/nao/joints.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace rc3d::nao {

/// Every rigid body of the NAO (§2, §4.1). kLToe/kRToe exist on type 4 only.
enum class BodyId : std::uint8_t {
  kTorso,
  kNeck,
  kHead,
  kLShoulder,
  kLUpperArm,
  kLElbow,
  kLLowerArm,
  kRShoulder,
  kRUpperArm,
  kRElbow,
  kRLowerArm,
  kLHip1,
  kLHip2,
  kLThigh,
  kLShank,
  kLAnkle,
  kLFoot,
  kRHip1,
  kRHip2,
  kRThigh,
  kRShank,
  kRAnkle,
  kRFoot,
  kLToe,
  kRToe,
};
inline constexpr int kBodyCount = 25;

constexpr int index(BodyId id) {
  return static_cast<int>(id);
}

enum class Shape : std::uint8_t { kBox, kSphere, kCapsule };

/// Hinge parameters common to every joint (§3).
struct HingeMotor {
  static constexpr double kMaxTorque_Nm = 10.0;  ///< dParamFMax
  static constexpr double kCfm = 1e-8;           ///< dParamCFM
  static constexpr double kStopCfm = 1e-8;       ///< dParamStopCFM
  static constexpr double kStopErp = 0.8;        ///< dParamStopERP
  static constexpr double kFudgeFactor = 1e-5;   ///< dParamFudgeFactor
  static constexpr double kBounce = 1.0;         ///< dParamBounce
  /// The agent's speed limit of every joint except the type-2 ankles (§3, protocol
  /// §6.1): the files' 351.77 °/s. The stock server's clamp, from the rsg's 6-digit
  /// evaluation, is 6.13955 rad/s (§4.2; simserver-lite's rsg_numbers), 5e-5 above.
  static constexpr double kMaxSpeed_radps = 6.1395;
};

/// Drag of every NAO body (§5.5): F = -k v, tau = -k w.
inline constexpr double kLinearDrag_Nspm = 0.01;
inline constexpr double kAngularDrag_Nmsprad = 0.01;
inline constexpr double kTotalMass_kg = 4.6071;

struct BodySpec {
  BodyId id;
  std::string_view name;  ///< rsg-like name, e.g. "lthigh"
  Shape shape;
  Eigen::Vector3d size_m;  ///< box: x, y, z extents; sphere: (r, 0, 0); capsule: (r, length, 0)
  double mass_kg;
  Eigen::Vector3d p_torso_m;     ///< body centre (= CoM) at zero pose, torso frame
  bool has_collider;             ///< the small spheres carry mass only (§2)
  bool has_force_sensor;         ///< feet and toes: FRP
  std::string_view frp_name;     ///< "lf", "rf", "lf1", "rf1" or empty
  std::string_view vision_name;  ///< marker name in See ("head", "lfoot", ...) or empty
};

struct JointSpec {
  JointId id;
  JointNames names;                ///< wire names and limits in degrees as in the file
  BodyId child;                    ///< ODE body1
  BodyId parent;                   ///< ODE body2
  Eigen::Vector3d anchor_torso_m;  ///< at zero pose
  Eigen::Vector3d axis_torso;      ///< unit vector, at zero pose
  double min_rad;
  double max_rad;
  double max_speed_radps;  ///< effector clamp
};

/// One robot type, fully resolved: every body and joint at the zero pose.
struct RobotModel {
  RobotType type;
  std::array<BodySpec, kBodyCount> bodies;
  std::array<JointSpec, kJointCount> joints;
  int body_count;   ///< 23 (types 0-3) or 25 (type 4): the first body_count entries exist
  int joint_count;  ///< 22 or 24: the first joint_count entries exist

  const BodySpec& body(BodyId id) const { return bodies[static_cast<std::size_t>(id)]; }
  const JointSpec& joint(JointId id) const { return joints[static_cast<std::size_t>(id)]; }
  bool has(JointId id) const { return index(id) < joint_count; }
  bool has(BodyId id) const { return index(id) < body_count; }

  /// Lateral distance of each hip from the torso centre (0.055 m, type 3 0.073 m).
  double hip_offset_x_m;
  /// Hip (lj1-lj3 anchor) to knee (lj4 anchor) and knee to ankle (lj5 anchor), vertical.
  double thigh_length_m;
  double shank_length_m;
  /// Ankle pitch (lj5) anchor to ankle roll (lj6) anchor, vertical (0.005 m).
  double ankle_roll_drop_m;
  /// lj6 anchor to the sole plane, vertical (0.045 m).
  double ankle_to_sole_m;
  /// Torso centre height above the ground standing straight (§4 table).
  double standing_torso_height_m;
};

/// The resolved model of one robot type. Cheap; call once and keep it.
RobotModel make_robot_model(RobotType type);

/// The scene files the server accepts (protocol §3).
inline constexpr std::string_view kSceneNao = "rsg/agent/nao/nao.rsg";
inline constexpr std::string_view kSceneNaoHetero = "rsg/agent/nao/nao_hetero.rsg";

}  // namespace rc3d::nao
