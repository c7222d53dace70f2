// The pose EKF: sightings made from a known true pose, odometry with a bias,
// kidnaps, wrong identities, lines only.
#include "rc3d/agent/localizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "rc3d/nao/world.hpp"

namespace rc3d::agent {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d level_of(const Pose2& truth, const Eigen::Vector3d& world) {
  const Eigen::Vector2d d = world.head<2>() - Eigen::Vector2d(truth.x_m, truth.y_m);
  const Eigen::Vector2d r = Eigen::Rotation2Dd(-truth.yaw_rad) * d;
  return {r.x(), r.y(), world.z() - 0.5};
}

/// What a camera with a `half_view_rad` cone around the heading sees of the
/// named landmarks, with range and bearing noise.
Sightings see_landmarks(const Pose2& truth, double half_view_rad, std::mt19937& rng,
                        double range_frac = 0.003, double bearing_rad = 0.005) {
  std::normal_distribution<double> g(0, 1);
  Sightings s;
  for (const nao::Landmark& lm : nao::kLandmarks) {
    const Eigen::Vector3d w(lm.p_world_m.x, lm.p_world_m.y, lm.p_world_m.z);
    const Eigen::Vector3d l = level_of(truth, w);
    const double bearing = std::atan2(l.y(), l.x()) + bearing_rad * g(rng);
    if (std::abs(std::atan2(l.y(), l.x())) > half_view_rad) continue;
    const double r = l.head<2>().norm() * (1 + range_frac * g(rng));
    s.landmarks.push_back({w, {r * std::cos(bearing), r * std::sin(bearing), l.z()}});
  }
  return s;
}

double position_error(const Localizer& loc, const Pose2& truth) {
  return std::hypot(loc.output().pose.x_m - truth.x_m, loc.output().pose.y_m - truth.y_m);
}

/// Walks a circle at 0.5 m/s for `seconds`; the odometry over-reports steps by
/// 20 % and turns by 5 %; every third cycle the camera sees what `view` gives.
struct CircleWalk {
  Pose2 truth{-8.0, 0.0, 0.0};
  Pose2 odometry{};
  double rms_m = 0.0, max_m = 0.0, rms_yaw_rad = 0.0;

  template <class View>
  void run(Localizer& loc, double seconds, View view) {
    const double dt = 0.02, v = 0.5, w = 0.1;
    double sum = 0, sum_yaw = 0;
    int n = 0;
    for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
      // Truth and odometry advance; the odometry is in its own frame.
      truth.x_m += v * dt * std::cos(truth.yaw_rad);
      truth.y_m += v * dt * std::sin(truth.yaw_rad);
      truth.yaw_rad += w * dt;
      odometry.x_m += 1.2 * v * dt * std::cos(odometry.yaw_rad);
      odometry.y_m += 1.2 * v * dt * std::sin(odometry.yaw_rad);
      odometry.yaw_rad += 1.05 * w * dt;
      Localizer::Input in;
      in.odometry = odometry;
      in.walking = true;
      const Sightings s = view(truth, k);
      if (k % 3 == 0) in.sightings = &s;
      loc.update(in, dt);
      const double e = position_error(loc, truth);
      const double ey = std::remainder(loc.output().pose.yaw_rad - truth.yaw_rad, 2 * kPi);
      sum += e * e;
      sum_yaw += ey * ey;
      max_m = std::max(max_m, e);
      ++n;
    }
    rms_m = std::sqrt(sum / n);
    rms_yaw_rad = std::sqrt(sum_yaw / n);
  }
};

