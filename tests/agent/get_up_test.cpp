// Keyframe motions (interpolation, holding until still) and the motion selector's
// fall states (walk -> lying -> get up -> walk; a failed get-up retries), with a
// stand-in walk and a world state set by hand: no simulator.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "rc3d/agent/get_up_keyframes.hpp"
#include "rc3d/agent/keyframe_motion.hpp"
#include "rc3d/agent/motion_selector.hpp"
#include "rc3d/nao/model.hpp"

namespace rc3d::agent {
namespace {

using nao::JointId;
constexpr double kDt = 0.02;
constexpr double kPi = std::numbers::pi;
constexpr auto kType = nao::RobotType::kType0;

std::size_t at(JointId j) { return static_cast<std::size_t>(nao::index(j)); }

TEST(KeyframeTargets, HalfCosineRampsFromKeyframeToKeyframe) {
  const KeyframeSequence frames = {
      {0.4, {{JointId::kLKneePitch, -1.0}, {JointId::kLHipPitch, 0.5}}},
      {0.2, {{JointId::kLKneePitch, 0.0}}},
  };
  nao::JointAngles start{};
  start[at(JointId::kLKneePitch)] = -0.2;
  start[at(JointId::kHeadYaw)] = 0.3;
  const auto knee = [&](double t) {
    return keyframe_targets(frames, start, t)[at(JointId::kLKneePitch)];
  };
  EXPECT_DOUBLE_EQ(knee(-1.0), -0.2);
  EXPECT_DOUBLE_EQ(knee(0.0), -0.2);
  EXPECT_NEAR(knee(0.1), -0.2 + (-0.8) * (0.5 - 0.5 * std::cos(kPi / 4)), 1e-12);
  EXPECT_NEAR(knee(0.2), -0.6, 1e-12);  // half way at half time
  EXPECT_NEAR(knee(0.4), -1.0, 1e-12);
  // The second keyframe starts where the first ended, not from the start pose.
  EXPECT_NEAR(knee(0.5), -0.5, 1e-12);
  EXPECT_NEAR(knee(0.6), 0.0, 1e-12);
  EXPECT_NEAR(knee(5.0), 0.0, 1e-12);
  // A joint the second keyframe does not list holds the first one's target.
  EXPECT_NEAR(keyframe_targets(frames, start, 0.5)[at(JointId::kLHipPitch)], 0.5, 1e-12);
  // A joint no keyframe lists keeps its start angle.
  EXPECT_DOUBLE_EQ(keyframe_targets(frames, start, 0.3)[at(JointId::kHeadYaw)], 0.3);
  // Zero speed at the ends: the ramp is flat around each keyframe boundary.
  EXPECT_LT(std::abs(knee(0.401) - knee(0.399)), 1e-4);
}

WorldState still_world(double tilt_rad, Eigen::Vector3d acc_mps2) {
  WorldState w;
  w.trunk.initialised = true;
  w.trunk.tilt_rad = tilt_rad;
  w.acc_mps2 = acc_mps2;
  for (auto& seen : w.joint_seen) seen = true;
  return w;
}

TEST(KeyframeMotion, DrivesTowardsTheTargetsAndFinishesOnTime) {
  KeyframeMotion m("test", {{0.5, {{JointId::kLKneePitch, -1.0}}}}, kType);
  WorldState w = still_world(0.0, {0, 0, 9.81});
  MotionOutput out;
  int cycles = 0;
  while (!m.finished() && cycles < 100) {
    out = m.update({{}, &w, {}, {}}, kDt);
    ++cycles;
    if (cycles == 10) {
      EXPECT_LT(out.velocity_radps[at(JointId::kLKneePitch)], -0.5);  // bending
    }
  }
  EXPECT_TRUE(m.finished());
  EXPECT_NEAR(m.elapsed_s(), 0.5, kDt + 1e-9);
  EXPECT_DOUBLE_EQ(m.duration_s(), 0.5);
  m.reset();
  EXPECT_FALSE(m.finished());
}

TEST(KeyframeMotion, HoldsAKeyframeEndUntilTheBodyIsStill) {
  Keyframe k{0.2, {{JointId::kLKneePitch, -1.0}}};
  k.hold_until_still_max_s = 1.0;
  KeyframeMotion m("test", {k, {0.2, {{JointId::kLKneePitch, 0.0}}}}, kType);
  WorldState w = still_world(0.0, {0, 0, 9.81});
  w.gyro_radps = {2.0, 0, 0};  // swaying
  for (int i = 0; i < 50; ++i) (void)m.update({{}, &w, {}, {}}, kDt);  // 1 s: held
  EXPECT_FALSE(m.finished());
  w.gyro_radps.setZero();
  for (int i = 0; i < 12 && !m.finished(); ++i) (void)m.update({{}, &w, {}, {}}, kDt);
  EXPECT_TRUE(m.finished());
  // With a still body from the start there is no hold at all.
  m.reset();
  for (int i = 0; i < 22 && !m.finished(); ++i) (void)m.update({{}, &w, {}, {}}, kDt);
  EXPECT_TRUE(m.finished());
}

/// The walk's stand-in: counts resets and marks its output.
class FakeWalk final : public Motion {
 public:
  explicit FakeWalk(int* resets) : resets_(resets) {}
  MotionOutput update(const MotionInput&, double) override {
    MotionOutput o;
    o.velocity_radps.fill(0.25);
    o.odometry = Pose2{};
    return o;
  }
  void reset() override { ++*resets_; }
  std::string name() const override { return "fake walk"; }

