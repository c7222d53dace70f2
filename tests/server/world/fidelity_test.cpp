// Fidelity of rc3d::sim::World against the real rcssserver3d: the captures in
// tests/data/rcssserver3d/ are replayed with the same commands and timing and the
// percepts are compared message by message. The measured
// differences are printed; FIDELITY.md tables them.

#include "replay.hpp"

#include "rc3d/parser/server.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace rc3d::sim::test {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
using parser::FootSensor;

std::vector<parser::Perception> real_stream(const Replay& r) {
  std::vector<parser::Perception> s;
  for (const auto& c : r.cycles) s.push_back(c.real);
  return s;
}
std::vector<parser::Perception> sim_stream(const Replay& r) {
  std::vector<parser::Perception> s;
  for (const auto& c : r.cycles) s.push_back(c.sim);
  return s;
}

/// First message index (0-based) with an FRP of `sensor`.
std::optional<std::size_t> first_contact(const std::vector<parser::Perception>& s,
                                         FootSensor sensor) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i].frp(sensor)) return i;
  return std::nullopt;
}

TEST(Fidelity, UnitvelHe1HeadYawTracksCaptureEveryCycle) {
  const Replay r = run_replay("unitvel_he1", nao::RobotType::kType0, 3);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.cycles.size(), 220u);
  double max_diff_deg = 0, max_real_deg = 0;
  std::size_t worst = 0;
  for (std::size_t i = 0; i < r.cycles.size(); ++i) {
    const auto real = r.cycles[i].real.joint(nao::JointId::kHeadYaw);
    const auto sim = r.cycles[i].sim.joint(nao::JointId::kHeadYaw);
    ASSERT_TRUE(real && sim) << "message " << i + 1;
    const double d = std::abs(*real - *sim) * kRadToDeg;
    if (d > max_diff_deg) {
      max_diff_deg = d;
      worst = i + 1;
    }
    max_real_deg = std::max(max_real_deg, std::abs(*real) * kRadToDeg);
  }
  std::printf(
      "[fidelity] unitvel_he1: max |dhj1| = %.4f deg (message %zu), capture peak %.2f deg\n",
      max_diff_deg, worst, max_real_deg);
  RecordProperty("max_abs_dhj1_deg", std::to_string(max_diff_deg));
  EXPECT_GT(max_real_deg, 50.0) << "the capture's head never moved: wrong file?";
  EXPECT_LT(max_diff_deg, 0.2);
}

TEST(Fidelity, StandingFootForcesAndAccelerometerMatchCapture) {
  const Replay r = run_replay("standing", nao::RobotType::kType0, 0);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_GE(r.cycles.size(), 300u);
  const auto real = real_stream(r);
  const auto sim = sim_stream(r);

  // Timing: the init teleport spike (message 3) and the first touch-down agree.
  ASSERT_TRUE(real[2].acc_mps2 && sim[2].acc_mps2);
  std::printf("[fidelity] standing: init spike ACC z real %.3f sim %.3f\n", real[2].acc_mps2->z,
              sim[2].acc_mps2->z);
  EXPECT_NEAR(sim[2].acc_mps2->z, real[2].acc_mps2->z, 0.05);
  const auto real_touch = first_contact(real, FootSensor::kLeftFoot);
  const auto sim_touch = first_contact(sim, FootSensor::kLeftFoot);
  ASSERT_TRUE(real_touch && sim_touch);
  std::printf("[fidelity] standing: first FRP lf in message real %zu sim %zu\n", *real_touch + 1,
              *sim_touch + 1);
  EXPECT_EQ(*real_touch, *sim_touch);

  // After the drop (from message 50 on) the robot stands: compare every message.
  double max_force_rel[2] = {0, 0}, max_acc_z = 0;
  double sum_real_force[2] = {0, 0}, sum_sim_force[2] = {0, 0};
  int n = 0;
  for (std::size_t i = 49; i < r.cycles.size(); ++i, ++n) {
    ASSERT_TRUE(real[i].acc_mps2 && sim[i].acc_mps2);
    max_acc_z = std::max(max_acc_z, std::abs(real[i].acc_mps2->z - sim[i].acc_mps2->z));
    int f = 0;
    for (FootSensor s : {FootSensor::kLeftFoot, FootSensor::kRightFoot}) {
      ASSERT_TRUE(real[i].frp(s)) << "capture lost contact at message " << i + 1;
      ASSERT_TRUE(sim[i].frp(s)) << "sim lost contact at message " << i + 1;
      const double fr = real[i].frp(s)->force_n.z;
      const double fs = sim[i].frp(s)->force_n.z;
      max_force_rel[f] = std::max(max_force_rel[f], std::abs(fs - fr) / std::abs(fr));
      sum_real_force[f] += fr;
      sum_sim_force[f] += fs;
      ++f;
    }
  }
  std::printf(
      "[fidelity] standing (messages 50-%zu): lf z real %.3f sim %.3f N (max rel diff %.4f %%), "
      "rf z real %.3f sim %.3f N (max rel diff %.4f %%), max |dACC z| %.4f m/s^2\n",
      r.cycles.size(), sum_real_force[0] / n, sum_sim_force[0] / n, 100 * max_force_rel[0],
      sum_real_force[1] / n, sum_sim_force[1] / n, 100 * max_force_rel[1], max_acc_z);
  EXPECT_LT(max_force_rel[0], 0.03);
  EXPECT_LT(max_force_rel[1], 0.03);
  EXPECT_LT(max_acc_z, 0.05);
  EXPECT_NEAR(sum_real_force[0] / n, 22.6, 0.5) << "capture is not the standing one";
  EXPECT_GT(r.cycles.back().truth.torso.p_world_m.z(), 0.35) << "sim robot does not stand";
}

