// The ball filter's maths: a still ball, a rolling ball, a kicked ball, a pose
// error, and a teammate's ball when the own sighting is stale.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rc3d/soccer/ball_model.hpp"

namespace rc3d::soccer {
namespace {

BallModel::Input seen(double t, const Pose2& pose, const Vec2& ball_field) {
  BallModel::Input in;
  in.t_s = t;
  in.pose = pose;
  in.pose_covariance = Eigen::Matrix3d::Identity() * 1e-4;
  in.seen_robot_m = to_robot(pose, ball_field);
  return in;
}

TEST(BallModel, AStillBallSeenWithNoiseConvergesBelowTheNoise) {
  BallModel m;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.08);
  const Pose2 pose{1.0, 2.0, 0.7};
  const Vec2 ball(3.0, 4.0);
  for (int i = 0; i < 100; ++i) {
    auto in = seen(0.06 * i, pose, ball + Vec2(noise(rng), noise(rng)));
    m.update(in);
  }
  EXPECT_LT((m.output().position_m - ball).norm(), 0.05);
  EXPECT_LT(m.output().velocity_mps.norm(), 0.2);
  EXPECT_TRUE(m.output().known);
  EXPECT_NEAR(m.output().age_s, 0.0, 1e-12);
}

TEST(BallModel, PredictsTheRollAndWhereItStops) {
  BallModel::Params p;
  BallModel m(p);
  const Pose2 pose{0, 0, 0};
  // A ball rolling by the model's own law: x(t) = x0 + v0 (1 - e^{-kt}) / k.
  const double k = p.decay_per_s, v0 = 2.0;
  const auto x_at = [&](double t) { return 1.0 + v0 * (1.0 - std::exp(-k * t)) / k; };
  for (int i = 0; i < 30; ++i) m.update(seen(0.06 * i, pose, {x_at(0.06 * i), 0.5}));
  const double t_end = 0.06 * 29;
  EXPECT_NEAR(m.output().velocity_mps.x(), v0 * std::exp(-k * t_end), 0.15);
  EXPECT_NEAR(m.predict_position(1.0).x(), x_at(t_end + 1.0), 0.15);
  EXPECT_NEAR(m.rest_position().x(), 1.0 + v0 / k, 0.3);
  // Unseen for a while: the estimate keeps rolling.
  BallModel::Input none;
  none.t_s = t_end + 1.0;
  m.update(none);
  EXPECT_NEAR(m.output().position_m.x(), x_at(t_end + 1.0), 0.15);
  EXPECT_NEAR(m.output().age_s, 1.0, 1e-9);
}

TEST(BallModel, AKickedBallIsFollowedAfterAFewRejectedSightings) {
  BallModel::Params p;
  BallModel m(p);
  const Pose2 pose{0, 0, 0};
  for (int i = 0; i < 20; ++i) m.update(seen(0.06 * i, pose, {2.0, 0.0}));
  // The ball jumps 3 m (placed by the referee): rejected, then taken.
  for (int i = 0; i < p.restart_after_rejects; ++i)
    m.update(seen(1.2 + 0.06 * i, pose, {5.0, 0.0}));
  EXPECT_NEAR(m.output().position_m.x(), 5.0, 0.05);
  EXPECT_EQ(m.output().rejected, 0);
}

TEST(BallModel, AWrongHeadingMakesFarSightingsLessTrusted) {
  BallModel m;
  BallModel::Input in = seen(0.0, {0, 0, 0}, {4.0, 0.0});
  m.update(in);
  const double near_var = m.output().position_covariance(1, 1);
  BallModel f;
  in.pose_covariance(2, 2) = 0.01;  // 0.1 rad heading sigma
  f.update(in);
  EXPECT_GT(f.output().position_covariance(1, 1), near_var);
}

TEST(BallModel, ATeammatesBallIsUsedOnlyWhenTheOwnIsStale) {
  BallModel::Params p;
  BallModel m(p);
  const Pose2 pose{0, 0, 0};
  m.update(seen(0.0, pose, {1.0, 1.0}));
  BallModel::Input heard;
  heard.t_s = 0.5;
  heard.heard_field_m = Vec2(6.0, -2.0);
  heard.heard_seen_at_s = 0.45;
  m.update(heard);  // own sighting 0.5 s old: still ours
  EXPECT_NEAR(m.output().position_m.x(), 1.0, 0.1);
  EXPECT_FALSE(m.output().from_teammate);
  heard.t_s = p.stale_s + 0.5;
  heard.heard_seen_at_s = p.stale_s + 0.45;
  m.update(heard);
  EXPECT_TRUE(m.output().from_teammate);
  EXPECT_NEAR(m.output().position_m.x(), 6.0, 1e-9);
  EXPECT_NEAR(m.output().age_s, 0.05, 1e-9);
  // An own sighting takes over again at once.
  m.update(seen(p.stale_s + 0.6, pose, {1.2, 1.0}));
  EXPECT_FALSE(m.output().from_teammate);
  EXPECT_NEAR(m.output().position_m.x(), 1.2, 0.05);
}

}  // namespace
}  // namespace rc3d::soccer