 private:
  int* resets_;
};

struct SelectorRig {
  explicit SelectorRig(nao::RobotType type = kType)
      : selector{std::make_unique<FakeWalk>(&resets), type} {}
  SelectorRig(nao::RobotType type, const MotionSelector::Params& params)
      : selector{std::make_unique<FakeWalk>(&resets), type, params} {}
  int resets = 0;
  MotionSelector selector;
  WorldState w = still_world(0.0, {0, 0, 9.81});
  double t_s = 0.0;

  MotionOutput step(std::optional<scenario::FallDirection> request = {}) {
    t_s += kDt;
    MotionOutput out = selector.update({{}, &w, request, {}}, kDt);
    w.fall.fell_now = false;
    return out;
  }
  /// Steps until the active motion is no longer `m` (at most max_s); the time it took.
  double run_while(ActiveMotion m, double max_s) {
    const double t0 = t_s;
    while (selector.active() == m && t_s - t0 < max_s) (void)step();
    return t_s - t0;
  }
  /// Knocked down: lying still with gravity along `up` (torso frame).
  void knock_down(Eigen::Vector3d up) {
    w = still_world(kPi / 2, 9.81 * up);
    w.fall.fell_now = true;
    w.fall.state = FallDetector::State::kFallen;
  }
};

double get_up_duration_s(KeyframeSequence frames) {
  return KeyframeMotion("x", std::move(frames), kType).duration_s();
}

TEST(MotionSelector, LiesAndGetsUpAsItsGetUpShapeSays) {
  MotionSelector::Params params;
  GetUpParams shape;
  shape.settle_min_s = 0.1;
  shape.squat_s = 0.3;
  shape.back_lift_s = 0.14;
  params.get_up_shape = shape;
  SelectorRig r(kType, params);
  r.knock_down({0, 1, 0});  // face up
  (void)r.step();
  const double lay_s = r.run_while(ActiveMotion::kLying, 5.0);
  EXPECT_NEAR(lay_s, 0.1, 2 * kDt);  // the built-in shapes lie 0.4 s at least
  ASSERT_EQ(r.selector.active(), ActiveMotion::kGetUpBack);
  r.w = still_world(0.0, {0, 0, 9.81});
  const double up_s = r.run_while(ActiveMotion::kGetUpBack, 20.0);
  EXPECT_EQ(r.selector.active(), ActiveMotion::kWalk);
  const double shaped_s = get_up_duration_s(shaped_get_up_back(kType, shape));
  ASSERT_LT(shaped_s, get_up_duration_s(shaped_get_up_back(kType, GetUpParams{})) - 0.5);
  EXPECT_NEAR(up_s, shaped_s, 2 * kDt);
}

TEST(MotionSelector, FallenLyingGetUpFromTheFrontThenWalks) {
  SelectorRig r;
  EXPECT_DOUBLE_EQ(r.step().velocity_radps[0], 0.25);  // the walk drives
  r.knock_down({0, -1, 0});  // face down: the forward axis points at the ground
  EXPECT_EQ(r.step().active, ActiveMotion::kLying);
  const double lay_s = r.run_while(ActiveMotion::kLying, 5.0);
  EXPECT_GE(lay_s, get_up_params(kType).settle_min_s - kDt);
  ASSERT_EQ(r.selector.active(), ActiveMotion::kGetUpFront);
  const int resets = r.resets;
  r.w = still_world(0.0, {0, 0, 9.81});  // the get-up works: upright and still
  const double up_s = r.run_while(ActiveMotion::kGetUpFront, 20.0);
  EXPECT_EQ(r.selector.active(), ActiveMotion::kWalk);
  EXPECT_NEAR(up_s, get_up_duration_s(get_up_front_keyframes(kType)), 2 * kDt);
  EXPECT_EQ(r.selector.get_ups(), 1);
  EXPECT_EQ(r.selector.failed_get_ups(), 0);
  EXPECT_EQ(r.resets, resets + 1);  // the walk starts again from its stand
  EXPECT_DOUBLE_EQ(r.step().velocity_radps[0], 0.25);
}

TEST(MotionSelector, LyingFaceUpGetsUpFromTheBack) {
  SelectorRig r;
  r.knock_down({0, 1, 0});
  (void)r.step();
  r.run_while(ActiveMotion::kLying, 5.0);
  EXPECT_EQ(r.selector.active(), ActiveMotion::kGetUpBack);
}

TEST(MotionSelector, LyingOnASideRollsOverThenGetsUp) {
  SelectorRig r;
  r.knock_down({1, 0, 0});  // the right side up
  (void)r.step();
  r.run_while(ActiveMotion::kLying, 5.0);
  ASSERT_EQ(r.selector.active(), ActiveMotion::kRollOver);
  r.run_while(ActiveMotion::kRollOver, 5.0);
  EXPECT_EQ(r.selector.active(), ActiveMotion::kLying);
  r.w = still_world(kPi / 2, {0, -9.81, 0});  // rolled face down
  r.run_while(ActiveMotion::kLying, 5.0);
  EXPECT_EQ(r.selector.active(), ActiveMotion::kGetUpFront);
}

TEST(MotionSelector, AFailedGetUpLiesDownAndTriesAgain) {
  SelectorRig r;
  r.knock_down({0, -1, 0});
  (void)r.step();
  r.run_while(ActiveMotion::kLying, 5.0);
  ASSERT_EQ(r.selector.active(), ActiveMotion::kGetUpFront);
  r.run_while(ActiveMotion::kGetUpFront, 20.0);  // still lying at the end
  EXPECT_EQ(r.selector.active(), ActiveMotion::kLying);
  EXPECT_EQ(r.selector.failed_get_ups(), 1);
  EXPECT_EQ(r.selector.get_ups(), 0);
  r.w = still_world(kPi / 2, {0, 9.81, 0});  // it fell onto its back this time
  r.run_while(ActiveMotion::kLying, 5.0);
  EXPECT_EQ(r.selector.active(), ActiveMotion::kGetUpBack);
}

TEST(MotionSelector, WalksOnlyOnceTheStandIsSettled) {
  SelectorRig quiet, leaning;
  for (SelectorRig* r : {&quiet, &leaning}) {
    r->knock_down({0, -1, 0});
    (void)r->step();
    r->run_while(ActiveMotion::kLying, 5.0);
    r->w = still_world(0.0, {0, 0, 9.81});
  }
  // Upright (within 25.8 deg) but not settled (above 10 deg); still, so no
  // keyframe holds: only the selector's wait makes the difference.
  leaning.w.trunk.tilt_rad = 0.3;
  const double quiet_s = quiet.run_while(ActiveMotion::kGetUpFront, 20.0);
  const double leaning_s = leaning.run_while(ActiveMotion::kGetUpFront, 20.0);
  EXPECT_EQ(leaning.selector.active(), ActiveMotion::kWalk);  // upright: walks in the end
  EXPECT_EQ(leaning.selector.get_ups(), 1);
  EXPECT_NEAR(leaning_s, quiet_s + MotionSelector::Params{}.stand_wait_max_s, 2 * kDt);
}

TEST(MotionSelector, AFallRequestTipsOverThenLiesDown) {
  SelectorRig r;
  const MotionOutput out = r.step(scenario::FallDirection::kBack);
  EXPECT_EQ(out.active, ActiveMotion::kFall);
  EXPECT_NE(out.velocity_radps[0], 0.25);  // keyframes, not the walk
  r.w.fall.state = FallDetector::State::kFallen;
  EXPECT_EQ(r.step().active, ActiveMotion::kLying);
}

TEST(MotionSelector, AFallThatTipsNothingOverEndsAndWalksOn) {
  SelectorRig r;
  (void)r.step(scenario::FallDirection::kFront);
  const double fall_s = r.run_while(ActiveMotion::kFall, 10.0);
  EXPECT_NEAR(fall_s, MotionSelector::Params{}.fall_timeout_s, 2 * kDt);
  EXPECT_EQ(r.selector.active(), ActiveMotion::kLying);
  r.run_while(ActiveMotion::kLying, 5.0);  // the accelerometer says upright
  EXPECT_EQ(r.selector.active(), ActiveMotion::kWalk);
}

// --- Per robot type: which keyframes each type gets -------------------------

using nao::RobotType;
constexpr RobotType kAllTypes[] = {RobotType::kType0, RobotType::kType1, RobotType::kType2,
                                   RobotType::kType3, RobotType::kType4};

bool same_frames(const KeyframeSequence& a, const KeyframeSequence& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].duration_s != b[k].duration_s ||
        a[k].hold_until_still_max_s != b[k].hold_until_still_max_s ||
        a[k].targets.size() != b[k].targets.size())
      return false;
    for (std::size_t i = 0; i < a[k].targets.size(); ++i)
      if (a[k].targets[i].joint != b[k].targets[i].joint ||
          a[k].targets[i].angle_rad != b[k].targets[i].angle_rad)
        return false;
  }
  return true;
}

