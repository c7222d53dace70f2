#include "rc3d/nao/model.hpp"

#include <numbers>

namespace rc3d::nao {
namespace {

using Eigen::Vector3d;

constexpr double deg_to_rad(double deg) {
  return deg * std::numbers::pi / 180.0;
}

/// The per-type numbers of naorobottypes.rb (nao-model.md §4).
struct TypeParams {
  double hip1_rel_torso_x_m;
  double thigh_rel_hip2_z_m;
  double ankle_rel_shank_z_m;
  double elbow_rel_upper_arm_y_m;
  double ankle_pitch_speed_radps;
  double ankle_roll_speed_radps;
  bool toes;
};

constexpr std::array<TypeParams, kRobotTypeCount> kTypeParams{{
    {0.055, -0.04, -0.055, 0.07, 6.1395, 6.1395, false},
    {0.055, -0.05832, -0.07332, 0.10664, 6.1395, 6.1395, false},
    {0.055, -0.04, -0.055, 0.07, 8.80667, 3.47234, false},
    {0.072954143, -0.067868424, -0.082868424, 0.125736848, 6.1395, 6.1395, false},
    {0.055, -0.04, -0.055, 0.07, 6.1395, 6.1395, true},
}};

constexpr double kToeLength_m = 0.035517656;  // type 4 (§4.1)
constexpr double kFootLength_m = 0.16;
constexpr double kFootMass_kg = 0.2;

BodySpec box(BodyId id, std::string_view name, Vector3d size, double mass, Vector3d p,
             bool collider = true) {
  return {id, name, Shape::kBox, size, mass, p, collider, false, {}, {}};
}
BodySpec sphere(BodyId id, std::string_view name, double r, double mass, Vector3d p,
                bool collider) {
  return {id, name, Shape::kSphere, Vector3d(r, 0, 0), mass, p, collider, false, {}, {}};
}

/// Body centres of one side at the zero pose (§2, §4): arms from the shoulder,
/// legs from the hip, each part relative to the previous one.
struct SidePoints {
  Vector3d shoulder, upper_arm, elbow, lower_arm, hip, thigh, shank, ankle, foot, toe;
};

double foot_size_y_m(const TypeParams& tp) {
  return tp.toes ? kFootLength_m - kToeLength_m : kFootLength_m;
}

SidePoints side_points(const TypeParams& tp, Side side) {
  const double s = side_sign(side);
  SidePoints p;
  // Arms: shoulder (±0.098, 0, 0.075); upper arm +(±0.01, 0.02, 0);
  // elbow +(∓0.01, ElbowRelUpperArm_Y, 0.009); lower arm +(0, 0.05, 0).
  p.shoulder = Vector3d(s * 0.098, 0, 0.075);
  p.upper_arm = p.shoulder + Vector3d(s * 0.01, 0.02, 0);
  p.elbow = p.upper_arm + Vector3d(-s * 0.01, tp.elbow_rel_upper_arm_y_m, 0.009);
  p.lower_arm = p.elbow + Vector3d(0, 0.05, 0);
  // Legs: hip (±Hip1RelTorso_X, -0.01, -0.115); thigh +(0, 0.01, ThighRelHip2_Z);
  // shank +(0, 0.005, -0.125); ankle +(0, -0.01, AnkleRelShank_Z);
  // foot +(0, 0.03, -0.04), type 4 +(0, FootSizeY/2 - 0.05, -0.04); toe +(0, 0.08, -0.005).
  p.hip = Vector3d(s * tp.hip1_rel_torso_x_m, -0.01, -0.115);
  p.thigh = p.hip + Vector3d(0, 0.01, tp.thigh_rel_hip2_z_m);
  p.shank = p.thigh + Vector3d(0, 0.005, -0.125);
  p.ankle = p.shank + Vector3d(0, -0.01, tp.ankle_rel_shank_z_m);
  p.foot = p.ankle + Vector3d(0, tp.toes ? foot_size_y_m(tp) / 2 - 0.05 : 0.03, -0.04);
  p.toe = p.foot + Vector3d(0, 0.08, -0.005);
  return p;
}

void set_body(RobotModel& m, const BodySpec& b) {
  m.bodies[static_cast<std::size_t>(b.id)] = b;
}

/// The bodies of one arm and one leg.
void add_side_bodies(RobotModel& m, const TypeParams& tp, Side side, const SidePoints& p) {
  const bool left = side == Side::kLeft;
  auto id = [left](BodyId l, BodyId r) { return left ? l : r; };
  set_body(m, sphere(id(BodyId::kLShoulder, BodyId::kRShoulder), left ? "lshoulder" : "rshoulder",
                     0.01, 0.07, p.shoulder, false));
  set_body(m, box(id(BodyId::kLUpperArm, BodyId::kRUpperArm), left ? "lupperarm" : "rupperarm",
                  {0.07, 0.08, 0.06}, 0.15, p.upper_arm));
  set_body(m, sphere(id(BodyId::kLElbow, BodyId::kRElbow), left ? "lelbow" : "relbow", 0.01,
                     0.035, p.elbow, false));
  BodySpec lower_arm = box(id(BodyId::kLLowerArm, BodyId::kRLowerArm),
                           left ? "llowerarm" : "rlowerarm", {0.05, 0.11, 0.05}, 0.2, p.lower_arm);
  lower_arm.vision_name = lower_arm.name;
  set_body(m, lower_arm);
  set_body(m, sphere(id(BodyId::kLHip1, BodyId::kRHip1), left ? "lhip1" : "rhip1", 0.01, 0.09,
                     p.hip, false));
  set_body(m, sphere(id(BodyId::kLHip2, BodyId::kRHip2), left ? "lhip2" : "rhip2", 0.01, 0.125,
                     p.hip, false));
  set_body(m, box(id(BodyId::kLThigh, BodyId::kRThigh), left ? "lthigh" : "rthigh",
                  {0.07, 0.07, 0.14}, 0.275, p.thigh));
  set_body(m, box(id(BodyId::kLShank, BodyId::kRShank), left ? "lshank" : "rshank",
                  {0.08, 0.07, 0.11}, 0.225, p.shank));
  set_body(m, sphere(id(BodyId::kLAnkle, BodyId::kRAnkle), left ? "lankle" : "rankle", 0.01,
                     0.125, p.ankle, false));
  // Type 4 splits the 0.2 kg foot by length: toe = (ToeLength/0.16)·0.5·0.2 (§4.1).
  const double toe_mass = tp.toes ? kToeLength_m / kFootLength_m * 0.5 * kFootMass_kg : 0.0;
  BodySpec foot = box(id(BodyId::kLFoot, BodyId::kRFoot), left ? "lfoot" : "rfoot",
                      {0.08, foot_size_y_m(tp), 0.02}, kFootMass_kg - toe_mass, p.foot);
  foot.has_force_sensor = true;
  foot.frp_name = left ? "lf" : "rf";
  foot.vision_name = foot.name;
  set_body(m, foot);
  if (tp.toes) {
    BodySpec toe = box(id(BodyId::kLToe, BodyId::kRToe), left ? "ltoe" : "rtoe",
                       {0.08, kToeLength_m, 0.01}, toe_mass, p.toe);
    toe.has_force_sensor = true;
    toe.frp_name = left ? "lf1" : "rf1";
    set_body(m, toe);
  }
}

void set_joint(RobotModel& m, JointId id, BodyId child, BodyId parent, Vector3d anchor,
               Vector3d axis, double max_speed = HingeMotor::kMaxSpeed_radps) {
  const JointNames& n = joint_names(id);
  m.joints[static_cast<std::size_t>(id)] = {id,
                                            n,
                                            child,
                                            parent,
                                            anchor,
                                            axis.normalized(),
                                            deg_to_rad(n.min_deg),
                                            deg_to_rad(n.max_deg),
                                            max_speed};
}

/// The hinges of one arm and one leg. Anchors as the files write them (§3): arm
/// joints at shoulder and elbow centres, lj1-lj3 at the hip, lj4 at shank +
/// (0, -0.01, 0.045), lj5 at the ankle centre, lj6 at foot + (0, -0.03, 0.035),
/// lj7 at toe + (0, -ToeLength/2, -0.005).
void add_side_joints(RobotModel& m, const TypeParams& tp, Side side, const SidePoints& p) {
  const bool left = side == Side::kLeft;
  auto id = [left](auto l, auto r) { return left ? l : r; };
  set_joint(m, id(JointId::kLShoulderPitch, JointId::kRShoulderPitch),
            id(BodyId::kLShoulder, BodyId::kRShoulder), BodyId::kTorso, p.shoulder, {1, 0, 0});
  set_joint(m, id(JointId::kLShoulderRoll, JointId::kRShoulderRoll),
            id(BodyId::kLUpperArm, BodyId::kRUpperArm), id(BodyId::kLShoulder, BodyId::kRShoulder),
            p.shoulder, {0, 0, 1});
  set_joint(m, id(JointId::kLElbowYaw, JointId::kRElbowYaw), id(BodyId::kLElbow, BodyId::kRElbow),
            id(BodyId::kLUpperArm, BodyId::kRUpperArm), p.elbow, {0, 1, 0});
  set_joint(m, id(JointId::kLElbowRoll, JointId::kRElbowRoll),
            id(BodyId::kLLowerArm, BodyId::kRLowerArm), id(BodyId::kLElbow, BodyId::kRElbow),
            p.elbow, {0, 0, 1});
  // Hip yaw-pitch axes are mirrored: right (-1, 0, 1)/√2, left (-1, 0, -1)/√2.
  set_joint(m, id(JointId::kLHipYawPitch, JointId::kRHipYawPitch),
            id(BodyId::kLHip1, BodyId::kRHip1), BodyId::kTorso, p.hip,
            left ? Vector3d(-1, 0, -1) : Vector3d(-1, 0, 1));
  set_joint(m, id(JointId::kLHipRoll, JointId::kRHipRoll), id(BodyId::kLHip2, BodyId::kRHip2),
            id(BodyId::kLHip1, BodyId::kRHip1), p.hip, {0, 1, 0});
  set_joint(m, id(JointId::kLHipPitch, JointId::kRHipPitch), id(BodyId::kLThigh, BodyId::kRThigh),
            id(BodyId::kLHip2, BodyId::kRHip2), p.hip, {1, 0, 0});
  set_joint(m, id(JointId::kLKneePitch, JointId::kRKneePitch),
            id(BodyId::kLShank, BodyId::kRShank), id(BodyId::kLThigh, BodyId::kRThigh),
            p.shank + Vector3d(0, -0.01, 0.045), {1, 0, 0});
  set_joint(m, id(JointId::kLAnklePitch, JointId::kRAnklePitch),
            id(BodyId::kLAnkle, BodyId::kRAnkle), id(BodyId::kLShank, BodyId::kRShank), p.ankle,
            {1, 0, 0}, tp.ankle_pitch_speed_radps);
  set_joint(m, id(JointId::kLAnkleRoll, JointId::kRAnkleRoll), id(BodyId::kLFoot, BodyId::kRFoot),
            id(BodyId::kLAnkle, BodyId::kRAnkle), p.foot + Vector3d(0, -0.03, 0.035), {0, 1, 0},
            tp.ankle_roll_speed_radps);
  if (tp.toes) {
    set_joint(m, id(JointId::kLToePitch, JointId::kRToePitch), id(BodyId::kLToe, BodyId::kRToe),
              id(BodyId::kLFoot, BodyId::kRFoot), p.toe + Vector3d(0, -kToeLength_m / 2, -0.005),
              {1, 0, 0});
  }
}

}  // namespace

RobotModel make_robot_model(RobotType type) {
  const TypeParams& tp = kTypeParams[static_cast<std::size_t>(type)];
  RobotModel m{};
  m.type = type;
  m.body_count = tp.toes ? kBodyCount : kBodyCount - 2;
  m.joint_count = joint_count(type);

  // Head (§2): neck +0.09 z from torso, head +0.065 z from neck. hj1 is at the
  // neck centre, hj2 5 mm below the head centre (§3).
  const Vector3d p_neck(0, 0, 0.09);
  const Vector3d p_head = p_neck + Vector3d(0, 0, 0.065);
  set_body(m, box(BodyId::kTorso, "torso", {0.10, 0.10, 0.18}, 1.2171, Vector3d::Zero()));
  set_body(m, {BodyId::kNeck,
               "neck",
               Shape::kCapsule,
               Vector3d(0.015, 0.08, 0),
               0.05,
               p_neck,
               true,
               false,
               {},
               {}});
  BodySpec head = sphere(BodyId::kHead, "head", 0.065, 0.35, p_head, true);
  head.vision_name = "head";
  set_body(m, head);
  set_joint(m, JointId::kHeadYaw, BodyId::kNeck, BodyId::kTorso, p_neck, {0, 0, 1});
  set_joint(m, JointId::kHeadPitch, BodyId::kHead, BodyId::kNeck, p_head + Vector3d(0, 0, -0.005),
            {1, 0, 0});

  for (Side side : {Side::kLeft, Side::kRight}) {
    const SidePoints p = side_points(tp, side);
    add_side_bodies(m, tp, side, p);
    add_side_joints(m, tp, side, p);
  }

  // Lengths of the right leg (the left one mirrors it).
  const SidePoints r = side_points(tp, Side::kRight);
  m.hip_offset_x_m = tp.hip1_rel_torso_x_m;
  m.thigh_length_m = r.hip.z() - m.joint(JointId::kRKneePitch).anchor_torso_m.z();
  m.shank_length_m = m.joint(JointId::kRKneePitch).anchor_torso_m.z() - r.ankle.z();
  m.ankle_roll_drop_m = r.ankle.z() - m.joint(JointId::kRAnkleRoll).anchor_torso_m.z();
  const double sole_z = r.foot.z() - 0.01;  // foot box is 0.02 m high
  m.ankle_to_sole_m = m.joint(JointId::kRAnkleRoll).anchor_torso_m.z() - sole_z;
  m.standing_torso_height_m = -sole_z;
  return m;
}

}  // namespace rc3d::nao
