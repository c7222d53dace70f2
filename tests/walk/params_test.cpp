#include "rc3d/walk/params_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace rc3d::walk {
namespace {

const std::string kConfigDir = std::string(RC3D_SOURCE_DIR) + "/walk/config/";

const ParamError* find(const ParamErrors& errors, const std::string& key) {
  const auto it =
      std::find_if(errors.begin(), errors.end(), [&](const ParamError& e) { return e.key == key; });
  return it == errors.end() ? nullptr : &*it;
}

TEST(WalkParamsFile, TheDefaultsFileIsTheDefaults) {
  const std::string path = kConfigDir + "walk-defaults.yaml";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  // Parse over deliberately different base values: the file must set every key.
  WalkParams other;
  other.planner.step_period_s = 0.3;
  other.balance.enabled = false;
  other.engine.robot_type = 3;
  const LoadedParams loaded = load_walk_params(path, other);
  for (const ParamError& e : loaded.errors) ADD_FAILURE() << to_string(e);
  EXPECT_TRUE(loaded.params == WalkParams{});
}

TEST(WalkParamsFile, TheSimulatorFileIsValidAndRaisesTheSwing) {
  const std::string path = kConfigDir + "simserver-lite.yaml";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const LoadedParams loaded = load_walk_params(path);
  for (const ParamError& e : loaded.errors) ADD_FAILURE() << to_string(e);
  EXPECT_TRUE(validate(loaded.params).empty());
  EXPECT_GT(loaded.params.swing.step_height_m, WalkParams{}.swing.step_height_m);
  // The tuned set closes the loop on the measured yaw and legs.
  EXPECT_GT(loaded.params.engine.heading_gain_per_s, 0.0);
  EXPECT_TRUE(loaded.params.engine.kinematic_odometry);
  // Only the cart height of the preview differs: same sampling, horizon, weights.
  PreviewParams preview = loaded.params.preview;
  preview.com_height_m = WalkParams{}.preview.com_height_m;
  EXPECT_EQ(preview, WalkParams{}.preview);
}

TEST(WalkParamsFile, WritingAndReadingBackGivesTheSameParameters) {
  WalkParams p;
  p.engine.robot_type = 3;
  p.planner.step_period_s = 0.25;
  p.planner.max_step_y_m = 0.33;
  p.preview.r = 3.7e-7;
  p.balance.enabled = false;
  p.pose.torso_pitch_rad = 0.0123456789012345;
  p.joint_control.latency_cycles = 2;
  const LoadedParams back = parse_walk_params(to_yaml(p), "round-trip.yaml");
  for (const ParamError& e : back.errors) ADD_FAILURE() << to_string(e);
  EXPECT_TRUE(back.params == p);
}

TEST(WalkParamsFile, OutOfRangeValuesNameFileLineKeyAndRange) {
  const LoadedParams r = parse_walk_params("planner:\n  step_period_s: 5\n", "walk.yaml");
  ASSERT_EQ(r.errors.size(), 1u);
  const ParamError& e = r.errors[0];
  EXPECT_EQ(e.file, "walk.yaml");
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.key, "planner.step_period_s");
  EXPECT_NE(e.message.find("[0.05, 1] s"), std::string::npos) << e.message;
  EXPECT_EQ(to_string(e).rfind("walk.yaml:2: planner.step_period_s: ", 0), 0u) << to_string(e);
}

TEST(WalkParamsFile, UnknownSectionsAndKeysAreErrorsThatListWhatIsKnown) {
  const LoadedParams r = parse_walk_params(
      "planer:\n  step_period_s: 0.2\npreview:\n  zh: 0.2\n  com_height_m: 0.22\n", "w.yaml");
  ASSERT_EQ(r.errors.size(), 2u);
  const ParamError* section = find(r.errors, "planer");
  ASSERT_NE(section, nullptr);
  EXPECT_EQ(section->line, 1);
  EXPECT_NE(section->message.find("planner"), std::string::npos) << section->message;
  const ParamError* key = find(r.errors, "preview.zh");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(key->line, 4);
  EXPECT_NE(key->message.find("com_height_m"), std::string::npos) << key->message;
}

