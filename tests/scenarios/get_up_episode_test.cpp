// Scenario level, in process (simserver-lite's cycle and the agent, rc3d_episode):
// a `fall` to the front and one to the back are each followed by getting up and
// walking again, judged by the server's ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "../temp_dir.hpp"
#include "rc3d/optimize/episode.hpp"

namespace {

using Table = std::vector<std::map<std::string, std::string>>;

Table read_csv(const std::filesystem::path& path) {
  std::ifstream f(path);
  Table rows;
  std::string line;
  std::vector<std::string> header;
  const auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    return cells;
  };
  if (std::getline(f, line)) header = split(line);
  while (std::getline(f, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

double num(const std::map<std::string, std::string>& row, const std::string& key) {
  const auto it = row.find(key);
  return it == row.end() ? NAN : std::stod(it->second);
}

struct Cycle {
  double t_s;
  std::string motion;
  double torso_x_m, torso_y_m, torso_z_m, tilt_rad;
};

/// The agent's log joined with the ground truth of the same server time.
std::vector<Cycle> run(const std::filesystem::path& out, int robot_type = -1) {
  rc3d::optimize::EpisodeOptions o;
  o.robot_type = robot_type;
  o.scenario = std::string(RC3D_SOURCE_DIR) + "/tests/scenarios/files/fall-front-back.yaml";
  o.seed = 3;
  o.out_dir = out.string();
  std::ostringstream err;
  const auto result = rc3d::optimize::run_episode(o, err);
  EXPECT_TRUE(result.completed) << result.error << err.str();
  std::map<long, std::map<std::string, std::string>> truth;
  for (auto& r : read_csv(out / "server_log.csv"))
    truth[std::lround(num(r, "time_s") * 100)] = r;
  std::vector<Cycle> cycles;
  for (const auto& a : read_csv(out / "agent.csv")) {
    const auto gt = truth.find(std::lround(num(a, "server_time_s") * 100));
    if (num(a, "t_s") <= 0 || gt == truth.end()) continue;
    const auto& g = gt->second;
    const double qx = num(g, "torso_qx"), qy = num(g, "torso_qy");
    cycles.push_back({num(a, "t_s"), a.at("motion"), num(g, "torso_x"), num(g, "torso_y"),
                      num(g, "torso_z"),
                      std::acos(std::clamp(1 - 2 * (qx * qx + qy * qy), -1.0, 1.0))});
  }
  return cycles;
}

/// Motions in the order they drove the robot between t0 and t1 (repeats collapsed).
std::vector<std::string> motions(const std::vector<Cycle>& cs, double t0, double t1) {
  std::vector<std::string> seq;
  for (const auto& c : cs)
    if (c.t_s >= t0 && c.t_s < t1 && (seq.empty() || seq.back() != c.motion))
      seq.push_back(c.motion);
  return seq;
}

/// The ground-truth torso was up (z > 0.28 m, tilt < 25 deg) over [t0, t1), and it
/// moved by at least min_d_m (along +x, or in any direction when any_direction).
void expect_walking_upright(const std::vector<Cycle>& cs, double t0, double t1, double min_d_m,
                            bool any_direction = false) {
  double x0 = NAN, x1 = NAN, y0 = NAN, y1 = NAN;
  int n = 0;
  for (const auto& c : cs) {
    if (c.t_s < t0 || c.t_s >= t1) continue;
    ++n;
    EXPECT_EQ(c.motion, "walk") << "t " << c.t_s;
    EXPECT_GT(c.torso_z_m, 0.28) << "t " << c.t_s;
    EXPECT_LT(c.tilt_rad, 25.0 * std::numbers::pi / 180) << "t " << c.t_s;
    if (std::isnan(x0)) x0 = c.torso_x_m, y0 = c.torso_y_m;
    x1 = c.torso_x_m;
    y1 = c.torso_y_m;
  }
  EXPECT_GT(n, static_cast<int>((t1 - t0) / 0.02) - 5);
  EXPECT_GT(any_direction ? std::hypot(x1 - x0, y1 - y0) : x1 - x0, min_d_m);
}

TEST(GetUpEpisode, FallsFrontAndBackAreFollowedByWalking) {
  const rc3d::test::TempDir out;
  ASSERT_FALSE(out.path().empty());
  const std::vector<Cycle> cs = run(out.path());
  ASSERT_FALSE(cs.empty());
  const std::vector<std::string> front = {"walk", "fall", "lying", "get_up_front", "walk"};
  const std::vector<std::string> back = {"walk", "fall", "lying", "get_up_back", "walk"};
  EXPECT_EQ(motions(cs, 1.0, 11.0), front);
  EXPECT_EQ(motions(cs, 10.0, 20.0), back);
  // Down in between: the falls were real (ground truth), not just a motion name.
  const auto lowest_m = [&](double t0, double t1) {
    double z = INFINITY;
    for (const auto& c : cs)
      if (c.t_s >= t0 && c.t_s < t1) z = std::min(z, c.torso_z_m);
    return z;
  };
  EXPECT_LT(lowest_m(2.0, 11.0), 0.12);
  EXPECT_LT(lowest_m(11.0, 20.0), 0.12);
  // Walking upright at the commanded 0.2 m/s before each next event (>= 0.1 m in 2 s).
  expect_walking_upright(cs, 9.0, 11.0, 0.1);
  expect_walking_upright(cs, 18.0, 20.0, 0.1);
}

/// Per fall, from its first `lying` cycle (the fall detector has reported the
/// fall) to the first `walk` after it, s.
std::vector<double> lying_to_walking_s(const std::vector<Cycle>& cs) {
  std::vector<double> spans;
  double lying_t = NAN;
  std::string prev;
  for (const auto& c : cs) {
    if (c.motion == "lying" && prev != "lying" && std::isnan(lying_t)) lying_t = c.t_s;
    if (c.motion == "walk" && !std::isnan(lying_t)) {
      spans.push_back(c.t_s - lying_t);
      lying_t = NAN;
    }
    prev = c.motion;
  }
  return spans;
}

// Type 0's optimised get-ups (./run optimize get-up): from lying down to walking
// again in under 3.2 s from either side. Here (seed 3) the optimised ones take
// 2.98 s (front) and 2.76 s (back), the hand-set ones took 3.38 s and 3.48 s.
TEST(GetUpEpisode, TypeZeroWalksAgainWellUnderTheHandSetTime) {
  constexpr double kLyingToWalkingMax_s = 3.2;
  const rc3d::test::TempDir out;
  ASSERT_FALSE(out.path().empty());
  const std::vector<Cycle> cs = run(out.path());
  const std::vector<double> spans = lying_to_walking_s(cs);
  ASSERT_EQ(spans.size(), 2u);
  for (const double s : spans) EXPECT_LT(s, kLyingToWalkingMax_s);
  expect_walking_upright(cs, 18.0, 20.0, 0.1);
}

// Type 1 (long legs and arms, its own front fold and rise): the front get-up's fold
// tips it over its head onto the back, and the same get-up lies straight and gets
// up from the back, at the first attempt. Walking upright before the second fall
// and at the end (turned round: the roll over the head reverses its heading).
TEST(GetUpEpisode, TypeOneGetsUpFromTheFrontByWayOfItsBack) {
  const rc3d::test::TempDir out;
  ASSERT_FALSE(out.path().empty());
  const std::vector<Cycle> cs = run(out.path(), 1);
  ASSERT_FALSE(cs.empty());
  const std::vector<std::string> front = {"walk", "fall", "lying", "get_up_front", "walk"};
  const std::vector<std::string> back = {"walk", "fall", "lying", "get_up_back", "walk"};
  EXPECT_EQ(motions(cs, 1.0, 11.0), front);
  EXPECT_EQ(motions(cs, 10.8, 20.0), back);
  // Type 1's walk starting from its stand covered about 0.04 m in 18-20 s (seed 3):
  // the check is that it walks upright, not its speed.
  expect_walking_upright(cs, 10.5, 11.0, 0.0, true);
  expect_walking_upright(cs, 18.0, 20.0, 0.02, true);
}

}  // namespace
