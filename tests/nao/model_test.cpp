#include "rc3d/nao/model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rc3d::nao {
namespace {

TEST(NaoModel, TotalMassIsTheDocumentedOneForEveryType) {
  for (int t = 0; t < kRobotTypeCount; ++t) {
    const RobotModel m = make_robot_model(*robot_type_from_int(t));
    double mass = 0;
    for (int b = 0; b < m.body_count; ++b) mass += m.bodies[b].mass_kg;
    EXPECT_NEAR(mass, kTotalMass_kg, 1e-9) << "type " << t;
  }
}

TEST(NaoModel, Type0PositionsMatchTheModelFile) {
  const RobotModel m = make_robot_model(RobotType::kType0);
  EXPECT_TRUE(m.body(BodyId::kRFoot).p_torso_m.isApprox(Eigen::Vector3d(0.055, 0.025, -0.375)));
  EXPECT_TRUE(m.body(BodyId::kLShank).p_torso_m.isApprox(Eigen::Vector3d(-0.055, 0.005, -0.28)));
  EXPECT_TRUE(m.body(BodyId::kLLowerArm).p_torso_m.isApprox(Eigen::Vector3d(-0.098, 0.14, 0.084)));
  EXPECT_TRUE(m.joint(JointId::kRKneePitch)
                  .anchor_torso_m.isApprox(Eigen::Vector3d(0.055, -0.005, -0.235)));
  EXPECT_TRUE(m.joint(JointId::kLAnkleRoll)
                  .anchor_torso_m.isApprox(Eigen::Vector3d(-0.055, -0.005, -0.34)));
  EXPECT_NEAR(m.standing_torso_height_m, 0.385, 1e-12);
  EXPECT_NEAR(m.thigh_length_m, 0.12, 1e-12);
  EXPECT_NEAR(m.shank_length_m, 0.10, 1e-12);
  EXPECT_EQ(m.joint_count, 22);
  EXPECT_EQ(m.body_count, 23);
}

TEST(NaoModel, ZeroPoseCentreOfMassIsTheDerivedOne) {
  // nao-model.md §5.2: (0, +0.0163, -0.0788) m relative to the torso centre.
  const RobotModel m = make_robot_model(RobotType::kType0);
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (int b = 0; b < m.body_count; ++b) com += m.bodies[b].mass_kg * m.bodies[b].p_torso_m;
  com /= kTotalMass_kg;
  EXPECT_NEAR(com.x(), 0.0, 1e-9);
  EXPECT_NEAR(com.y(), 0.0163, 5e-5);
  EXPECT_NEAR(com.z(), -0.0788, 5e-5);
}

TEST(NaoModel, HeteroTypesMatchTheTypeTable) {
  const RobotModel t1 = make_robot_model(RobotType::kType1);
  EXPECT_NEAR(t1.standing_torso_height_m, 0.42164, 1e-9);
  EXPECT_NEAR(t1.thigh_length_m, 0.13832, 1e-9);
  const RobotModel t3 = make_robot_model(RobotType::kType3);
  EXPECT_NEAR(t3.standing_torso_height_m, 0.440736848, 1e-9);
  EXPECT_NEAR(t3.hip_offset_x_m, 0.072954143, 1e-12);
  const RobotModel t2 = make_robot_model(RobotType::kType2);
  EXPECT_NEAR(t2.joint(JointId::kLAnklePitch).max_speed_radps, 8.80667, 1e-12);
  EXPECT_NEAR(t2.joint(JointId::kRAnkleRoll).max_speed_radps, 3.47234, 1e-12);
  const RobotModel t4 = make_robot_model(RobotType::kType4);
  EXPECT_EQ(t4.joint_count, 24);
  EXPECT_NEAR(t4.body(BodyId::kLToe).mass_kg, 0.022198535, 1e-9);
  EXPECT_TRUE(t4.joint(JointId::kRToePitch)
                  .anchor_torso_m.isApprox(Eigen::Vector3d(0.055, 0.069482344, -0.385)));
  EXPECT_TRUE(t4.joint(JointId::kRAnkleRoll)
                  .anchor_torso_m.isApprox(Eigen::Vector3d(0.055, -0.022758828, -0.34)));
  EXPECT_NEAR(t4.standing_torso_height_m, 0.385, 1e-12);
}

TEST(NaoModel, WireNamesRoundTripAndLimitsAreInRadians) {
  for (int i = 0; i < kJointCount; ++i) {
    const JointNames& n = joint_names(joint_at(i));
    EXPECT_EQ(joint_from_perceptor(n.perceptor), joint_at(i));
    EXPECT_EQ(joint_from_effector(n.effector), joint_at(i));
  }
  EXPECT_FALSE(joint_from_perceptor("xx9").has_value());
  const RobotModel m = make_robot_model(RobotType::kType0);
  EXPECT_NEAR(m.joint(JointId::kLKneePitch).min_rad, -130.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(m.joint(JointId::kRHipYawPitch).axis_torso.norm(), 1.0, 1e-12);
}

}  // namespace
}  // namespace rc3d::nao
