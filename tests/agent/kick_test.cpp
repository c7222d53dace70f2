// The kick motions without a simulator: the parameter text, the keyframes' sole
// poses (leg FK of the IK targets), the mirror between the feet, the pass table,
// and the motion selector's kick states (walk -> stop -> kick -> walk; a fall
// during the kick goes to the get-up) with a stand-in walk.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include "rc3d/agent/kick_keyframes.hpp"
#include "rc3d/agent/motion_selector.hpp"
#include "rc3d/nao/frames.hpp"
#include "rc3d/nao/kinematics.hpp"
#include "rc3d/nao/model.hpp"

namespace rc3d::agent {
namespace {

using nao::JointId;
using nao::Side;
constexpr double kDt = 0.02;
constexpr auto kType = nao::RobotType::kType0;

TEST(KickParams, TextOverridesTheGivenKeysOnly) {
  const KickParams base;
  const auto r =
      parse_kick_params("# a comment\nswing_s: 0.2\n\n  lift_up_m : -0.01  # low\n", base);
  ASSERT_TRUE(std::holds_alternative<KickParams>(r));
  const auto& p = std::get<KickParams>(r);
  EXPECT_DOUBLE_EQ(p.swing_s, 0.2);
  EXPECT_DOUBLE_EQ(p.lift_up_m, -0.01);
  EXPECT_DOUBLE_EQ(p.shift_m, base.shift_m);
}

TEST(KickParams, BadLinesSayWhichAndWhy) {
  const auto error = [](std::string_view text) {
    const auto r = parse_kick_params(text, KickParams{});
    EXPECT_TRUE(std::holds_alternative<KickParamsError>(r)) << text;
    return std::holds_alternative<KickParamsError>(r) ? std::get<KickParamsError>(r)
                                                      : KickParamsError{};
  };
  const auto unknown = error("swing_s: 0.1\nswing_speed: 3\n");
  EXPECT_EQ(unknown.line, 2);
  EXPECT_NE(unknown.reason.find("unknown key 'swing_speed'"), std::string::npos);
  EXPECT_NE(error("swing_s: fast\n").reason.find("not a number"), std::string::npos);
  EXPECT_NE(error("swing_s: 0.001\n").reason.find("out of range"), std::string::npos);
  EXPECT_NE(error("lift_up_m: 0.5\n").reason.find("out of range"), std::string::npos);
  EXPECT_NE(error("lean_deg: nan\n").reason.find("not a number"), std::string::npos);
  EXPECT_EQ(error("swing_s 0.1\n").line, 1);
}

TEST(KickParams, TextRoundTrips) {
  KickParams p;
  p.swing_s = 0.0875;
  p.ball_in_m = -0.0125;
  p.lean_deg = 7.5;
  const auto r = parse_kick_params(to_text(p), KickParams{});
  ASSERT_TRUE(std::holds_alternative<KickParams>(r));
  EXPECT_EQ(to_text(std::get<KickParams>(r)), to_text(p));
}

/// The sole of `side` (body axes) at the end of keyframe `k` (leg FK of its targets).
Eigen::Vector3d sole_at(const KeyframeSequence& s, std::size_t k, Side side) {
  nao::JointAngles q{};
  for (std::size_t i = 0; i <= k; ++i)
    for (const auto& t : s[i].targets)
      q[static_cast<std::size_t>(nao::index(t.joint))] = t.angle_rad;
  const auto g = nao::make_leg_geometry(nao::make_robot_model(kType));
  return nao::to_walk(nao::leg_fk(g, side, nao::leg_angles(q, side))).translation();
}

TEST(KickKeyframes, SolesGoWhereTheShapeSays) {
  KickParams p;  // a shape every pose of which the legs reach without a joint limit
  p.lean_deg = 0.0;
  p.lift_back_m = 0.04;
  p.lift_up_m = 0.04;
  p.swing_forward_m = 0.1;
  p.swing_up_m = 0.04;
  p.contact_up_m = 0.02;
  p.swing_s = 0.16;
  const KeyframeSequence s = kick_keyframes(kType, KickFoot::kRight, p);
  const int n = swing_samples(p);
  ASSERT_EQ(n, 8);
  ASSERT_EQ(s.size(), 5u + n);
  // 0 shift, 1 lift, 2 .. 1 + n the swing, then retract, lower, stand.
  const std::size_t swing_end = 1 + n, lower = 3 + n, stand = 4 + n;
  const Eigen::Vector3d support = sole_at(s, 0, Side::kLeft);
  const Eigen::Vector3d kick0 = sole_at(s, 0, Side::kRight);
  const Eigen::Vector3d stand_r = sole_at(s, stand, Side::kRight);
  EXPECT_NEAR(kick0.y() - stand_r.y(), -p.shift_m, 1e-6);  // soles toward the kicking side
  for (std::size_t k = 0; k <= lower; ++k)  // the support sole stays put through the kick
    EXPECT_LT((sole_at(s, k, Side::kLeft) - support).norm(), 1e-6) << "keyframe " << k;
  const Eigen::Vector3d lift = sole_at(s, 1, Side::kRight) - kick0;
  EXPECT_NEAR(lift.x(), -p.lift_back_m, 1e-6);
  EXPECT_NEAR(lift.z(), p.lift_up_m, 1e-6);
  const Eigen::Vector3d swing = sole_at(s, swing_end, Side::kRight) - kick0;
  EXPECT_NEAR(swing.x(), p.swing_forward_m, 1e-6);
  EXPECT_NEAR(swing.z(), p.swing_up_m, 1e-6);
  // Half way along the swing: lowest, at contact height, half way forward, fastest.
  const Eigen::Vector3d mid = sole_at(s, 1 + n / 2, Side::kRight) - kick0;
  EXPECT_NEAR(mid.z(), p.contact_up_m, 1e-6);
  EXPECT_NEAR(mid.x(), 0.5 * (p.swing_forward_m - p.lift_back_m), 1e-6);
  double step_max = 0.0, step_mid = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double step = (sole_at(s, 1 + i, Side::kRight) - sole_at(s, i, Side::kRight)).x();
    EXPECT_GT(step, 0.0) << "sample " << i;  // always forward
    step_max = std::max(step_max, step);
    if (i == n / 2 || i == n / 2 + 1) step_mid = std::max(step_mid, step);
  }
  EXPECT_DOUBLE_EQ(step_mid, step_max);
  double swing_s = 0.0;
  for (std::size_t k = 2; k <= swing_end; ++k) swing_s += s[k].duration_s;
  EXPECT_NEAR(swing_s, p.swing_s, 1e-9);
  EXPECT_LT((sole_at(s, lower, Side::kRight) - kick0).norm(), 1e-6);  // foot down again
  EXPECT_GT(s[stand].hold_until_still_max_s, 0.0);                    // the stand waits for still
}

/// The left kick of `shape` mirrors the right one: every keyframe's soles and the ball's spot.
void expect_mirrored(const KickShape& shape) {
  const KeyframeSequence r = kick_keyframes(kType, KickFoot::kRight, shape);
  const KeyframeSequence l = kick_keyframes(kType, KickFoot::kLeft, shape);
  ASSERT_EQ(r.size(), l.size());
  for (std::size_t k = 0; k < r.size(); ++k) {
    for (const Side side : {Side::kLeft, Side::kRight}) {
      const Side twin = side == Side::kLeft ? Side::kRight : Side::kLeft;
      const Eigen::Vector3d a = sole_at(r, k, side), b = sole_at(l, k, twin);
      EXPECT_NEAR(a.x(), b.x(), 1e-6) << k;
      EXPECT_NEAR(a.y(), -b.y(), 1e-6) << k;
      EXPECT_NEAR(a.z(), b.z(), 1e-6) << k;
    }
  }
  const Eigen::Vector2d br = kick_ball_position_m(kType, KickFoot::kRight, shape);
  const Eigen::Vector2d bl = kick_ball_position_m(kType, KickFoot::kLeft, shape);
  EXPECT_NEAR(br.x(), bl.x(), 1e-9);
  EXPECT_NEAR(br.y(), -bl.y(), 1e-9);
  EXPECT_LT(br.y(), 0.0);  // in front of the right foot
}

TEST(KickKeyframes, TheLeftKickMirrorsTheRight) { expect_mirrored(long_kick_params(kType)); }

TEST(KickKeyframes, APassSwingsSlowerTheShorterItIsAskedFor) {
  const double s1 = pass_swing_s(kType, 1.0), s2 = pass_swing_s(kType, 2.0);
  const double s29 = pass_swing_s(kType, 2.9);
  EXPECT_GT(s1, s2);
  EXPECT_GT(s2, s29);
  EXPECT_DOUBLE_EQ(pass_swing_s(kType, 0.1), pass_swing_s(kType, 0.2));  // clamped at the ends
  EXPECT_DOUBLE_EQ(pass_swing_s(kType, 40.0), pass_swing_s(kType, 30.0));
  EXPECT_DOUBLE_EQ(pass_swing_s(kType, 40.0), long_kick_params(kType).swing_s);
  const KickShape pass = kick_params_for(kType, {KickFoot::kLeft, 2.0, 0.0});
  ASSERT_TRUE(std::holds_alternative<KickParams>(pass));  // a pass is the IK kick
  EXPECT_DOUBLE_EQ(std::get<KickParams>(pass).swing_s, s2);
  const KickShape pass3 = kick_params_for(kType, {KickFoot::kLeft, kPassMax_m, 0.0});
  ASSERT_TRUE(std::holds_alternative<KickParams>(pass3));
  EXPECT_DOUBLE_EQ(std::get<KickParams>(pass3).swing_s, pass_swing_s(kType, kPassMax_m));
}

TEST(KickShape, APassUpToThreeMetresIsTheIkKickLongerOrNoDistanceTheLiftedKick) {
  for (const double d : {0.5, 2.0, kPassMax_m})
    EXPECT_TRUE(std::holds_alternative<KickParams>(kick_params_for(kType, {KickFoot::kRight, d, 0.0})))
        << d;
  for (const std::optional<double> d : {std::optional<double>{3.5}, std::optional<double>{12.0},
                                        std::optional<double>{}})
    EXPECT_TRUE(
        std::holds_alternative<LiftKickParams>(kick_params_for(kType, {KickFoot::kLeft, d, 0.0})));
  // The long kick's spot is the lifted kick's, whatever the IK kick's is.
  LiftKickParams lift = lift_kick_params(kType);
  const Eigen::Vector2d spot = kick_ball_position_m(kType, KickFoot::kRight, kick_params_for(kType, {}));
  EXPECT_EQ(spot, kick_ball_position_m(kType, KickFoot::kRight, lift));
  lift.ball_forward_m += 0.03;
  EXPECT_NEAR(kick_ball_position_m(kType, KickFoot::kRight, lift).x() - spot.x(), 0.03, 1e-12);
}

TEST(KickShape, TheShapeKeyPicksTheKickAndTheTextRoundTrips) {
  LiftKickParams p;
  p.lean_deg = 7.25;
  p.contact_toe_deg = -12.5;
  const auto r = parse_kick_shape(to_text(p));
  ASSERT_TRUE(std::holds_alternative<KickShape>(r));
  ASSERT_TRUE(std::holds_alternative<LiftKickParams>(std::get<KickShape>(r)));
  EXPECT_EQ(to_text(std::get<LiftKickParams>(std::get<KickShape>(r))), to_text(p));
  const auto ik = parse_kick_shape("swing_s: 0.2\n");  // no shape key: the IK kick
  ASSERT_TRUE(std::holds_alternative<KickShape>(ik));
  ASSERT_TRUE(std::holds_alternative<KickParams>(std::get<KickShape>(ik)));
  EXPECT_DOUBLE_EQ(std::get<KickParams>(std::get<KickShape>(ik)).swing_s, 0.2);
  // An IK key in a lifted kick's text, and an unknown shape, are errors.
  const auto wrong = parse_kick_shape("shape: lift\nlift_up_m: 0.02\n");
  ASSERT_TRUE(std::holds_alternative<KickParamsError>(wrong));
  EXPECT_EQ(std::get<KickParamsError>(wrong).line, 2);
  EXPECT_TRUE(std::holds_alternative<KickParamsError>(parse_kick_shape("shape: chip\n")));
}

TEST(LiftKick, TheSwingPassesLowUnderTheBallAndTheBodyLeansAndExtends) {
  LiftKickParams p;  // reachable without a joint limit
  p.windup_back_m = 0.03;
  p.windup_up_m = 0.04;
  p.windup_toe_deg = 5.0;
  p.contact_up_m = 0.015;
  p.contact_toe_deg = -5.0;
  p.follow_forward_m = 0.1;
  p.follow_up_m = 0.04;
  p.follow_toe_deg = 0.0;
  p.lean_deg = 4.0;
  p.extend_m = 0.01;
  p.swing_s = 0.16;
  const KeyframeSequence s = kick_keyframes(kType, KickFoot::kRight, p);
  const int n = swing_samples(p);
  ASSERT_EQ(s.size(), 5u + n);
  const std::size_t swing_end = 1 + n, lower = 3 + n;
  const Eigen::Vector3d kick0 = sole_at(s, 0, Side::kRight), support0 = sole_at(s, 0, Side::kLeft);
  const Eigen::Vector3d windup = sole_at(s, 1, Side::kRight) - kick0;
  EXPECT_NEAR(windup.x(), -p.windup_back_m, 1e-6);
  EXPECT_NEAR(windup.z(), p.windup_up_m, 1e-6);
  // Half way: the kicking sole at contact height above the support sole, which
  // has moved down (the support leg extends) by half of extend_m.
  const std::size_t mid = 1 + n / 2;
  const Eigen::Vector3d kick_mid = sole_at(s, mid, Side::kRight);
  const Eigen::Vector3d support_mid = sole_at(s, mid, Side::kLeft);
  EXPECT_NEAR(kick_mid.z() - support_mid.z(), p.contact_up_m, 2e-3);  // the lean tilts a little
  const Eigen::Vector3d body_mid =
      Eigen::AngleAxisd(-0.5 * p.lean_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitY()) *
      (support0 - Eigen::Vector3d(0, 0, 0.5 * p.extend_m));
  EXPECT_LT((support_mid - body_mid).norm(), 1e-3);  // the leg IK is exact to under 1 mm here
  EXPECT_GT(support_mid.x(), support0.x());  // leaning forward: the feet move ahead in body axes
  for (int i = 1; i <= n; ++i)  // never lower than the contact
    EXPECT_GT(sole_at(s, 1 + i, Side::kRight).z() - sole_at(s, 1 + i, Side::kLeft).z(),
              p.contact_up_m - 2e-3)
        << i;
  EXPECT_GT((sole_at(s, swing_end, Side::kRight) - kick0).x(), 0.9 * p.follow_forward_m);
  EXPECT_LT((sole_at(s, lower, Side::kRight) - kick0).norm(), 1e-6);  // foot down again
  EXPECT_LT((sole_at(s, lower, Side::kLeft) - support0).norm(), 1e-6);
}

TEST(LiftKick, TheLeftKickMirrorsTheRight) { expect_mirrored(lift_kick_params(kType)); }

WorldState standing_world() {
  WorldState w;
  w.trunk.initialised = true;
  w.acc_mps2 = {0, 0, 9.81};
  for (auto& seen : w.joint_seen) seen = true;
  return w;
}

/// The walk's stand-in: single support while `walking`, double support otherwise.
class SteppingWalk final : public Motion {
 public:
  SteppingWalk(int* resets, bool* walking) : resets_(resets), walking_(walking) {}
  MotionOutput update(const MotionInput& in, double) override {
    MotionOutput o;
    o.velocity_radps.fill(0.25);
    o.odometry = Pose2{};
    last_command_ = in.command;
    o.debug.support = *walking_ ? 1 : 0;
    return o;
  }
  void reset() override { ++*resets_; }
  std::string name() const override { return "stepping walk"; }
  nao::WalkCommand last_command_;

