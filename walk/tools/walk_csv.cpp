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
#include <optional>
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

struct CommandLine {
  std::string params_path;
  std::string out_dir = "walk-csv";
  std::string scenario = "paper1";
  std::string timeline;
  bool dump = false;
};

/// The flags, or nullopt (after the usage text) when one is unknown.
std::optional<CommandLine> parse_command_line(int argc, char** argv) {
  CommandLine c;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
    if (a == "--params")
      c.params_path = next();
    else if (a == "--out")
      c.out_dir = next();
    else if (a == "--scenario")
      c.scenario = next();
    else if (a == "--timeline")
      c.timeline = next();
    else if (a == "--dump-params")
      c.dump = true;
    else {
      std::cerr << "usage: rc3d-walk-csv [--params FILE] [--out DIR] "
                   "[--scenario paper1|curved|forward] [--timeline \"t vx vy omega_deg; ...\"] "
                   "| --dump-params\n";
      return std::nullopt;
    }
  }
  return c;
}

/// The --timeline segments, else the named scenario's; empty (after a message) when bad.
std::vector<Segment> segments_of(const CommandLine& c) {
  std::vector<Segment> segments;
  if (!c.timeline.empty()) {
    if (!parse_timeline(c.timeline, segments)) {
      std::cerr << "bad --timeline: expected \"t vx vy omega_deg; ...\" with t > 0\n";
      return {};
    }
    return segments;
  }
  segments = named_scenario(c.scenario);
  if (segments.empty())
    std::cerr << "unknown scenario '" << c.scenario << "' (paper1, curved, forward)\n";
  return segments;
}

/// The four CSV files of the header comment, written as the engine runs.
class FigureFiles {
 public:
  explicit FigureFiles(const std::string& out_dir)
      : traj_(out_dir + "/trajectory.csv"),
        zmp_(out_dir + "/zmp.csv"),
        steps_(out_dir + "/footsteps.csv"),
        gains_(out_dir + "/gains.csv") {}
  bool ok() const { return traj_ && zmp_ && steps_ && gains_; }

  /// Headers, the preview gains and both feet of the initial stance.
  void start(const rc3d::walk::WalkEngine& engine) {
    traj_ << "t_s,vx_mps,vy_mps,omega_radps,zmp_ref_x_m,zmp_ref_y_m,zmp_model_x_m,zmp_model_y_m,"
             "com_x_m,com_y_m,left_x_m,left_y_m,left_z_m,left_yaw_rad,right_x_m,right_y_m,"
             "right_z_m,right_yaw_rad,torso_yaw_rad,support,phase\n";
    zmp_ << "t_s,zmp_ref_x_m,zmp_ref_y_m\n";
    steps_ << "t_s,side,x_m,y_m,yaw_rad\n";
    gains_ << "j,t_s,G_p\n";
    const auto& gp = engine.gains().G_p;
    for (std::size_t j = 0; j < gp.size(); ++j)
      gains_ << j + 1 << "," << static_cast<double>(j + 1) * engine.tick_s() << "," << gp[j]
             << "\n";
    const auto& plan = engine.planner().plan();
    steps_ << 0.0 << ",left," << plan.left_sole.x_m << "," << plan.left_sole.y_m << ","
           << plan.left_sole.yaw_rad << "\n";
    steps_ << 0.0 << ",right," << plan.right_sole.x_m << "," << plan.right_sole.y_m << ","
           << plan.right_sole.yaw_rad << "\n";
  }