TEST(Fidelity, MovingFallsOnTheSameSideAtTheSameTime) {
  const Replay r = run_replay("moving", nao::RobotType::kType0, 1);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto real = real_stream(r);
  const auto sim = sim_stream(r);
  // Search after the drop has settled (message 20).
  const auto t_real = fall_time_s(real, 20);
  const auto t_sim = fall_time_s(sim, 20);
  ASSERT_TRUE(t_real.has_value()) << "the capture does not fall";
  ASSERT_TRUE(t_sim.has_value()) << "the simulated robot does not fall";
  const std::string side_real = lying_side(real);
  const std::string side_sim = lying_side(sim);
  std::printf(
      "[fidelity] moving: fall at %.2f s (real) vs %.2f s (sim) after message 1, "
      "difference %.2f s; lying on: real %s, sim %s\n",
      *t_real, *t_sim, *t_sim - *t_real, side_real.c_str(), side_sim.c_str());
  EXPECT_LT(std::abs(*t_sim - *t_real), 0.3);
  EXPECT_EQ(side_sim, side_real);
  EXPECT_NE(side_real, "upright");

  // Joint tracking before the fall: RMS per joint over messages 3 .. fall.
  const auto fall_index = static_cast<std::size_t>(std::min(*t_real, *t_sim) / kStep_s);
  double worst_rms = 0;
  std::printf("[fidelity] moving: per-joint RMS (deg) before the fall (messages 3-%zu):",
              fall_index + 1);
  for (int j = 0; j < nao::kJointCountNoToes; ++j) {
    const nao::JointId id = nao::joint_at(j);
    double sum = 0;
    int n = 0;
    for (std::size_t i = 2; i < fall_index; ++i) {
      const auto a = real[i].joint(id);
      const auto b = sim[i].joint(id);
      ASSERT_TRUE(a && b);
      sum += (*a - *b) * (*a - *b);
      ++n;
    }
    const double rms_deg = std::sqrt(sum / n) * kRadToDeg;
    worst_rms = std::max(worst_rms, rms_deg);
    std::printf(" %s %.3f", std::string(nao::joint_names(id).perceptor).c_str(), rms_deg);
  }
  std::printf("\n[fidelity] moving: worst per-joint RMS %.4f deg\n", worst_rms);
  EXPECT_LT(worst_rms, 1.0);

  // Every other perceptor, before the fall and over the whole capture.
  for (const bool whole : {false, true}) {
    const std::size_t stop = whole ? r.cycles.size() : fall_index;
    double gyr = 0, acc = 0, frp_f = 0, frp_c = 0;
    int frp_presence_mismatch = 0;
    auto vmax = [](const parser::Vec3& a, const parser::Vec3& b) {
      return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
    };
    for (std::size_t i = 2; i < stop; ++i) {
      gyr = std::max(gyr, vmax(*real[i].gyro_radps, *sim[i].gyro_radps) * kRadToDeg);
      acc = std::max(acc, vmax(*real[i].acc_mps2, *sim[i].acc_mps2));
      for (FootSensor s : {FootSensor::kLeftFoot, FootSensor::kRightFoot}) {
        const auto& a = real[i].frp(s);
        const auto& b = sim[i].frp(s);
        if (a.has_value() != b.has_value()) {
          ++frp_presence_mismatch;
        } else if (a) {
          frp_f = std::max(frp_f, vmax(a->force_n, b->force_n));
          frp_c = std::max(frp_c, vmax(a->point_m, b->point_m));
        }
      }
    }
    std::printf(
        "[fidelity] moving, messages 3-%zu: max |dGYR| %.3f deg/s, max |dACC| %.3f m/s^2, "
        "max |dFRP f| %.3f N, max |dFRP c| %.4f m, FRP present in one only: %d\n",
        stop, gyr, acc, frp_f, frp_c, frp_presence_mismatch);
    if (!whole) {
      EXPECT_EQ(frp_presence_mismatch, 0);
      EXPECT_LT(acc, 0.5);
    }
  }
}

