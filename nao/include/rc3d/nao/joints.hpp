#pragma once
// Joint identities and wire names of the simulated NAO (nao-model.md §3).
// Standard library only, header only: the parser uses it to turn wire names
// into JointId at the protocol boundary, so nothing downstream compares strings.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace rc3d::nao {

/// Robot types of nao_hetero.rsg (nao-model.md §4). Type 0 is nao.rsg.
enum class RobotType : std::uint8_t { kType0 = 0, kType1, kType2, kType3, kType4 };
inline constexpr int kRobotTypeCount = 5;

constexpr std::optional<RobotType> robot_type_from_int(int type) {
  if (type < 0 || type >= kRobotTypeCount) return std::nullopt;
  return static_cast<RobotType>(type);
}

enum class Side : std::uint8_t { kLeft, kRight };
/// +1 for the right side, -1 for the left (the rsg files' mirror factor).
constexpr double side_sign(Side side) {
  return side == Side::kRight ? 1.0 : -1.0;
}

/// Every hinge joint. Order: head, left arm, right arm, left leg, right leg,
/// toes; the six leg joints of one side are contiguous (hip yaw-pitch first).
/// kLToePitch/kRToePitch exist on type 4 only.
enum class JointId : std::uint8_t {
  kHeadYaw,
  kHeadPitch,
  kLShoulderPitch,
  kLShoulderRoll,
  kLElbowYaw,
  kLElbowRoll,
  kRShoulderPitch,
  kRShoulderRoll,
  kRElbowYaw,
  kRElbowRoll,
  kLHipYawPitch,
  kLHipRoll,
  kLHipPitch,
  kLKneePitch,
  kLAnklePitch,
  kLAnkleRoll,
  kRHipYawPitch,
  kRHipRoll,
  kRHipPitch,
  kRKneePitch,
  kRAnklePitch,
  kRAnkleRoll,
  kLToePitch,
  kRToePitch,
};
inline constexpr int kJointCount = 24;
/// Joints of types 0-3 (no toes).
inline constexpr int kJointCountNoToes = 22;
inline constexpr int kLegJointCount = 6;

constexpr int index(JointId id) {
  return static_cast<int>(id);
}
constexpr JointId joint_at(int i) {
  return static_cast<JointId>(i);
}

/// First leg joint of a side; kLegJointCount joints follow in the order
/// hip yaw-pitch, hip roll, hip pitch, knee pitch, ankle pitch, ankle roll.
constexpr JointId first_leg_joint(Side side) {
  return side == Side::kLeft ? JointId::kLHipYawPitch : JointId::kRHipYawPitch;
}

/// Names and limits of one joint as the model files give them.
struct JointNames {
  JointId id;
  std::string_view perceptor;  ///< HJ name, e.g. "llj3"
  std::string_view effector;   ///< hinge effector, e.g. "lle3"
  std::string_view nao_name;   ///< real NAO / UT Austin Villa name, e.g. "LHipPitch"
  double min_deg;              ///< dParamLoStop in the file
  double max_deg;              ///< dParamHiStop in the file
};

inline constexpr std::array<JointNames, kJointCount> kJointNames{{
    {JointId::kHeadYaw, "hj1", "he1", "HeadYaw", -120, 120},
    {JointId::kHeadPitch, "hj2", "he2", "HeadPitch", -45, 45},
    {JointId::kLShoulderPitch, "laj1", "lae1", "LShoulderPitch", -120, 120},
    {JointId::kLShoulderRoll, "laj2", "lae2", "LShoulderRoll", -1, 95},
    {JointId::kLElbowYaw, "laj3", "lae3", "LElbowYaw", -120, 120},
    {JointId::kLElbowRoll, "laj4", "lae4", "LElbowRoll", -90, 1},
    {JointId::kRShoulderPitch, "raj1", "rae1", "RShoulderPitch", -120, 120},
    {JointId::kRShoulderRoll, "raj2", "rae2", "RShoulderRoll", -95, 1},
    {JointId::kRElbowYaw, "raj3", "rae3", "RElbowYaw", -120, 120},
    {JointId::kRElbowRoll, "raj4", "rae4", "RElbowRoll", -1, 90},
    {JointId::kLHipYawPitch, "llj1", "lle1", "LHipYawPitch", -90, 1},
    {JointId::kLHipRoll, "llj2", "lle2", "LHipRoll", -25, 45},
    {JointId::kLHipPitch, "llj3", "lle3", "LHipPitch", -25, 100},
    {JointId::kLKneePitch, "llj4", "lle4", "LKneePitch", -130, 1},
    {JointId::kLAnklePitch, "llj5", "lle5", "LAnklePitch", -45, 75},
    {JointId::kLAnkleRoll, "llj6", "lle6", "LAnkleRoll", -45, 25},
    {JointId::kRHipYawPitch, "rlj1", "rle1", "RHipYawPitch", -90, 1},
    {JointId::kRHipRoll, "rlj2", "rle2", "RHipRoll", -45, 25},
    {JointId::kRHipPitch, "rlj3", "rle3", "RHipPitch", -25, 100},
    {JointId::kRKneePitch, "rlj4", "rle4", "RKneePitch", -130, 1},
    {JointId::kRAnklePitch, "rlj5", "rle5", "RAnklePitch", -45, 75},
    {JointId::kRAnkleRoll, "rlj6", "rle6", "RAnkleRoll", -25, 45},
    {JointId::kLToePitch, "llj7", "lle7", "LToePitch", -1, 70},
    {JointId::kRToePitch, "rlj7", "rle7", "RToePitch", -1, 70},
}};

constexpr const JointNames& joint_names(JointId id) {
  return kJointNames[static_cast<std::size_t>(id)];
}

constexpr std::optional<JointId> joint_from_perceptor(std::string_view name) {
  for (const auto& j : kJointNames)
    if (j.perceptor == name) return j.id;
  return std::nullopt;
}

constexpr std::optional<JointId> joint_from_effector(std::string_view name) {
  for (const auto& j : kJointNames)
    if (j.effector == name) return j.id;
  return std::nullopt;
}

/// Joints of a robot type: 24 with the type-4 toes, else 22.
constexpr int joint_count(RobotType type) {
  return type == RobotType::kType4 ? kJointCount : kJointCountNoToes;
}

static_assert(joint_names(JointId::kRToePitch).perceptor == "rlj7");
static_assert(joint_from_effector("rle4") == JointId::kRKneePitch);

}  // namespace rc3d::nao