 private:
  int* resets_;
  bool* walking_;
};

struct KickRig {
  KickRig() {
    auto walk = std::make_unique<SteppingWalk>(&resets, &walking);
    fake = walk.get();
    selector = std::make_unique<MotionSelector>(std::move(walk), kType);
  }
  int resets = 0;
  bool walking = true;
  SteppingWalk* fake = nullptr;
  std::unique_ptr<MotionSelector> selector;
  WorldState w = standing_world();

  MotionOutput step(std::optional<KickRequest> kick = {}) {
    nao::WalkCommand forward;
    forward.vx_mps = 0.3;
    MotionOutput out = selector->update({forward, &w, {}, kick}, kDt);
    w.fall.fell_now = false;
    return out;
  }
  int steps_while(ActiveMotion m, int max_steps) {
    int n = 0;
    while (selector->active() == m && n < max_steps) (void)step(), ++n;
    return n;
  }
};

TEST(MotionSelectorKick, StopsTheWalkKicksAndWalksAgain) {
  KickRig r;
  EXPECT_EQ(r.step({KickRequest{}}).active, ActiveMotion::kKickStop);
  EXPECT_TRUE(r.fake->last_command_.is_zero());               // the walk is told to stop
  EXPECT_EQ(r.steps_while(ActiveMotion::kKickStop, 10), 10);  // still stepping: no kick
  r.walking = false;                                          // the walk stands
  const int stand_steps = r.steps_while(ActiveMotion::kKickStop, 100);
  EXPECT_NEAR(stand_steps * kDt, MotionSelector::Params{}.kick_stand_s, 1.5 * kDt);
  ASSERT_EQ(r.selector->active(), ActiveMotion::kKick);
  EXPECT_EQ(r.resets, 0);                                // the walk was not reset for the stop
  const MotionOutput kicking = r.step({KickRequest{}});  // a request while kicking is dropped
  EXPECT_EQ(kicking.active, ActiveMotion::kKick);
  EXPECT_NE(kicking.velocity_radps[0], 0.25);  // the keyframes drive, not the walk
  const double kick_s =
      KeyframeMotion("k", kick_keyframes(kType, KickFoot::kRight, kick_params_for(kType, {})), kType)
          .duration_s();
  const int kick_steps = r.steps_while(ActiveMotion::kKick, 500);
  // The first keyframe cycle only measures the start pose; the last one hands over.
  EXPECT_NEAR((kick_steps + 1) * kDt, kick_s, 3 * kDt);
  EXPECT_EQ(r.selector->active(), ActiveMotion::kWalk);
  EXPECT_EQ(r.resets, 1);  // the walk starts again from the stand
  EXPECT_EQ(r.selector->kicks(), 1);
  EXPECT_FALSE(r.fake->last_command_.is_zero());
  EXPECT_EQ(r.step().active, ActiveMotion::kWalk);  // and no second kick
}

TEST(MotionSelectorKick, AFallDuringTheKickGoesToTheGetUp) {
  KickRig r;
  r.walking = false;
  (void)r.step({KickRequest{KickFoot::kLeft, 5.0, 0.0}});
  r.steps_while(ActiveMotion::kKickStop, 100);
  ASSERT_EQ(r.selector->active(), ActiveMotion::kKick);
  for (int i = 0; i < 20; ++i) (void)r.step();
  r.w.trunk.tilt_rad = std::numbers::pi / 2;
  r.w.acc_mps2 = {0, -9.81, 0};  // face down
  r.w.fall.fell_now = true;
  r.w.fall.state = FallDetector::State::kFallen;
  EXPECT_EQ(r.step().active, ActiveMotion::kLying);
  r.steps_while(ActiveMotion::kLying, 500);
  EXPECT_EQ(r.selector->active(), ActiveMotion::kGetUpFront);
  EXPECT_EQ(r.selector->kicks(), 0);
}

TEST(MotionSelectorKick, ARequestIsDroppedWhenTheWalkDoesNotStop) {
  KickRig r;
  (void)r.step({KickRequest{}});
  const int n = r.steps_while(ActiveMotion::kKickStop, 1000);
  EXPECT_NEAR(n * kDt, MotionSelector::Params{}.kick_stop_max_s, 2 * kDt);
  EXPECT_EQ(r.selector->active(), ActiveMotion::kWalk);
  EXPECT_EQ(r.selector->dropped_kicks(), 1);
  EXPECT_EQ(r.resets, 0);  // walking on, not restarted
}

TEST(MotionSelectorKick, NoKickWhileDown) {
  KickRig r;
  r.w.trunk.tilt_rad = std::numbers::pi / 2;
  r.w.fall.fell_now = true;
  r.w.fall.state = FallDetector::State::kFallen;
  EXPECT_EQ(r.step({KickRequest{}}).active, ActiveMotion::kLying);
  EXPECT_EQ(r.step({KickRequest{}}).active, ActiveMotion::kLying);
}

}  // namespace
}  // namespace rc3d::agent
