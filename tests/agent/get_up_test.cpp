// Keyframe motions (interpolation, holding until still) and the motion selector's
// fall states (walk -> lying -> get up -> walk; a failed get-up retries), with a
// stand-in walk and a world state set by hand: no simulator.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rc3d/agent/get_up_keyframes.hpp"
#include "rc3d/agent/keyframe_motion.hpp"
#include "rc3d/agent/motion_selector.hpp"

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
    out = m.update({{}, &w, {}}, kDt);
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
  for (int i = 0; i < 50; ++i) (void)m.update({{}, &w, {}}, kDt);  // 1 s: held
  EXPECT_FALSE(m.finished());
  w.gyro_radps.setZero();
  for (int i = 0; i < 12 && !m.finished(); ++i) (void)m.update({{}, &w, {}}, kDt);
  EXPECT_TRUE(m.finished());
  // With a still body from the start there is no hold at all.
  m.reset();
  for (int i = 0; i < 22 && !m.finished(); ++i) (void)m.update({{}, &w, {}}, kDt);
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
  int resets = 0;
  MotionSelector selector{std::make_unique<FakeWalk>(&resets), kType};
  WorldState w = still_world(0.0, {0, 0, 9.81});
  double t_s = 0.0;

  MotionOutput step(std::optional<scenario::FallDirection> request = {}) {
    t_s += kDt;
    MotionOutput out = selector.update({{}, &w, request}, kDt);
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

TEST(MotionSelector, FallenLyingGetUpFromTheFrontThenWalks) {
  SelectorRig r;
  EXPECT_DOUBLE_EQ(r.step().velocity_radps[0], 0.25);  // the walk drives
  r.knock_down({0, -1, 0});  // face down: the forward axis points at the ground
  EXPECT_EQ(r.step().active, ActiveMotion::kLying);
  const double lay_s = r.run_while(ActiveMotion::kLying, 5.0);
  EXPECT_GE(lay_s, MotionSelector::Params{}.settle_min_s - kDt);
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

}  // namespace
}  // namespace rc3d::agent
