#include "dribble_episode.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "in_process_match.hpp"

namespace rc3d::soccer::test {

namespace server = sim::server;
using parser::PlayMode;

namespace {

constexpr int kCyclesPerSecond = 50;
constexpr double kCycle_s = 0.02;
constexpr double kFallTorsoZ_m = 0.25;  ///< as the runner's falls (python/rc3d/runner/falls.py)
constexpr double kUpAgainTorsoZ_m = 0.30;
constexpr double kDeg = std::numbers::pi / 180.0;

/// The ball 5 m from the centre of their goal line, 40 deg to the side `sign`.
Vec2 near_goal(double sign) {
  return {Field::kHalfLength_m - 5.0 * std::cos(40.0 * kDeg), sign * 5.0 * std::sin(40.0 * kDeg)};
}

const std::array<DribbleSpot, 4>& spots() {
  static const std::array<DribbleSpot, 4> table{
      DribbleSpot{.name = "centre", .ball_m = Vec2(0.0, 0.0), .robot = Pose2{-0.6, 0.0, 0.0}},
      DribbleSpot{.name = "centre_side", .ball_m = Vec2(0.0, 0.0),
                  .robot = Pose2{-0.3, 0.8, -90.0 * kDeg}},
      DribbleSpot{.name = "near_left", .ball_m = near_goal(1.0),
                  .robot = Pose2{near_goal(1.0).x() - 0.8, near_goal(1.0).y(), 0.0}},
      DribbleSpot{.name = "near_right", .ball_m = near_goal(-1.0),
                  .robot = Pose2{near_goal(-1.0).x() - 0.8, near_goal(-1.0).y(), 0.0}},
  };
  return table;
}

std::string snake_case(std::string_view mode) {
  std::string s;
  for (std::size_t i = 0; i < mode.size(); ++i) {
    const char c = mode[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (i > 0 && mode[i - 1] != '_') s += '_';
      s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      s += c;
    }
  }
  return s;
}

double torso_z(InProcessMatch& m, const InProcessMatch::Seat& seat) {
  return m.sim().world.ground_truth(*seat.player.robot).torso.p_world_m.z();
}

/// The player beamed and standing, then play on (the kick-off first, whose clearing
/// would move a player in their half back), the player moved by the trainer to the
/// spot and the ball put. The episode's clock starts two cycles later: finding
/// itself moved (the localiser's kidnap recovery) is part of the episode.
void place(InProcessMatch& m, InProcessMatch::Seat& seat, const DribbleSpot& spot) {
  m.run_cycles(2 * kCyclesPerSecond);
  m.trainer(server::trainer::KickOff{server::Team::kLeft});
  m.trainer(server::trainer::SetPlayMode{PlayMode::kPlayOn});
  m.run_cycles(2);
  const double rot_deg = spot.robot.yaw_rad / kDeg - 90.0;
  m.trainer(server::trainer::Agent{
      .player = {seat.unum, server::Team::kLeft}, .p_world_m = std::nullopt,
      .move = Eigen::Vector4d(spot.robot.x_m, spot.robot.y_m, torso_z(m, seat) + 0.005, rot_deg),
      .battery = std::nullopt});
  m.trainer(server::trainer::Ball{Eigen::Vector3d(spot.ball_m.x(), spot.ball_m.y(), nao::Ball::kRadius_m),
                                  Eigen::Vector3d::Zero()});
  m.run_cycles(2);
}

/// The tunable parameters by name.
std::vector<std::pair<std::string, double*>> named(SoccerBehaviour::Params& p) {
  auto& d = p.dribble;
  return {{"dribble.speed_mps", &d.speed_mps},
          {"dribble.lead_m", &d.lead_m},
          {"dribble.heading_gain_per_s", &d.heading_gain_per_s},
          {"dribble.heading_deadband_rad", &d.heading_deadband_rad},
          {"dribble.push_angle_rad", &d.push_angle_rad},
          {"dribble.lost_angle_rad", &d.lost_angle_rad},
          {"dribble.lost_distance_m", &d.lost_distance_m},
          {"dribble.behind_margin_m", &d.behind_margin_m},
          {"dribble.slow_heading_rad", &d.slow_heading_rad},
          {"dribble.min_speed_fraction", &d.min_speed_fraction},
          {"dribble.approach.aligned_max_behind_m", &d.approach.aligned_max_behind_m},
          {"dribble.approach.behind_m", &d.approach.behind_m},
          {"dribble.approach.aligned_lateral_m", &d.approach.aligned_lateral_m},
          {"dribble.approach.aligned_yaw_rad", &d.approach.aligned_yaw_rad},
          {"dribble.approach.go_to.gain_per_s", &d.approach.go_to.gain_per_s},
          {"dribble.approach.go_to.heading_gain_per_s", &d.approach.go_to.heading_gain_per_s},
          {"dribble.approach.go_to.limits.max_vx_mps", &d.approach.go_to.limits.max_vx_mps},
          {"command_smoothing_s", &p.command_smoothing_s}};
}

}  // namespace

std::vector<std::string> dribble_param_names() {
  SoccerBehaviour::Params p;
  std::vector<std::string> names;
  for (const auto& [name, field] : named(p)) names.push_back(name);
  return names;
}

bool set_dribble_param(SoccerBehaviour::Params& params, const std::string& name, double value) {
  for (const auto& [n, field] : named(params))
    if (n == name) {
      *field = value;
      return true;
    }
  return false;
}

std::span<const DribbleSpot> dribble_spots() { return spots(); }

DribbleEpisodeResult run_dribble_episode(const DribbleEpisodeOptions& o) {
  InProcessMatch m(o.seed, o.noise);
  const auto type = nao::robot_type_from_int(o.robot_type).value_or(nao::RobotType::kType0);
  SoccerBehaviour::Params params = SoccerBehaviour::Params::for_type(type);
  for (const auto& [name, value] : o.params) set_dribble_param(params, name, value);
  auto& seat = m.add_player("rc3d", 11, o.robot_type, params);
  place(m, seat, o.spot);
  DribbleEpisodeResult r;
  const auto ball_now = [&m] { return Vec2(m.ball_world_m().x(), m.ball_world_m().y()); };
  r.start_to_goal_m = (ball_now() - kTheirGoal_m).norm();
  bool down = false, was_dribbling = false;
  long upright = 0, dribbling = 0;
  double sum_abs_vy = 0.0, sum_vx = 0.0;
  int c = 0;
  for (; c < static_cast<int>(o.timeout_s * kCyclesPerSecond); ++c) {
    m.step();
    const SoccerBehaviour& b = *seat.behaviour;
    const double z = torso_z(m, seat);
    if (!down && z < kFallTorsoZ_m) {
      down = true;
      ++r.falls;
    } else if (down && z > kUpAgainTorsoZ_m) {
      down = false;
    }
    const bool d = b.role() == Role::kOnBall && b.dribbling();
    if (was_dribbling && !d && !down) ++r.losses;
    was_dribbling = d;
    if (!down) {
      ++upright;
      if (d) {
        ++dribbling;
        sum_abs_vy += std::abs(b.walk().vy_mps);
        sum_vx += b.walk().vx_mps;
      }
    }
    if (o.trace && c % std::max(1, static_cast<int>(o.trace_every_s * kCyclesPerSecond)) == 0) {
      const Pose2 me = m.truth(seat);
      const Vec2 ball = ball_now();
      *o.trace << std::fixed << std::setprecision(2) << "t " << c * kCycle_s << " robot ("
               << me.x_m << ", " << me.y_m << ", " << me.yaw_rad / kDeg << " deg) ball ("
               << ball.x() << ", " << ball.y() << ") walk (" << b.walk().vx_mps << ", "
               << b.walk().vy_mps << ", " << b.walk().omega_radps << ") "
               << (d ? "dribbling" : "lining up") << (down ? " down" : "") << "\n";
    }
    if (m.sim().game().score_left() > 0) {
      r.goal = true;
      r.end = "goal";
      break;
    }
    if (m.sim().game().play_mode() != PlayMode::kPlayOn) {
      r.end = snake_case(parser::to_string(m.sim().game().play_mode()));
      break;
    }
  }
  if (r.end.empty()) r.end = "timeout";
  r.time_s = (c + 1) * kCycle_s;
  r.ball_end_m = ball_now();
  // A goal's ball lies beyond the line: its progress is the whole way in.
  r.progress_m = r.start_to_goal_m - (r.goal ? 0.0 : (r.ball_end_m - kTheirGoal_m).norm());
  r.ball_speed_mps = r.progress_m / r.time_s;
  r.dribbling_fraction = upright > 0 ? static_cast<double>(dribbling) / static_cast<double>(upright) : 0.0;
  if (dribbling > 0) {
    r.mean_abs_vy_mps = sum_abs_vy / static_cast<double>(dribbling);
    r.mean_vx_mps = sum_vx / static_cast<double>(dribbling);
  }
  r.kicks = seat.behaviour->kicks();
  return r;
}

std::string to_json(const DribbleEpisodeOptions& o, const DribbleEpisodeResult& r) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(4) << "{\"seed\": " << o.seed << ", \"robot_type\": "
    << o.robot_type << ", \"spot\": \"" << o.spot.name << "\", \"end\": \"" << r.end
    << "\", \"goal\": " << (r.goal ? "true" : "false") << ", \"time_s\": " << r.time_s
    << ", \"start_to_goal_m\": " << r.start_to_goal_m << ", \"progress_m\": " << r.progress_m
    << ", \"ball_speed_mps\": " << r.ball_speed_mps << ", \"losses\": " << r.losses
    << ", \"falls\": " << r.falls << ", \"dribbling_fraction\": " << r.dribbling_fraction
    << ", \"mean_abs_vy_mps\": " << r.mean_abs_vy_mps << ", \"mean_vx_mps\": " << r.mean_vx_mps
    << ", \"kicks\": " << r.kicks << ", \"ball_end_m\": [" << r.ball_end_m.x() << ", "
    << r.ball_end_m.y() << "]}";
  return s.str();
}

}  // namespace rc3d::soccer::test
