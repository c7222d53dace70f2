// The trunk-orientation filter on synthetic IMU data: the same frames and
// timing as the server (torso x right, y forward, z up; ACC +g z upright;
// ACC one step older than GYR).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "rc3d/agent/fall_detector.hpp"
#include "rc3d/agent/orientation_filter.hpp"

namespace rc3d::agent {
namespace {

constexpr double kDt = 0.02;
constexpr double kG = 9.81;
constexpr double kDeg = std::numbers::pi / 180.0;

/// Simulated torso: orientation R_world_torso driven by a body-rate function.
struct SyntheticImu {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q_prev = Eigen::Quaterniond::Identity();
  /// Specific force in the torso frame for orientation `qq` at rest: R^T (0, 0, g).
  static Eigen::Vector3d acc_at(const Eigen::Quaterniond& qq) {
    return qq.conjugate() * Eigen::Vector3d(0, 0, kG);
  }
  /// One step with body rate w (torso frame). Returns {gyro, acc}; acc belongs to
  /// the orientation before the step, as the server samples it pre-physics.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> step(const Eigen::Vector3d& w) {
    q_prev = q;
    const double a = w.norm() * kDt;
    if (a > 0) q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(a, w.normalized()))).normalized();
    return {w, acc_at(q_prev)};
  }
};

/// Pitch forward by `pitch` (robot frame) = negative rotation about torso x (right).
Eigen::Quaterniond lean(double pitch_fwd, double roll_right) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(roll_right, Eigen::Vector3d::UnitY())) *
         Eigen::Quaterniond(Eigen::AngleAxisd(-pitch_fwd, Eigen::Vector3d::UnitX()));
}

TEST(OrientationFilter, UprightAtRestReadsZero) {
  OrientationFilter f;
  for (int i = 0; i < 50; ++i) f.update({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kG)}, kDt);
  EXPECT_NEAR(f.output().pitch_rad, 0, 1e-9);
  EXPECT_NEAR(f.output().roll_rad, 0, 1e-9);
  EXPECT_NEAR(f.output().tilt_rad, 0, 1e-9);
  EXPECT_TRUE(f.output().initialised);
}

TEST(OrientationFilter, StaticTiltConvergesWithTheRightSigns) {
  // Leaning 10 deg forward and 5 deg to the right, at rest.
  const Eigen::Quaterniond q = lean(10 * kDeg, 5 * kDeg);
  const Eigen::Vector3d acc = SyntheticImu::acc_at(q);
  // Forward lean: the up vector in the torso frame points backward (-y).
  ASSERT_LT(acc.y(), 0);
  ASSERT_LT(acc.x(), 0);
  OrientationFilter f;
  // Start from a wrong estimate: first a second of upright readings.
  for (int i = 0; i < 50; ++i) f.update({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kG)}, kDt);
  // Within 0.5 deg after 3 s (the P path), within 0.2 deg after 15 s (bias mode settled).
  for (int i = 0; i < 150; ++i) f.update({Eigen::Vector3d::Zero(), acc}, kDt);
  EXPECT_LT(std::abs(f.output().tilt_rad - std::acos(SyntheticImu::acc_at(q).normalized().z())),
            0.5 * kDeg);
  for (int i = 0; i < 600; ++i) f.update({Eigen::Vector3d::Zero(), acc}, kDt);
  // pitch/roll are the up vector's tilt angles in the sagittal and frontal planes.
  const Eigen::Vector3d up = q.conjugate() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(f.output().pitch_rad, std::atan2(-up.y(), up.z()), 0.2 * kDeg);
  EXPECT_NEAR(f.output().roll_rad, std::atan2(-up.x(), up.z()), 0.2 * kDeg);
  EXPECT_NEAR(f.output().pitch_rad, 10 * kDeg, 1 * kDeg);
  EXPECT_NEAR(f.output().roll_rad, 5 * kDeg, 1 * kDeg);
}