TEST(Localizer, LandmarksHoldThePoseWhereOdometryDrifts) {
  std::mt19937 rng(5);
  CircleWalk blind, seeing;
  Localizer a, b;
  a.reset(blind.truth);
  b.reset(seeing.truth);
  blind.run(a, 30.0, [](const Pose2&, int) { return Sightings{}; });
  seeing.run(b, 30.0, [&](const Pose2& t, int) { return see_landmarks(t, 1.6, rng); });
  // Odometry alone: 20 % too long steps over 15 m walked.
  EXPECT_GT(blind.max_m, 1.0);
  EXPECT_LT(seeing.rms_m, 0.10);
  EXPECT_LT(seeing.max_m, 0.25);
  EXPECT_LT(seeing.rms_yaw_rad, 3.0 * kPi / 180);
  // The covariance says how sure it is: about the size of the error, not 10x off.
  const double sigma = std::sqrt(b.output().covariance(0, 0) + b.output().covariance(1, 1));
  EXPECT_LT(sigma, 0.3);
  EXPECT_GT(sigma, 0.005);
}

TEST(Localizer, AKidnappedRobotIsFoundAgainFromTwoLandmarks) {
  std::mt19937 rng(7);
  Localizer loc;
  loc.reset({-10.0, 0.0, 0.0});
  const Pose2 truth{-6.0, 3.0, 0.5};  // 5 m away, turned: every sighting fails the gate
  bool relocalised = false;
  for (int k = 0; k < 30; ++k) {
    const Sightings s = see_landmarks(truth, 1.6, rng);
    Localizer::Input in;
    in.sightings = &s;
    relocalised |= loc.update(in, 0.06).relocalised;
  }
  EXPECT_TRUE(relocalised);
  EXPECT_LT(position_error(loc, truth), 0.1);
  EXPECT_NEAR(std::remainder(loc.output().pose.yaw_rad - truth.yaw_rad, 2 * kPi), 0.0, 0.03);
}

TEST(Localizer, AWrongIdentityIsRejectedByTheGate) {
  std::mt19937 rng(1);
  Localizer loc;
  const Pose2 truth{-10.0, 0.0, 0.0};
  loc.reset(truth);
  Sightings s = see_landmarks(truth, 1.6, rng, 0.0, 0.0);
  ASSERT_GE(s.landmarks.size(), 2u);
  // The first sighting claims to be a flag 20 m away from where it was seen.
  s.landmarks[0].world_m.y() -= 20.0;
  Localizer::Input in;
  in.sightings = &s;
  const Localizer::Output& out = loc.update(in, 0.02);
  EXPECT_EQ(out.rejected, 1);
  EXPECT_EQ(out.landmarks_used, static_cast<int>(s.landmarks.size()) - 1);
  EXPECT_LT(position_error(loc, truth), 0.01);
}

TEST(Localizer, FieldLinesCorrectTheDistanceAcrossThem) {
  // Facing the centre line from 0.5 m on its +x side (heading pi); the estimate
  // starts 0.2 m too far. Seeing the centre line fixes x, not y (along the line).
  Localizer::Params p;
  p.init_sigma_xy_m = 0.3;
  Localizer loc(p);
  const Pose2 truth{0.5, 4.0, kPi};
  loc.reset({0.7, 4.0, kPi});
  Sightings s;
  s.lines.push_back({level_of(truth, {0, 3.0, 0}), level_of(truth, {0, 5.0, 0})});
  for (int k = 0; k < 10; ++k) {
    Localizer::Input in;
    in.sightings = &s;
    loc.update(in, 0.06);
  }
  EXPECT_GT(loc.output().line_points_used, 0);
  EXPECT_NEAR(loc.output().pose.x_m, 0.5, 0.02);
  EXPECT_NEAR(loc.output().pose.y_m, 4.0, 0.02);
  // A segment that matches no field line changes nothing.
  Localizer other(p);
  other.reset({0.7, 4.0, kPi});
  Sightings nowhere;
  nowhere.lines.push_back({level_of(truth, {6, 6.0, 0}), level_of(truth, {7, 7.0, 0})});
  Localizer::Input in;
  in.sightings = &nowhere;
  EXPECT_EQ(other.update(in, 0.06).line_points_used, 0);
  EXPECT_NEAR(other.output().pose.x_m, 0.7, 1e-12);
}