/// The target of `joint` in keyframe `k`; NAN when that keyframe does not list it.
double target_deg(const KeyframeSequence& s, std::size_t k, JointId joint) {
  for (const auto& t : s.at(k).targets)
    if (t.joint == joint) return t.angle_rad * 180 / kPi;
  return NAN;
}

using Sequences = std::function<KeyframeSequence(RobotType)>;
const std::vector<Sequences> kAllMotions = {fall_front_keyframes, fall_back_keyframes,
                                            lying_keyframes,      get_up_front_keyframes,
                                            get_up_back_keyframes, roll_over_keyframes};

TEST(GetUpKeyframes, EveryTargetIsAJointOfItsTypeWithinItsLimits) {
  for (const RobotType type : kAllTypes) {
    const nao::RobotModel model = nao::make_robot_model(type);
    for (const auto& motion : kAllMotions)
      for (const auto& frame : motion(type))
        for (const auto& t : frame.targets) {
          ASSERT_TRUE(model.has(t.joint)) << nao::index(t.joint);
          const auto& j = model.joint(t.joint);
          EXPECT_GE(t.angle_rad, j.min_rad - 1e-9) << "type " << int(type) << " joint "
                                                   << nao::index(t.joint);
          EXPECT_LE(t.angle_rad, j.max_rad + 1e-9) << "type " << int(type) << " joint "
                                                   << nao::index(t.joint);
        }
  }
}