TEST(OrientationFilter, PurePitchAndPureRollSigns) {
  for (const auto& [pitch, roll] : {std::pair{12 * kDeg, 0.0}, std::pair{0.0, -7 * kDeg}}) {
    OrientationFilter f;
    const Eigen::Vector3d acc = SyntheticImu::acc_at(lean(pitch, roll));
    for (int i = 0; i < 100; ++i) f.update({Eigen::Vector3d::Zero(), acc}, kDt);
    EXPECT_NEAR(f.output().pitch_rad, pitch, 1e-6);
    EXPECT_NEAR(f.output().roll_rad, roll, 1e-6);
    EXPECT_NEAR(f.output().tilt_rad, std::abs(pitch + roll), 1e-6);
  }
}

TEST(OrientationFilter, TracksFastMotionThroughTheGyro) {
  // Pitch forward and back at 2 Hz with 8 deg amplitude: the accelerometer alone
  // lags, the gyro integration must carry it.
  SyntheticImu imu;
  OrientationFilter f;
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    const double t = i * kDt;
    const double rate =
        -8 * kDeg * 2 * std::numbers::pi * 2 * std::cos(2 * std::numbers::pi * 2 * t);
    const auto [gyro, acc] = imu.step(Eigen::Vector3d(rate, 0, 0));
    f.update({gyro, acc}, kDt);
    const Eigen::Vector3d up = imu.q.conjugate() * Eigen::Vector3d::UnitZ();
    const double truth = std::atan2(-up.y(), up.z());
    if (i > 25) worst = std::max(worst, std::abs(f.output().pitch_rad - truth));
  }
  EXPECT_LT(worst, 0.3 * kDeg);
}

TEST(OrientationFilter, RejectsGyroBiasAndNoise) {
  // Standing still with a gyro bias of 3 deg/s on two axes and noise on both
  // sensors: raw integration would drift 270 deg in 90 s.
  std::mt19937 rng(7);
  std::normal_distribution<double> gyro_noise(0, 0.02), acc_noise(0, 0.2);
  const Eigen::Vector3d bias(3 * kDeg, -3 * kDeg, 1 * kDeg);
  const Eigen::Quaterniond q = lean(4 * kDeg, -3 * kDeg);
  OrientationFilter f;
  double sq = 0;
  int n = 0;
  Eigen::Quaterniond raw = q;
  for (int i = 0; i < 4500; ++i) {  // 90 s
    const Eigen::Vector3d noise_g(gyro_noise(rng), gyro_noise(rng), gyro_noise(rng));
    const Eigen::Vector3d noise_a(acc_noise(rng), acc_noise(rng), acc_noise(rng));
    const Eigen::Vector3d gyro = bias + noise_g;
    f.update({gyro, SyntheticImu::acc_at(q) + noise_a}, kDt);
    raw = (raw * Eigen::Quaterniond(Eigen::AngleAxisd(gyro.norm() * kDt, gyro.normalized())));
    if (i >= 4000) {
      sq += std::pow(f.output().pitch_rad - 4 * kDeg, 2) +
            std::pow(f.output().roll_rad + 3 * kDeg, 2);
      n += 2;
    }
  }
  EXPECT_LT(std::sqrt(sq / n), 0.5 * kDeg);
  // The bias estimate converges on the observable (horizontal) axes.
  EXPECT_NEAR(f.output().gyro_bias_radps.x(), bias.x(), 0.5 * kDeg);
  EXPECT_NEAR(f.output().gyro_bias_radps.y(), bias.y(), 0.5 * kDeg);
  // Raw integration would be far off: the test would catch a filter that only integrates.
  const Eigen::Vector3d raw_up = raw.conjugate() * Eigen::Vector3d::UnitZ();
  EXPECT_GT(std::acos(std::clamp(raw_up.z(), -1.0, 1.0)), 20 * kDeg);
}

TEST(OrientationFilter, IgnoresImpactSpikes) {
  OrientationFilter f;
  for (int i = 0; i < 100; ++i) f.update({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kG)}, kDt);
  // A foot impact: 40 m/s^2 sideways for one cycle.
  f.update({Eigen::Vector3d::Zero(), Eigen::Vector3d(40, 0, kG)}, kDt);
  EXPECT_LT(f.output().tilt_rad, 0.1 * kDeg);
}