TEST(Fidelity, Type4ToesAndToePressureMatchCapture) {
  const Replay r = run_replay("type4", nao::RobotType::kType4, 2);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto real = real_stream(r);
  const auto sim = sim_stream(r);
  const auto t_real = fall_time_s(real, 20);
  const auto t_sim = fall_time_s(sim, 20);
  const std::size_t end =
      static_cast<std::size_t>(std::min(t_real.value_or(1e9), t_sim.value_or(1e9)) / kStep_s);
  const std::size_t stop = std::min(end, r.cycles.size());
  double worst_rms = 0;
  int toe_frp_real = 0, toe_frp_both = 0;
  for (int j = 0; j < nao::kJointCount; ++j) {
    const nao::JointId id = nao::joint_at(j);
    double sum = 0;
    int n = 0;
    for (std::size_t i = 2; i < stop; ++i) {
      const auto a = real[i].joint(id);
      const auto b = sim[i].joint(id);
      ASSERT_TRUE(a && b) << nao::joint_names(id).perceptor << " message " << i + 1;
      sum += (*a - *b) * (*a - *b);
      ++n;
    }
    worst_rms = std::max(worst_rms, std::sqrt(sum / n) * kRadToDeg);
  }
  for (std::size_t i = 0; i < stop; ++i)
    for (FootSensor s : {FootSensor::kLeftToe, FootSensor::kRightToe}) {
      toe_frp_real += real[i].frp(s) ? 1 : 0;
      toe_frp_both += real[i].frp(s) && sim[i].frp(s) ? 1 : 0;
    }
  std::printf(
      "[fidelity] type4: fall real %s sim %s; worst per-joint RMS %.4f deg over %zu "
      "messages; toe FRP in %d capture messages, %d of them also in sim\n",
      t_real ? std::to_string(*t_real).c_str() : "none",
      t_sim ? std::to_string(*t_sim).c_str() : "none", worst_rms, stop, toe_frp_real, toe_frp_both);
  EXPECT_LT(worst_rms, 1.0);
  EXPECT_GT(toe_frp_real, 0);
  EXPECT_EQ(toe_frp_both, toe_frp_real);
}

}  // namespace
}  // namespace rc3d::sim::test

namespace rc3d::sim::test {
namespace {

/// Worst observed vision differences of one replay, and whether each difference
/// is explained by the real server's noise (protocol.md §5.8.5): a calibration
/// offset of up to 0.005 m per axis (|c| ≤ 0.0087 m) plus gaussian noise, here
/// bounded at 4 σ, plus the 3-decimal rounding of the capture.
struct VisionDiff {
  /// Extra allowance for an uncertain robot pose (moving: the beam pose is
  /// estimated from the capture's own noisy vision), m and deg.
  double pose_uncertainty_m = 0;
  double pose_uncertainty_deg = 0;
  int objects_compared = 0;
  int lines_compared = 0;
  int edge_lines_skipped = 0;  ///< lines within the noise margin of the view edge
  int unexplained = 0;
  double max_d_m = 0, max_theta_deg = 0, max_phi_deg = 0;
  std::string first_unexplained;