TEST(GetUpKeyframes, TheBuiltInKeyframesAreTheTypesShape) {
  for (const RobotType type : kAllTypes) {
    EXPECT_TRUE(same_frames(get_up_front_keyframes(type),
                            shaped_get_up_front(type, get_up_front_params(type))));
    EXPECT_TRUE(same_frames(get_up_back_keyframes(type),
                            shaped_get_up_back(type, get_up_params(type))));
  }
  // Type 4 gets up from the front with type 0's shape, from the back with its own.
  const GetUpParams type0 = get_up_params(RobotType::kType0);
  EXPECT_TRUE(same_frames(get_up_front_keyframes(RobotType::kType4),
                          shaped_get_up_front(RobotType::kType4, type0)));
  EXPECT_FALSE(same_frames(get_up_back_keyframes(RobotType::kType4),
                           shaped_get_up_back(RobotType::kType4, type0)));
  for (const RobotType type : {RobotType::kType0, RobotType::kType1, RobotType::kType2})
    EXPECT_EQ(to_text(get_up_front_params(type)), to_text(get_up_params(type)));
  // Type 0 runs the optimised shape, not the hand-set defaults the others start from.
  EXPECT_NE(to_text(get_up_params(RobotType::kType0)), to_text(GetUpParams{}));
  EXPECT_LT(get_up_duration_s(get_up_back_keyframes(RobotType::kType0)),
            get_up_duration_s(shaped_get_up_back(RobotType::kType0, GetUpParams{})) - 0.5);
}

