// rc3d-walk-csv: runs the walk engine alone (no simulator) through a command
// timeline and writes the data of the paper's Figs. 5, 7, 8 and 9 as CSV:
//   <out>/trajectory.csv  one row per 20 ms cycle: time, walk vector, ZMP
//                         reference, cart-table ZMP, CoM, both soles, support
//   <out>/zmp.csv         one row per preview tick (2 ms): reference and model ZMP
//   <out>/footsteps.csv   every footstep the robot took: time, side, pose
//   <out>/gains.csv       the preview gains G_p(j) of eq. (11)
//
// usage: rc3d-walk-csv [--params FILE] [--out DIR] [--scenario paper1|curved|forward]
//                      [--timeline "t vx vy omega_deg; ..."] | --dump-params

#include "rc3d/walk/params_file.hpp"
#include "rc3d/walk/walk_engine.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

namespace {

using rc3d::walk::WalkCommand;

struct Segment {
  double duration_s;
  WalkCommand command;
};

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<Segment> named_scenario(const std::string& name) {
  if (name == "paper1")  // §3, Fig. 7: forward, side, diagonal back, stop
    return {
        {1.0, {}}, {10.0, {0.5, 0, 0}}, {10.0, {0, 0.3, 0}}, {10.0, {-0.5, -0.3, 0}}, {3.0, {}}};
  if (name == "curved")  // Fig. 8: 0.2 m/s turning 6° per step
    return {{1.0, {}}, {20.0, {0.2, 0, 30 * kDeg}}, {3.0, {}}};
  if (name == "forward")  // Fig. 9: the first steps of the forward walk
    return {{1.0, {}}, {5.0, {0.5, 0, 0}}, {3.0, {}}};
  return {};
}

/// "t vx vy omega_deg; t vx vy omega_deg; ..."
bool parse_timeline(const std::string& text, std::vector<Segment>& out) {
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ';')) {
    std::stringstream s(item);
    Segment seg{};
    double omega_deg = 0;
    if (!(s >> seg.duration_s >> seg.command.vx_mps >> seg.command.vy_mps >> omega_deg))
      return false;
    if (!(seg.duration_s > 0)) return false;
    seg.command.omega_radps = omega_deg * kDeg;
    out.push_back(seg);
  }
  return !out.empty();
}

double yaw_of(const Eigen::Isometry3d& T) {
  return std::atan2(T.linear()(1, 0), T.linear()(0, 0));
}

}  // namespace