  /// Within the angle the noise can move a point of this distance, of the 60°
  /// view edge: there the two servers may decide differently whether it is seen.
  bool near_view_edge(const parser::Polar& seen) const {
    const double margin_deg = 4 * 0.1480 + pose_uncertainty_deg +
                              std::atan2(0.0087 + pose_uncertainty_m, seen.distance_m) * kRadToDeg;
    return std::abs(std::abs(seen.theta_rad) * kRadToDeg - 60) < margin_deg ||
           std::abs(std::abs(seen.phi_rad) * kRadToDeg - 60) < margin_deg;
  }

  /// True if the difference of two sightings of one point is within the noise.
  bool explained(const parser::Polar& real, const parser::Polar& sim) const {
    constexpr double kCal = 0.0087;
    const double d = std::abs(real.distance_m - sim.distance_m);
    const double t =
        std::abs(std::remainder(real.theta_rad - sim.theta_rad, 2 * std::numbers::pi)) * kRadToDeg;
    const double p = std::abs(real.phi_rad - sim.phi_rad) * kRadToDeg;
    const double cal_deg =
        std::atan2(kCal + pose_uncertainty_m, sim.distance_m) * kRadToDeg + pose_uncertainty_deg;
    return d <= kCal + pose_uncertainty_m + 4 * 0.000965 * sim.distance_m + 0.001 &&
           t <= 4 * 0.1480 + cal_deg + 0.001 && p <= 4 * 0.1225 + cal_deg + 0.001;
  }