TEST(GetUpKeyframes, TypeTwoHasTypeZerosGeometryAndItsKeyframes) {
  for (const auto& motion : kAllMotions)
    EXPECT_TRUE(same_frames(motion(RobotType::kType2), motion(RobotType::kType0)));
}

TEST(GetUpKeyframes, TypeFourDiffersFromTheHandSetShapeOnlyInItsRise) {
  const GetUpParams hand_set;
  for (const bool front : {true, false}) {
    const auto shaped = front ? shaped_get_up_front : shaped_get_up_back;
    const KeyframeSequence t0 = shaped(RobotType::kType0, hand_set);
    const KeyframeSequence t4 = shaped(RobotType::kType4, get_up_params(RobotType::kType4));
    ASSERT_EQ(t0.size(), t4.size());
    const std::size_t squat = t0.size() - 3;  // squat, half squat, stand
    for (std::size_t k = 0; k < squat; ++k) EXPECT_TRUE(same_frames({t0[k]}, {t4[k]})) << k;
    // Arms 30 deg down in the squat; a half squat with the trunk nearly upright.
    EXPECT_NEAR(target_deg(t0, squat, JointId::kLShoulderPitch), 0, 1e-9);
    EXPECT_NEAR(target_deg(t4, squat, JointId::kLShoulderPitch), -30, 1e-9);
    EXPECT_NEAR(target_deg(t4, squat, JointId::kLAnklePitch), 75, 1e-9);
    EXPECT_NEAR(target_deg(t0, squat + 1, JointId::kLHipPitch), 60, 1e-9);
    EXPECT_NEAR(target_deg(t4, squat + 1, JointId::kLHipPitch), 46, 1e-9);
    for (std::size_t i = 0; i < t0.back().targets.size(); ++i)
      EXPECT_EQ(t4.back().targets.at(i).angle_rad, t0.back().targets[i].angle_rad) << i;
  }
}