TEST(WalkParamsFile, WrongTypesAreErrors) {
  LoadedParams r = parse_walk_params("swing:\n  step_height_m: high\n", "w.yaml");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].message.find("expected a number"), std::string::npos);
  EXPECT_NE(r.errors[0].message.find("[0, 0.12] m"), std::string::npos) << r.errors[0].message;
  r = parse_walk_params("engine:\n  robot_type: 1.5\n", "w.yaml");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].message.find("integer"), std::string::npos);
  r = parse_walk_params("balance:\n  enabled: maybe\n", "w.yaml");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].message.find("true or false"), std::string::npos);
  r = parse_walk_params("balance: 3\n", "w.yaml");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].key, "balance");
  r = parse_walk_params("preview:\n  r: .nan\n", "w.yaml");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].key, "preview.r");
  r = parse_walk_params("- 1\n- 2\n", "w.yaml");
  ASSERT_EQ(r.errors.size(), 1u);
}

TEST(WalkParamsFile, CrossFieldAndModelChecksCarryTheFile) {
  // C above the type-0 neutral spacing of 0.11 m.
  const LoadedParams r = parse_walk_params("planner:\n  min_step_y_m: 0.2\n", "w.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].file, "w.yaml");
  EXPECT_EQ(r.errors[0].key, "planner.stance_width_extra_m");
  EXPECT_NE(r.errors[0].message.find("0.11"), std::string::npos) << r.errors[0].message;
  // A crouch the legs cannot make.
  const LoadedParams deep = parse_walk_params("pose:\n  torso_drop_m: 0.12\n", "w.yaml");
  ASSERT_FALSE(deep.ok());
  EXPECT_EQ(deep.errors[0].key, "pose.torso_drop_m");
  EXPECT_EQ(deep.errors[0].line, 2);
}

TEST(WalkParamsFile, MissingOrBrokenFilesAreErrorsAndAnEmptyFileIsTheBase) {
  const LoadedParams missing = load_walk_params("/nonexistent/walk.yaml");
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_EQ(missing.errors[0].file, "/nonexistent/walk.yaml");
  const LoadedParams broken = parse_walk_params("planner: [1, 2\n", "b.yaml");
  ASSERT_EQ(broken.errors.size(), 1u);
  EXPECT_GT(broken.errors[0].line, 0);
  WalkParams base;
  base.swing.step_height_m = 0.04;
  const LoadedParams empty = parse_walk_params("", "e.yaml", base);
  EXPECT_TRUE(empty.ok());
  EXPECT_EQ(empty.params.swing.step_height_m, 0.04);
}

TEST(WalkParams, ValidationCoversEveryStage) {
  // One bad value per section, each reported under its own key.
  WalkParams p;
  p.engine.max_dt_s = 0;
  p.planner.double_support_ratio = 0.9;
  p.zmp.offset_x_m = 1;
  p.preview.com_height_m = 0;
  p.swing.step_height_m = -0.01;
  p.balance.kp_roll = 5;
  p.pose.com_iterations = 0;
  p.joint_control.position_gain = 2;
  ParamErrors errors = validate(p);
  // The engine section is checked first: it stops there (the model is needed).
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].key, "engine.max_dt_s");
  p.engine.max_dt_s = 0.1;
  errors = validate(p);
  for (const char* key : {"planner.double_support_ratio", "zmp.offset_x_m", "preview.com_height_m",
                          "swing.step_height_m", "balance.kp_roll", "pose.com_iterations",
                          "joint_control.position_gain"})
    EXPECT_NE(find(errors, key), nullptr) << key;
  EXPECT_TRUE(validate(WalkParams{}).empty());
}

}  // namespace
}  // namespace rc3d::walk