TEST(Localizer, SightingsOfSeeNameAbsoluteLandmarksInTheOwnTeamFrame) {
  // One flag straight ahead, 5 m, seen by a camera at the level frame's origin.
  parser::Vision v;
  v.landmarks[static_cast<std::size_t>(parser::Landmark::kF1R)] = parser::Polar{5.0, 0.0, 0.0};
  const CameraPose camera{Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                          Eigen::Vector3d::Zero()};
  const Sightings left = sightings_of(v, camera, 40.0, parser::TeamSide::kLeft);
  const Sightings right = sightings_of(v, camera, 40.0, parser::TeamSide::kRight);
  ASSERT_EQ(left.landmarks.size(), 1u);
  ASSERT_EQ(right.landmarks.size(), 1u);
  EXPECT_NEAR(left.landmarks[0].world_m.x(), 15.0, 1e-12);  // F1R at (15, 10)
  EXPECT_NEAR(left.landmarks[0].world_m.y(), 10.0, 1e-12);
  EXPECT_NEAR(right.landmarks[0].world_m.x(), -15.0, 1e-12);  // the right team's own frame
  EXPECT_NEAR(right.landmarks[0].world_m.y(), -10.0, 1e-12);
  EXPECT_NEAR(left.landmarks[0].level_m.x(), 5.0, 1e-9);  // camera forward = level x
  EXPECT_NEAR(left.landmarks[0].level_m.y(), 0.0, 1e-9);
  // Too far: dropped.
  EXPECT_TRUE(sightings_of(v, camera, 4.0).landmarks.empty());
}

TEST(Localizer, WhileDownSightingsWaitAndTheTurnComesInWhenUpAgain) {
  std::mt19937 rng(2);
  Localizer loc;
  const Pose2 start{-10.0, 0.0, 0.0};
  loc.reset(start);
  Localizer::Input in;
  in.imu_yaw_rad = 0.0;
  loc.update(in, 0.02);
  // Falling and lying: the gyro heading swings (a torso lying face down has no
  // meaningful heading) and a sighting made from a wrong pose arrives.
  in.upright = false;
  in.fell_now = true;
  const Sightings bogus = see_landmarks({-6.0, 3.0, 2.0}, 3.2, rng);
  in.sightings = &bogus;
  for (double yaw : {1.5, -2.5, 3.0, 0.4}) {
    in.imu_yaw_rad = yaw;
    EXPECT_EQ(loc.update(in, 0.02).landmarks_used, 0);
    in.fell_now = false;
  }
  EXPECT_NEAR(loc.output().pose.x_m, start.x_m, 1e-9);
  EXPECT_NEAR(loc.output().pose.yaw_rad, 0.0, 1e-9);
  // Up again, 0.4 rad turned over the whole episode: that is what the heading takes.
  in.upright = true;
  in.sightings = nullptr;
  loc.update(in, 0.02);
  EXPECT_NEAR(loc.output().pose.yaw_rad, 0.4, 1e-9);  // the turn made while down
  in.imu_yaw_rad = 0.45;
  loc.update(in, 0.02);
  EXPECT_NEAR(loc.output().pose.yaw_rad, 0.45, 1e-9);
  // And it is less sure of where it is than before the fall.
  EXPECT_GT(loc.output().covariance(0, 0), 0.1 * 0.1);
}

TEST(Localizer, AnOdometryResetIsNotAStep) {
  Localizer loc;
  loc.reset({-10.0, 0.0, 0.0});
  Localizer::Input in;
  in.odometry = Pose2{3.0, 1.0, 0.0};  // first sample: nothing to integrate yet
  loc.update(in, 0.02);
  in.odometry = Pose2{3.01, 1.0, 0.0};
  loc.update(in, 0.02);
  EXPECT_NEAR(loc.output().pose.x_m, -9.99, 1e-9);
  in.odometry = Pose2{0.0, 0.0, 0.0};  // the motion was reset
  loc.update(in, 0.02);
  EXPECT_NEAR(loc.output().pose.x_m, -9.99, 1e-9);
}

}  // namespace
}  // namespace rc3d::agent