  /// One cycle at time t_s: its trajectory row, the preview ticks it ran and
  /// the footsteps that landed in it.
  void cycle(const rc3d::walk::WalkEngine& engine, const rc3d::walk::WalkEngine::Output& out,
             double t_s) {
    const auto& d = out.debug;
    const Eigen::Vector3d l = d.T_ground_sole[0].translation();
    const Eigen::Vector3d r = d.T_ground_sole[1].translation();
    traj_ << t_s << "," << d.walk_vector.vx_mps << "," << d.walk_vector.vy_mps << ","
          << d.walk_vector.omega_radps << "," << d.zmp_ref_m.x() << "," << d.zmp_ref_m.y() << ","
          << d.zmp_model_m.x() << "," << d.zmp_model_m.y() << "," << d.com_m.x() << ","
          << d.com_m.y() << "," << l.x() << "," << l.y() << "," << l.z() << ","
          << yaw_of(d.T_ground_sole[0]) << "," << r.x() << "," << r.y() << "," << r.z() << ","
          << yaw_of(d.T_ground_sole[1]) << "," << d.odometry.yaw_rad << ","
          << static_cast<int>(out.support) << "," << static_cast<int>(out.phase) << "\n";
    for (std::int64_t k = last_tick_; k < d.tick; ++k) {
      const Eigen::Vector2d z = engine.zmp_reference().sample(d.plan, k);
      zmp_ << static_cast<double>(k) * engine.tick_s() << "," << z.x() << "," << z.y() << "\n";
    }
    last_tick_ = d.tick;
    for (int i = 0; i < d.plan.count; ++i) {
      const auto& s = d.plan.steps[static_cast<std::size_t>(i)];
      if (s.kind != rc3d::walk::StepKind::kWalk || s.end_tick > d.tick ||
          s.end_tick <= last_step_end_)
        continue;
      steps_ << static_cast<double>(s.end_tick) * engine.tick_s() << ","
             << (s.swing() == rc3d::nao::Side::kLeft ? "left" : "right") << "," << s.swing_to.x_m
             << "," << s.swing_to.y_m << "," << s.swing_to.yaw_rad << "\n";
      last_step_end_ = s.end_tick;
    }
  }

 private:
  std::ofstream traj_, zmp_, steps_, gains_;
  std::int64_t last_tick_ = 0;
  std::int64_t last_step_end_ = -1;
};

}  // namespace

int main(int argc, char** argv) {
  const std::optional<CommandLine> cli = parse_command_line(argc, argv);
  if (!cli) return 2;
  rc3d::walk::WalkParams params;
  if (!cli->params_path.empty()) {
    const rc3d::walk::LoadedParams loaded = rc3d::walk::load_walk_params(cli->params_path);
    if (!loaded.ok()) {
      for (const auto& e : loaded.errors) std::cerr << rc3d::walk::to_string(e) << "\n";
      return 1;
    }
    params = loaded.params;
  }
  if (cli->dump) {
    std::cout << rc3d::walk::to_yaml(params);
    return 0;
  }
  const std::vector<Segment> segments = segments_of(*cli);
  if (segments.empty()) return 2;
  auto made = rc3d::walk::WalkEngine::create(params);
  if (auto* errors = std::get_if<rc3d::walk::ParamErrors>(&made)) {
    for (const auto& e : *errors) std::cerr << rc3d::walk::to_string(e) << "\n";
    return 1;
  }
  rc3d::walk::WalkEngine& engine = std::get<rc3d::walk::WalkEngine>(made);

  std::error_code ec;
  std::filesystem::create_directories(cli->out_dir, ec);
  FigureFiles files(cli->out_dir);
  if (!files.ok()) {
    std::cerr << "cannot write into " << cli->out_dir << "\n";
    return 1;
  }
  files.start(engine);
  const double dt = 0.02;
  double t = 0;
  for (const Segment& seg : segments) {
    for (int c = 0; c < static_cast<int>(std::lround(seg.duration_s / dt)); ++c) {
      const rc3d::walk::WalkEngine::Output out = engine.update(seg.command, {}, dt);
      t += dt;
      files.cycle(engine, out, t);
    }
  }
  std::cout << "wrote " << cli->out_dir << "/{trajectory,zmp,footsteps,gains}.csv (" << t
            << " s)\n";
  return 0;
}
