// The get-up shape as data: its parameter text (over a base, errors with line and
// reason, every key round-tripped) and a shape's numbers reaching the keyframes
// (get_up_test.cpp: the built-in keyframes are each type's shape, and the
// selector lies and gets up as its shape says).
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <string_view>
#include <variant>

#include "rc3d/agent/get_up_keyframes.hpp"
#include "rc3d/agent/motion_selector.hpp"
#include "rc3d/nao/model.hpp"

namespace rc3d::agent {
namespace {

using nao::JointId;
using nao::RobotType;
constexpr double kDeg = std::numbers::pi / 180.0;

double target_rad(const Keyframe& k, JointId j) {
  for (const auto& t : k.targets)
    if (t.joint == j) return t.angle_rad;
  return NAN;
}

TEST(GetUpParams, TextOverridesTheGivenKeysOnly) {
  const GetUpParams base = get_up_params(RobotType::kType4);
  const auto r = parse_get_up_params(
      "# a comment\nsquat_s: 0.6\n\n  half_hip_deg : 50.5  # lower\nstand_hold_s: 0\n", base);
  ASSERT_TRUE(std::holds_alternative<GetUpParams>(r));
  const auto& p = std::get<GetUpParams>(r);
  EXPECT_DOUBLE_EQ(p.squat_s, 0.6);
  EXPECT_DOUBLE_EQ(p.half_hip_deg, 50.5);
  EXPECT_DOUBLE_EQ(p.stand_hold_s, 0.0);
  EXPECT_DOUBLE_EQ(p.squat_arms_deg, base.squat_arms_deg);  // type 4's, not the default
  EXPECT_NE(base.squat_arms_deg, GetUpParams{}.squat_arms_deg);
}

TEST(GetUpParams, BadLinesSayWhichAndWhy) {
  const auto error = [](std::string_view text) {
    const auto r = parse_get_up_params(text, GetUpParams{});
    EXPECT_TRUE(std::holds_alternative<GetUpParamsError>(r)) << text;
    return std::holds_alternative<GetUpParamsError>(r) ? std::get<GetUpParamsError>(r)
                                                       : GetUpParamsError{};
  };
  EXPECT_EQ(error("squat_s: 0.5\nsquat_time: 1\n").line, 2);
  EXPECT_NE(error("squat_time: 1\n").reason.find("squat_time"), std::string::npos);
  EXPECT_NE(error("squat_s: fast\n").reason.find("not a number"), std::string::npos);
  EXPECT_NE(error("squat_s: 0.5x\n").reason.find("not a number"), std::string::npos);
  EXPECT_NE(error("squat_s: nan\n").reason.find("not a number"), std::string::npos);
  EXPECT_NE(error("squat_s: 0\n").reason.find("out of range"), std::string::npos);
  EXPECT_NE(error("squat_s: 2.5\n").reason.find("out of range"), std::string::npos);
  EXPECT_NE(error("squat_hold_s: -0.1\n").reason.find("out of range"), std::string::npos);
  EXPECT_NE(error("half_hip_deg: 181\n").reason.find("out of range"), std::string::npos);
  EXPECT_EQ(error("\n\nsquat_s 0.5\n").line, 3);
  // A hold may be zero (no hold); a duration may not.
  EXPECT_TRUE(std::holds_alternative<GetUpParams>(
      parse_get_up_params("squat_hold_s: 0\nsettle_min_s: 0\n", GetUpParams{})));
}

TEST(GetUpParams, EveryKeyRoundTripsThroughItsText) {
  for (const RobotType type : {RobotType::kType0, RobotType::kType1, RobotType::kType4}) {
    const GetUpParams p = get_up_params(type);
    const std::string text = to_text(p);
    // Parsed over a base that differs everywhere, the text gives back every field.
    GetUpParams other;
    auto* fields = reinterpret_cast<double*>(&other);
    for (std::size_t i = 0; i < sizeof(GetUpParams) / sizeof(double); ++i) fields[i] = 0.777;
    const auto r = parse_get_up_params(text, other);
    ASSERT_TRUE(std::holds_alternative<GetUpParams>(r)) << text;
    EXPECT_EQ(to_text(std::get<GetUpParams>(r)), text);
    const auto* got = reinterpret_cast<const double*>(&std::get<GetUpParams>(r));
    const auto* want = reinterpret_cast<const double*>(&p);
    for (std::size_t i = 0; i < sizeof(GetUpParams) / sizeof(double); ++i)
      EXPECT_DOUBLE_EQ(got[i], want[i]) << "field " << i << " of type " << int(type);
  }
}

TEST(GetUpParams, AShapesNumbersReachTheKeyframes) {
  GetUpParams p;
  p.squat_s = 0.51;
  p.squat_hold_s = 0.0;
  p.half_knee_deg = -91;
  p.back_push_arms_deg = 33;
  p.front_open_hip_yaw_pitch_deg = -70;
  const KeyframeSequence front = shaped_get_up_front(RobotType::kType0, p);
  const KeyframeSequence back = shaped_get_up_back(RobotType::kType0, p);
  ASSERT_EQ(front.size(), 6u);  // fold, open, sit; squat, half squat, stand
  ASSERT_EQ(back.size(), 7u);   // lift, tuck, push, sit; the same rise
  for (const KeyframeSequence* s : {&front, &back}) {
    const Keyframe& squat = (*s)[s->size() - 3];
    EXPECT_DOUBLE_EQ(squat.duration_s, 0.51);
    EXPECT_EQ(squat.hold_until_still_max_s, 0.0);
    EXPECT_NEAR(target_rad((*s)[s->size() - 2], JointId::kLKneePitch), -91 * kDeg, 1e-12);
    EXPECT_NEAR(target_rad((*s)[s->size() - 2], JointId::kRKneePitch), -91 * kDeg, 1e-12);
  }
  EXPECT_NEAR(target_rad(back[2], JointId::kRShoulderPitch), 33 * kDeg, 1e-12);
  EXPECT_NEAR(target_rad(front[1], JointId::kLHipYawPitch), -70 * kDeg, 1e-12);
}

}  // namespace
}  // namespace rc3d::agent