TEST(OrientationFilter, HeadingStartsAtTheBeamAndFollowsYawRate) {
  OrientationFilter f;
  f.reset(30 * kDeg);
  for (int i = 0; i < 10; ++i) f.update({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kG)}, kDt);
  EXPECT_NEAR(f.output().yaw_rad, 30 * kDeg, 1e-6);
  // Turn left (CCW, +z) at 90 deg/s for 1 s.
  for (int i = 0; i < 50; ++i)
    f.update({Eigen::Vector3d(0, 0, 90 * kDeg), Eigen::Vector3d(0, 0, kG)}, kDt);
  EXPECT_NEAR(f.output().yaw_rad, 120 * kDeg, 0.5 * kDeg);
  f.set_yaw(-10 * kDeg);
  EXPECT_NEAR(f.output().yaw_rad, -10 * kDeg, 1e-9);
}

TEST(OrientationFilter, BadDtIsIgnored) {
  OrientationFilter f;
  f.update({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kG)}, kDt);
  const double yaw = f.output().yaw_rad;
  for (const double dt : {0.0, -0.02, 5.0, std::nan("")})
    f.update({Eigen::Vector3d(0, 0, 10), Eigen::Vector3d(0, 0, kG)}, dt);
  EXPECT_DOUBLE_EQ(f.output().yaw_rad, yaw);
}

TEST(FallDetector, DetectsAFallOnceAndRecovers) {
  FallDetector d;
  OrientationFilter f;
  SyntheticImu imu;
  int fell_events = 0;
  // Stand 1 s, then topple forward at 150 deg/s to 90 deg, then lie there 1 s.
  double fell_at = -1;
  for (int i = 0; i < 150; ++i) {
    const double t = i * kDt;
    const Eigen::Vector3d up = imu.q.conjugate() * Eigen::Vector3d::UnitZ();
    const double pitch = std::atan2(-up.y(), up.z());
    const double rate = (t > 1.0 && pitch < 88 * kDeg) ? -150 * kDeg : 0.0;
    const auto [gyro, acc] = imu.step(Eigen::Vector3d(rate, 0, 0));
    f.update({gyro, acc}, kDt);
    const auto& out = d.update({f.output().tilt_rad, acc}, kDt);
    if (t < 1.0) {
      EXPECT_EQ(out.state, FallDetector::State::kUpright);
    }
    if (out.fell_now) {
      ++fell_events;
      fell_at = t;
    }
  }
  EXPECT_EQ(fell_events, 1);
  EXPECT_EQ(d.output().falls, 1);
  EXPECT_EQ(d.output().state, FallDetector::State::kFallen);
  EXPECT_GT(fell_at, 1.3);  // needs 50 deg: 0.33 s at 150 deg/s
  EXPECT_LT(fell_at, 1.7);
  // Put upright again (e.g. a trainer move): recovers after recover_s.
  for (int i = 0; i < 100; ++i) d.update({0.0, Eigen::Vector3d(0, 0, kG)}, kDt);
  EXPECT_EQ(d.output().state, FallDetector::State::kUpright);
  EXPECT_EQ(d.output().falls, 1);
}

TEST(FallDetector, WalkingWobbleIsNoFall) {
  FallDetector d;
  for (int i = 0; i < 500; ++i) {
    const double t = i * kDt;
    const double tilt = 15 * kDeg * std::abs(std::sin(2 * std::numbers::pi * 2.5 * t));
    // Large accelerations while walking: +-4 m/s^2 sideways.
    const Eigen::Vector3d acc(4 * std::sin(2 * std::numbers::pi * 2.5 * t), 0, kG);
    d.update({tilt, acc}, kDt);
    EXPECT_NE(d.output().state, FallDetector::State::kFallen);
  }
  EXPECT_EQ(d.output().falls, 0);
}

TEST(FallDetector, FilterTiltAloneNeedsAccelerometerConfirmation) {
  // A filter glitch to 60 deg while the accelerometer reads upright is not a fall.
  FallDetector d;
  for (int i = 0; i < 50; ++i) d.update({60 * kDeg, Eigen::Vector3d(0, 0, kG)}, kDt);
  EXPECT_EQ(d.output().falls, 0);
}

}  // namespace
}  // namespace rc3d::agent