  void compare(const parser::Polar& real, const parser::Polar& sim, const std::string& what,
               int message) {
    max_d_m = std::max(max_d_m, std::abs(real.distance_m - sim.distance_m));
    max_theta_deg = std::max(
        max_theta_deg,
        std::abs(std::remainder(real.theta_rad - sim.theta_rad, 2 * std::numbers::pi)) * kRadToDeg);
    max_phi_deg = std::max(max_phi_deg, std::abs(real.phi_rad - sim.phi_rad) * kRadToDeg);
    if (!explained(real, sim) && unexplained++ == 0)
      first_unexplained = what + " in message " + std::to_string(message);
  }
};

VisionDiff compare_vision(const Replay& r, std::size_t from,
                          std::size_t to = static_cast<std::size_t>(-1), double pose_m = 0,
                          double pose_deg = 0) {
  VisionDiff diff;
  diff.pose_uncertainty_m = pose_m;
  diff.pose_uncertainty_deg = pose_deg;
  for (std::size_t i = from; i < std::min(to, r.cycles.size()); ++i) {
    const auto& real = r.cycles[i].real;
    const auto& sim = r.cycles[i].sim;
    if (!real.has_vision) continue;
    const int msg = static_cast<int>(i + 1);
    for (std::size_t k = 0; k < parser::kLandmarkCount; ++k) {
      const auto& a = real.vision.landmarks[k];
      const auto& b = sim.vision.landmarks[k];
      const std::string name(parser::kLandmarkNames[k]);
      if (a.has_value() != b.has_value()) {
        // Allowed only at the edge of the view (noise decides there).
        if (!diff.near_view_edge(a ? *a : *b) && diff.unexplained++ == 0)
          diff.first_unexplained = name + " seen by one side only, message " + std::to_string(msg);
        continue;
      }
      if (!a) continue;
      diff.compare(*a, *b, name, msg);
      ++diff.objects_compared;
    }
    if (real.vision.players.size() != sim.vision.players.size()) {
      if (diff.unexplained++ == 0)
        diff.first_unexplained = "player count differs, message " + std::to_string(msg);
    } else {
      for (std::size_t p = 0; p < real.vision.players.size(); ++p)
        for (std::size_t k = 0; k < parser::kBodyPartCount; ++k) {
          const auto& a = real.vision.players[p].parts[k];
          const auto& b = sim.vision.players[p].parts[k];
          if (a && b) {
            diff.compare(*a, *b, std::string(parser::kBodyPartNames[k]), msg);
            ++diff.objects_compared;
          } else if (a.has_value() != b.has_value() && !diff.near_view_edge(a ? *a : *b) &&
                     diff.unexplained++ == 0) {
            diff.first_unexplained =
                "body part seen by one side only, message " + std::to_string(msg);
          }
        }
    }
    // Lines pair up in order. A line lying entirely within the noise margin of the
    // view edge may be seen by one server only: it may be skipped on either side.
    const auto& rl = real.vision.lines;
    const auto& sl = sim.vision.lines;
    auto edge = [&diff](const parser::SeenLine& l) {
      return diff.near_view_edge(l.begin) && diff.near_view_edge(l.end);
    };
    auto same = [&diff](const parser::SeenLine& a, const parser::SeenLine& b) {
      return diff.explained(a.begin, b.begin) && diff.explained(a.end, b.end);
    };
    std::size_t a = 0, b = 0;
    while (a < rl.size() || b < sl.size()) {
      if (a < rl.size() && b < sl.size() && same(rl[a], sl[b])) {
        diff.compare(rl[a].begin, sl[b].begin, "line " + std::to_string(a + 1) + " begin", msg);
        diff.compare(rl[a].end, sl[b].end, "line " + std::to_string(a + 1) + " end", msg);
        ++diff.lines_compared;
        ++a;
        ++b;
      } else if (a < rl.size() && edge(rl[a])) {
        ++diff.edge_lines_skipped;
        ++a;
      } else if (b < sl.size() && edge(sl[b])) {
        ++diff.edge_lines_skipped;
        ++b;
      } else {
        if (a < rl.size() && b < sl.size()) {
          // Same line, different end points: count it (and its numbers) as a difference.
          diff.compare(rl[a].begin, sl[b].begin, "line " + std::to_string(a + 1) + " begin", msg);
          diff.compare(rl[a].end, sl[b].end, "line " + std::to_string(a + 1) + " end", msg);
          ++a;
          ++b;
        } else {
          if (diff.unexplained++ == 0)
            diff.first_unexplained = "line count differs, message " + std::to_string(msg);
          break;
        }
      }
    }
  }
  return diff;
}

void expect_vision_matches(const char* name, int init_index) {
  const Replay r = run_replay(name, nao::RobotType::kType0, init_index);
  ASSERT_TRUE(r.error.empty()) << r.error;
  // From message 3 on: placed by init at a known spot (init has no noise).
  const VisionDiff d = compare_vision(r, 2);
  std::printf(
      "[fidelity] %s vision: %d objects, %d lines compared; max |dd| %.4f m, "
      "max |dtheta| %.3f deg, max |dphi| %.3f deg; %d edge lines left out; %d not explained by "
      "noise%s%s\n",
      name, d.objects_compared, d.lines_compared, d.max_d_m, d.max_theta_deg, d.max_phi_deg,
      d.edge_lines_skipped, d.unexplained, d.unexplained ? ", first: " : "",
      d.first_unexplained.c_str());
  EXPECT_GT(d.objects_compared, 100);
  EXPECT_GT(d.lines_compared, 100);
  EXPECT_EQ(d.unexplained, 0) << d.first_unexplained;
}

TEST(Fidelity, StandingVisionMatchesCaptureWithinTheRealNoise) {
  expect_vision_matches("standing", 0);
}

TEST(Fidelity, UnitvelHe1VisionFollowsTheTurningHead) {
  expect_vision_matches("unitvel_he1", 3);
}

/// The real beam added noise to (-5, 0, 0): estimate where it put the robot from
/// the first See after the beam (message 4), then replay with that pose and
/// compare every See while head pitch/yaw, arms and knees move, until the fall.
void expect_vision_matches_after_beam(const char* name, nao::RobotType type, int init_index) {
  const Replay first = run_replay(name, type, init_index);
  ASSERT_TRUE(first.error.empty()) << first.error;
  ASSERT_TRUE(first.cycles[3].real.has_vision);
  const BeamPose pose = fit_pose_from_vision(first.cycles[3].real.vision);
  std::printf(
      "[fidelity] %s: the real beam put the robot at (%.3f, %.3f) facing %.2f deg "
      "(noise-free target (-5, 0) facing 0)\n",
      name, pose.x_m, pose.y_m, pose.yaw_rad * kRadToDeg);
  // Within the beam noise of protocol.md §6.2: ±0.05 m, ±10°.
  EXPECT_NEAR(pose.x_m, -5.0, 0.06);
  EXPECT_NEAR(pose.y_m, 0.0, 0.06);
  EXPECT_NEAR(pose.yaw_rad * kRadToDeg, 0.0, 10.5);
  const Replay r = run_replay(name, type, init_index, pose);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto fall = fall_time_s(real_stream(r), 20);
  ASSERT_TRUE(fall.has_value());
  const auto to = static_cast<std::size_t>(*fall / kStep_s);
  // The fitted pose is uncertain by about 2 cm and 0.1° (distance noise of the
  // flags 2 cm at 20 m, the ball's 0.5 cm at 5 m, the 5 mm calibration offset).
  const VisionDiff d = compare_vision(r, 3, to, 0.02, 0.1);
  std::printf(
      "[fidelity] %s vision (messages 4-%zu): %d objects, %d lines compared; max |dd| "
      "%.4f m, max |dtheta| %.3f deg, max |dphi| %.3f deg; %d edge lines left out; %d not "
      "explained by noise%s%s\n",
      name, to, d.objects_compared, d.lines_compared, d.max_d_m, d.max_theta_deg, d.max_phi_deg,
      d.edge_lines_skipped, d.unexplained, d.unexplained ? ", first: " : "",
      d.first_unexplained.c_str());
  EXPECT_GT(d.objects_compared, 100);
  EXPECT_EQ(d.unexplained, 0) << d.first_unexplained;
}

TEST(Fidelity, MovingVisionMatchesOnceTheBeamNoiseIsKnown) {
  expect_vision_matches_after_beam("moving", nao::RobotType::kType0, 1);
}

TEST(Fidelity, Type4VisionMatchesOnceTheBeamNoiseIsKnown) {
  expect_vision_matches_after_beam("type4", nao::RobotType::kType4, 2);
}

}  // namespace
}  // namespace rc3d::sim::test

