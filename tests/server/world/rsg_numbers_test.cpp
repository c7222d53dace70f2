// rsg_numbers against the stock rcssserver3d 0.7.3: the expected values are what the
// stock server handed ODE at creation, read from its ODE trace
// (simserver-lite/fidelity/ode_trace, FIDELITY.md "Creation, bit for bit"), as floats.

#include "rc3d/sim/rsg_numbers.hpp"

#include "rc3d/nao/model.hpp"

#include <gtest/gtest.h>

namespace rc3d::sim {
namespace {

using nao::BodyId;
using nao::JointId;
using nao::RobotType;

float f(double x) {
  return static_cast<float>(x);
}
std::size_t at(BodyId id) {
  return static_cast<std::size_t>(nao::index(id));
}
std::size_t at(JointId id) {
  return static_cast<std::size_t>(nao::index(id));
}

TEST(RsgEval, IsFloatPrintedWithSixSignificantDigits) {
  EXPECT_EQ(rsg_eval(351.77 / 180.0), 1.95428);
  EXPECT_EQ(rsg_eval(3.14159265 * rsg_eval(351.77 / 180.0)), 6.13955);
  EXPECT_EQ(rsg_eval(0.072954143), 0.0729541);
  EXPECT_EQ(rsg_eval(-1.0), -1.0);
  EXPECT_EQ(rsg_eval(1.5 + 0.09), 1.59);
}

TEST(RsgRobot, Type3RoundsItsLongLegsAtEveryStep) {
  const RsgRobot r = rsg_robot(nao::make_robot_model(RobotType::kType3));
  const auto& foot = r.position_m[at(BodyId::kRFoot)];
  // stock: 0x1.2ad8e6p-4, -0x1.f33334p-1, 0x1.11bbd2p+0 (0.0729541, -0.975, 1.06926)
  EXPECT_EQ(f(foot.x()), 0.07295410335063934f);
  EXPECT_EQ(f(foot.y()), -0.9750000238418579f);
  EXPECT_EQ(f(foot.z()), 1.0692600011825562f);
  // The model's own number (1.5 - 0.115 - 0.067868424 - 0.125 - 0.082868424 - 0.04) differs.
  const auto m = nao::make_robot_model(RobotType::kType3);
  EXPECT_NE(f(1.5 + m.body(BodyId::kRFoot).p_torso_m.z()), f(foot.z()));
  EXPECT_EQ(f(r.position_m[at(BodyId::kLFoot)].x()), -0.07295410335063934f);
}

TEST(RsgRobot, Type4DerivesFootAndToeFromTheToeLength) {
  const RsgRobot r = rsg_robot(nao::make_robot_model(RobotType::kType4));
  EXPECT_EQ(f(r.mass_kg[at(BodyId::kRFoot)]), 0.1778009980916977f);  // stock, not 0.1778015
  EXPECT_EQ(r.mass_kg[at(BodyId::kRToe)], 0.0221986);
  EXPECT_EQ(r.size_m[at(BodyId::kRFoot)].y(), 0.124482);
  EXPECT_EQ(f(r.position_m[at(BodyId::kRFoot)].y()), -0.9927589893341064f);
  EXPECT_EQ(f(r.position_m[at(BodyId::kRFoot)].z()), 1.125f);
  EXPECT_EQ(r.anchor_local_m[at(JointId::kRToePitch)].y(), rsg_eval(-0.5 * 0.0355177));
}

TEST(RsgRobot, MaxSpeedsAreTheEvaluatedTexts) {
  const RsgRobot r0 = rsg_robot(nao::make_robot_model(RobotType::kType0));
  EXPECT_EQ(r0.max_speed_radps[at(JointId::kHeadYaw)], 6.13955);
  EXPECT_EQ(r0.max_speed_radps[at(JointId::kRKneePitch)], 6.13955);
  EXPECT_EQ(r0.max_speed_radps[at(JointId::kRAnklePitch)], 6.1395);  // NaoType table
  const RsgRobot r2 = rsg_robot(nao::make_robot_model(RobotType::kType2));
  EXPECT_EQ(r2.max_speed_radps[at(JointId::kLAnklePitch)], 8.80667);
  EXPECT_EQ(r2.max_speed_radps[at(JointId::kLAnkleRoll)], 3.47234);
}

TEST(RsgRobot, Type0AnchorsAreTheRsgLiterals) {
  const RsgRobot r = rsg_robot(nao::make_robot_model(RobotType::kType0));
  const Eigen::Vector3d knee = r.anchor_local_m[at(JointId::kRKneePitch)];
  EXPECT_EQ(knee, Eigen::Vector3d(0, -0.01, 0.045));
  EXPECT_EQ(r.anchor_local_m[at(JointId::kRShoulderRoll)], Eigen::Vector3d(-0.01, -0.02, 0));
  EXPECT_EQ(r.position_m[at(BodyId::kHead)], Eigen::Vector3d(0, -1, 1.655));
}

}  // namespace
}  // namespace rc3d::sim
