#include "rc3d/sim/rsg_numbers.hpp"

#include <cstdlib>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

namespace rc3d::sim {
namespace {

using Eigen::Vector3d;
using nao::BodyId;
using nao::JointId;

/// The torso's creation position (nao_hetero.rsg $TorsoInitX/Y/Z).
const Vector3d kTorsoInit_m(0, -1, 1.5);

/// Each body's position in the rsg is an eval of the body it is written
/// relative to plus an offset: naoneckhead.rsg (neck, head), naoarm.rsg
/// (shoulder <- torso, upper arm <- shoulder, ...), naoleg.rsg / naolegtoe.rsg.
constexpr std::array<std::pair<BodyId, BodyId>, nao::kBodyCount - 1> kWrittenRelativeTo{{
    {BodyId::kNeck, BodyId::kTorso},         {BodyId::kHead, BodyId::kNeck},
    {BodyId::kLShoulder, BodyId::kTorso},    {BodyId::kLUpperArm, BodyId::kLShoulder},
    {BodyId::kLElbow, BodyId::kLUpperArm},   {BodyId::kLLowerArm, BodyId::kLElbow},
    {BodyId::kRShoulder, BodyId::kTorso},    {BodyId::kRUpperArm, BodyId::kRShoulder},
    {BodyId::kRElbow, BodyId::kRUpperArm},   {BodyId::kRLowerArm, BodyId::kRElbow},
    {BodyId::kLHip1, BodyId::kTorso},        {BodyId::kLHip2, BodyId::kLHip1},
    {BodyId::kLThigh, BodyId::kLHip2},       {BodyId::kLShank, BodyId::kLThigh},
    {BodyId::kLAnkle, BodyId::kLShank},      {BodyId::kLFoot, BodyId::kLAnkle},
    {BodyId::kRHip1, BodyId::kTorso},        {BodyId::kRHip2, BodyId::kRHip1},
    {BodyId::kRThigh, BodyId::kRHip2},       {BodyId::kRShank, BodyId::kRThigh},
    {BodyId::kRAnkle, BodyId::kRShank},      {BodyId::kRFoot, BodyId::kRAnkle},
    {BodyId::kLToe, BodyId::kLFoot},         {BodyId::kRToe, BodyId::kRFoot},
}};

std::size_t at(BodyId id) {
  return static_cast<std::size_t>(nao::index(id));
}
std::size_t at(JointId id) {
  return static_cast<std::size_t>(nao::index(id));
}

Vector3d rsg_eval3(const Vector3d& v) {
  return {rsg_eval(v.x()), rsg_eval(v.y()), rsg_eval(v.z())};
}

/// naolegtoe.rsg's foot and toe numbers, each an eval of the ones before.
struct ToeNumbers {
  double toe_length_m, foot_size_y_m, foot_mass_kg, toe_mass_kg, foot_rel_ankle_y_m,
      toe_rel_foot_y_m, toe_anchor_y_m;
};

ToeNumbers toe_numbers(double toe_length_table_m) {
  constexpr double kTotalFootLength_m = 0.16;
  constexpr double kFootTotalMass_kg = 0.2;
  ToeNumbers t{};
  t.toe_length_m = rsg_eval(toe_length_table_m);
  const double ratio = rsg_eval(rsg_eval(t.toe_length_m / kTotalFootLength_m) * 0.5);
  t.foot_size_y_m = rsg_eval(kTotalFootLength_m - t.toe_length_m);
  t.foot_mass_kg = rsg_eval(rsg_eval(1 - ratio) * kFootTotalMass_kg);
  t.toe_mass_kg = rsg_eval(ratio * kFootTotalMass_kg);
  t.foot_rel_ankle_y_m = rsg_eval(rsg_eval(t.foot_size_y_m * 0.5) - 0.05);
  t.toe_rel_foot_y_m = rsg_eval(kTotalFootLength_m * 0.5);
  t.toe_anchor_y_m = rsg_eval(-0.5 * t.toe_length_m);
  return t;
}

}  // namespace

double rsg_eval(double ruby_value) {
  std::ostringstream text;
  text << static_cast<float>(ruby_value);  // GCValue::GetString: ss << (float)NUM2DBL(v)
  return std::strtod(text.str().c_str(), nullptr);
}

RsgRobot rsg_robot(const nao::RobotModel& m) {
  RsgRobot r;
  for (int i = 0; i < nao::kBodyCount; ++i) {
    const auto id = static_cast<BodyId>(i);
    if (!m.has(id)) continue;
    r.mass_kg[at(id)] = m.body(id).mass_kg;
    r.size_m[at(id)] = m.body(id).size_m;
  }

  // Positions: eval(parent + offset) per axis, parent first. The model's offsets
  // are the rsg's numbers (sums of its literals and NaoType entries), so one
  // rsg_eval of each gives the offset's text.
  r.position_m[at(BodyId::kTorso)] = kTorsoInit_m;
  for (const auto& [child, parent] : kWrittenRelativeTo) {
    if (!m.has(child)) continue;
    const Vector3d offset = rsg_eval3(Vector3d(m.body(child).p_torso_m - m.body(parent).p_torso_m));
    r.position_m[at(child)] = rsg_eval3(Vector3d(r.position_m[at(parent)] + offset));
  }

  // Anchors, relative to the child body: literals or eval(-1 · offset).
  for (int j = 0; j < nao::kJointCount; ++j) {
    const auto id = static_cast<JointId>(j);
    if (!m.has(id)) continue;
    const nao::JointSpec& spec = m.joint(id);
    r.anchor_local_m[at(id)] =
        rsg_eval3(Vector3d(spec.anchor_torso_m - m.body(spec.child).p_torso_m));
    // naoneckhead/naoarm/naoleg: $MaxAbsJointSpeed = eval($PI * eval(351.77 / 180.0)),
    // the ankles their NaoType entries.
    const bool ankle = id == JointId::kLAnklePitch || id == JointId::kRAnklePitch ||
                       id == JointId::kLAnkleRoll || id == JointId::kRAnkleRoll;
    r.max_speed_radps[at(id)] = ankle ? rsg_eval(spec.max_speed_radps)
                                      : rsg_eval(3.14159265 * rsg_eval(351.77 / 180.0));
  }

  // Type 4: naolegtoe.rsg derives the foot and toe from ToeLength step by step.
  if (m.has(BodyId::kLToe)) {
    const ToeNumbers t = toe_numbers(m.body(BodyId::kLToe).size_m.y());
    for (auto [foot, ankle, toe, toe_joint] :
         {std::tuple{BodyId::kLFoot, BodyId::kLAnkle, BodyId::kLToe, JointId::kLToePitch},
          std::tuple{BodyId::kRFoot, BodyId::kRAnkle, BodyId::kRToe, JointId::kRToePitch}}) {
      r.mass_kg[at(foot)] = t.foot_mass_kg;
      r.mass_kg[at(toe)] = t.toe_mass_kg;
      r.size_m[at(foot)].y() = t.foot_size_y_m;
      r.size_m[at(toe)].y() = t.toe_length_m;
      Vector3d& p_foot = r.position_m[at(foot)];
      p_foot.y() = rsg_eval(r.position_m[at(ankle)].y() + t.foot_rel_ankle_y_m);
      Vector3d& p_toe = r.position_m[at(toe)];
      p_toe.y() = rsg_eval(p_foot.y() + t.toe_rel_foot_y_m);
      r.anchor_local_m[at(toe_joint)].y() = t.toe_anchor_y_m;
    }
  }
  return r;
}

}  // namespace rc3d::sim