namespace rc3d::sim::test {
namespace {

/// Numbers and the text between them of a percept message.
struct Tokens {
  std::vector<double> numbers;
  std::string skeleton;  ///< the message with every number replaced by '#'
};

Tokens tokenize_numbers(const std::string& text) {
  Tokens t;
  std::string number;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? text[i] : ' ';
    if ((c >= '0' && c <= '9') || c == '.' || (c == '-' && number.empty())) {
      number += c;
      continue;
    }
    if (!number.empty()) {
      t.numbers.push_back(std::stod(number));
      t.skeleton += '#';
      number.clear();
    }
    t.skeleton += c;
  }
  return t;
}

/// Writes both percepts in the capture's 3-decimal text form (the See of the
/// capture is used for both: it carries the real noise) and compares them.
void expect_whole_percepts_match(const char* name, nao::RobotType type, int init_index,
                                 double min_fraction) {
  const Replay r = run_replay(name, type, init_index);
  ASSERT_TRUE(r.error.empty()) << r.error;
  int within_last_digit = 0;
  double worst = 0;
  for (std::size_t i = 0; i < r.cycles.size(); ++i) {
    const parser::Perception& real = r.cycles[i].real;
    parser::Perception sim = r.cycles[i].sim;
    sim.time_s = real.time_s;
    sim.game_state = real.game_state;
    sim.hear = real.hear;
    if (real.has_vision) sim.vision = real.vision;
    const Tokens a = tokenize_numbers(parser::write_perception(real, 3));
    const Tokens b = tokenize_numbers(parser::write_perception(sim, 3));
    // Same predicates in the same order (FRP present in exactly the same messages).
    ASSERT_EQ(a.skeleton, b.skeleton) << name << " message " << i + 1;
    double d = 0;
    for (std::size_t k = 0; k < a.numbers.size(); ++k)
      d = std::max(d, std::abs(a.numbers[k] - b.numbers[k]));
    worst = std::max(worst, d);
    within_last_digit += d <= 0.0015 ? 1 : 0;
  }
  const double fraction =
      static_cast<double>(within_last_digit) / static_cast<double>(r.cycles.size());
  std::printf(
      "[fidelity] %s: %d of %zu whole percepts (GYR, ACC, HJ, FRP) equal to the capture "
      "within one unit of its 3rd decimal; worst number difference %.3f\n",
      name, within_last_digit, r.cycles.size(), worst);
  EXPECT_GE(fraction, min_fraction);
}

TEST(Fidelity, StandingWholePerceptsMatchToTheLastDigit) {
  expect_whole_percepts_match("standing", nao::RobotType::kType0, 0, 0.95);
}

TEST(Fidelity, UnitvelHe1WholePerceptsMatchToTheLastDigit) {
  expect_whole_percepts_match("unitvel_he1", nao::RobotType::kType0, 3, 0.95);
}

}  // namespace
}  // namespace rc3d::sim::test