int main(int argc, char** argv) {
  std::string params_path, out_dir = "walk-csv", scenario = "paper1", timeline;
  bool dump = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
    if (a == "--params")
      params_path = next();
    else if (a == "--out")
      out_dir = next();
    else if (a == "--scenario")
      scenario = next();
    else if (a == "--timeline")
      timeline = next();
    else if (a == "--dump-params")
      dump = true;
    else {
      std::cerr << "usage: rc3d-walk-csv [--params FILE] [--out DIR] "
                   "[--scenario paper1|curved|forward] [--timeline \"t vx vy omega_deg; ...\"] "
                   "| --dump-params\n";
      return 2;
    }
  }
  rc3d::walk::WalkParams params;
  if (!params_path.empty()) {
    const rc3d::walk::LoadedParams loaded = rc3d::walk::load_walk_params(params_path);
    if (!loaded.ok()) {
      for (const auto& e : loaded.errors) std::cerr << rc3d::walk::to_string(e) << "\n";
      return 1;
    }
    params = loaded.params;
  }
  if (dump) {
    std::cout << rc3d::walk::to_yaml(params);
    return 0;
  }
  std::vector<Segment> segments;
  if (!timeline.empty()) {
    if (!parse_timeline(timeline, segments)) {
      std::cerr << "bad --timeline: expected \"t vx vy omega_deg; ...\" with t > 0\n";
      return 2;
    }
  } else {
    segments = named_scenario(scenario);
    if (segments.empty()) {
      std::cerr << "unknown scenario '" << scenario << "' (paper1, curved, forward)\n";
      return 2;
    }
  }
  auto made = rc3d::walk::WalkEngine::create(params);
  if (auto* errors = std::get_if<rc3d::walk::ParamErrors>(&made)) {
    for (const auto& e : *errors) std::cerr << rc3d::walk::to_string(e) << "\n";
    return 1;
  }
  rc3d::walk::WalkEngine& engine = std::get<rc3d::walk::WalkEngine>(made);

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  std::ofstream traj(out_dir + "/trajectory.csv"), zmp(out_dir + "/zmp.csv"),
      steps(out_dir + "/footsteps.csv"), gains(out_dir + "/gains.csv");
  if (!traj || !zmp || !steps || !gains) {
    std::cerr << "cannot write into " << out_dir << "\n";
    return 1;
  }
  traj << "t_s,vx_mps,vy_mps,omega_radps,zmp_ref_x_m,zmp_ref_y_m,zmp_model_x_m,zmp_model_y_m,"
          "com_x_m,com_y_m,left_x_m,left_y_m,left_z_m,left_yaw_rad,right_x_m,right_y_m,right_z_m,"
          "right_yaw_rad,torso_yaw_rad,support,phase\n";
  zmp << "t_s,zmp_ref_x_m,zmp_ref_y_m\n";
  steps << "t_s,side,x_m,y_m,yaw_rad\n";
  gains << "j,t_s,G_p\n";
  const auto& gp = engine.gains().G_p;
  for (std::size_t j = 0; j < gp.size(); ++j)
    gains << j + 1 << "," << static_cast<double>(j + 1) * engine.tick_s() << "," << gp[j] << "\n";

  const double dt = 0.02;
  double t = 0;
  std::int64_t last_tick = 0;
  std::int64_t last_step_end = -1;
  // Initial stance: both feet.
  {
    const auto& plan = engine.planner().plan();
    steps << 0.0 << ",left," << plan.left_sole.x_m << "," << plan.left_sole.y_m << ","
          << plan.left_sole.yaw_rad << "\n";
    steps << 0.0 << ",right," << plan.right_sole.x_m << "," << plan.right_sole.y_m << ","
          << plan.right_sole.yaw_rad << "\n";
  }
  for (const Segment& seg : segments) {
    for (int c = 0; c < static_cast<int>(std::lround(seg.duration_s / dt)); ++c) {
      const rc3d::walk::WalkEngine::Output out = engine.update(seg.command, {}, dt);
      t += dt;
      const auto& d = out.debug;
      const Eigen::Vector3d l = d.T_ground_sole[0].translation(),
                            r = d.T_ground_sole[1].translation();
      traj << t << "," << d.walk_vector.vx_mps << "," << d.walk_vector.vy_mps << ","
           << d.walk_vector.omega_radps << "," << d.zmp_ref_m.x() << "," << d.zmp_ref_m.y() << ","
           << d.zmp_model_m.x() << "," << d.zmp_model_m.y() << "," << d.com_m.x() << ","
           << d.com_m.y() << "," << l.x() << "," << l.y() << "," << l.z() << ","
           << yaw_of(d.T_ground_sole[0]) << "," << r.x() << "," << r.y() << "," << r.z() << ","
           << yaw_of(d.T_ground_sole[1]) << "," << d.odometry.yaw_rad << ","
           << static_cast<int>(out.support) << "," << static_cast<int>(out.phase) << "\n";
      for (std::int64_t k = last_tick; k < d.tick; ++k) {
        const Eigen::Vector2d z = engine.zmp_reference().sample(d.plan, k);
        zmp << static_cast<double>(k) * engine.tick_s() << "," << z.x() << "," << z.y() << "\n";
      }
      last_tick = d.tick;
      // Footsteps as they land.
      for (int i = 0; i < d.plan.count; ++i) {
        const auto& s = d.plan.steps[static_cast<std::size_t>(i)];
        if (s.kind != rc3d::walk::StepKind::kWalk || s.end_tick > d.tick ||
            s.end_tick <= last_step_end)
          continue;
        steps << static_cast<double>(s.end_tick) * engine.tick_s() << ","
              << (s.swing() == rc3d::nao::Side::kLeft ? "left" : "right") << "," << s.swing_to.x_m
              << "," << s.swing_to.y_m << "," << s.swing_to.yaw_rad << "\n";
        last_step_end = s.end_tick;
      }
    }
  }
  std::cout << "wrote " << out_dir << "/{trajectory,zmp,footsteps,gains}.csv (" << t << " s)\n";
  return 0;
}