TEST(GetUpKeyframes, LongLimbedTypesOneAndThreeShareTheirOwnFrontFoldAndRise) {
  // t0f, t0b: the hand-set shape the long-limbed types start from.
  const auto t0f = shaped_get_up_front(RobotType::kType0, GetUpParams{});
  const auto t1f = get_up_front_keyframes(RobotType::kType1);
  EXPECT_TRUE(same_frames(t1f, get_up_front_keyframes(RobotType::kType3)));
  EXPECT_TRUE(same_frames(get_up_back_keyframes(RobotType::kType1),
                          get_up_back_keyframes(RobotType::kType3)));
  // After the fold (3 keyframes, on the back now) and lying straight until still
  // (1): type 1's own back get-up; type 0 rises from its V instead (3 + 3).
  const auto t1b = get_up_back_keyframes(RobotType::kType1);
  ASSERT_EQ(t1f.size(), 3 + 1 + t1b.size());
  EXPECT_TRUE(same_frames(KeyframeSequence(t1f.begin() + 4, t1f.end()), t1b));
  EXPECT_NEAR(target_deg(t1f, 3, JointId::kLHipPitch), 0, 1e-9);
  EXPECT_GT(t1f[3].hold_until_still_max_s, 0);
  ASSERT_EQ(t0f.size(), 6u);
  // The fold: arms 30 deg below the shoulders (type 0: forward, under them).
  EXPECT_NEAR(target_deg(t1f, 0, JointId::kLShoulderPitch), 30, 1e-9);
  EXPECT_NEAR(target_deg(t0f, 0, JointId::kLShoulderPitch), 0, 1e-9);
  // Sitting into the V: hips half open, ankles plantar-flexed (type 0: 100 and 0 deg).
  EXPECT_NEAR(target_deg(t1f, 2, JointId::kLHipPitch), 47, 1e-9);
  EXPECT_NEAR(target_deg(t1f, 2, JointId::kRAnklePitch), -20, 1e-9);
  EXPECT_NEAR(target_deg(t0f, 2, JointId::kLHipPitch), 100, 1e-9);
  EXPECT_NEAR(target_deg(t0f, 2, JointId::kLHipYawPitch), -90, 1e-9);
  EXPECT_NEAR(target_deg(t1f, 2, JointId::kRHipYawPitch), -90, 1e-9);
  // The rise: a shallower squat ankle (60 deg, type 0 75 deg), the same stand.
  const std::size_t squat = t1f.size() - 3;
  EXPECT_NEAR(target_deg(t1f, squat, JointId::kLAnklePitch), 60, 1e-9);
  EXPECT_NEAR(target_deg(t0f, t0f.size() - 3, JointId::kLAnklePitch), 75, 1e-9);
  ASSERT_EQ(t1f.back().targets.size(), t0f.back().targets.size());
  for (std::size_t i = 0; i < t1f.back().targets.size(); ++i)
    EXPECT_EQ(t1f.back().targets[i].angle_rad, t0f.back().targets[i].angle_rad) << i;
  // From the back: type 0's roll up to the V, then the long-limbed rise.
  const auto t0b = shaped_get_up_back(RobotType::kType0, GetUpParams{});
  ASSERT_EQ(t1b.size(), t0b.size());
  for (std::size_t k = 0; k + 3 < t0b.size(); ++k)
    EXPECT_TRUE(same_frames({t0b[k]}, {t1b[k]})) << k;
  EXPECT_TRUE(same_frames({t1b[t1b.size() - 3]}, {t1f[squat]}));
}

TEST(MotionSelector, RunsTheGetUpOfItsRobotType) {
  // Type 1's front get-up (fold onto the back, lie, back get-up) lasts 1.8 s longer
  // than type 0's: the selector's get-up takes the duration of its own type's keyframes.
  const double t0_s = get_up_duration_s(get_up_front_keyframes(RobotType::kType0));
  const double t1_s = KeyframeMotion("x", get_up_front_keyframes(RobotType::kType1),
                                     RobotType::kType1).duration_s();
  ASSERT_GT(std::abs(t1_s - t0_s), 3 * kDt);
  SelectorRig r(RobotType::kType1);
  r.knock_down({0, -1, 0});
  (void)r.step();
  (void)r.run_while(ActiveMotion::kLying, 5.0);
  ASSERT_EQ(r.selector.active(), ActiveMotion::kGetUpFront);
  r.w = still_world(0.0, {0, 0, 9.81});
  const double up_s = r.run_while(ActiveMotion::kGetUpFront, 20.0);
  EXPECT_EQ(r.selector.active(), ActiveMotion::kWalk);
  EXPECT_NEAR(up_s, t1_s, 2 * kDt);
}

}  // namespace
}  // namespace rc3d::agent
