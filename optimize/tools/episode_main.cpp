// rc3d-episode: one headless walk episode (rc3d/optimize/episode.hpp): simserver-lite
// and rc3d-agent in one process, no sockets. Prints one JSON line on stdout.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>

#include "rc3d/agent/get_up_keyframes.hpp"
#include "rc3d/agent/kick_keyframes.hpp"
#include "rc3d/optimize/episode.hpp"

namespace {

constexpr std::string_view kUsage =
    "usage: rc3d-episode --scenario NAME|FILE [options]\n"
    "  --scenario NAME|FILE  bundled scenario name or a scenario file (default forward)\n"
    "  --type N              robot type 0-4 (default: the scenario's robot_type)\n"
    "  --walk-params FILE|tuned|paper  as rc3d-agent --walk-params (default tuned)\n"
    "  --kick-params FILE    as rc3d-agent --kick-params (default: the built-in kicks)\n"
    "  --print-kick-ball left|right  print where that kick wants the ball (robot frame,\n"
    "                        JSON {forward_m, left_m}) for --type and --kick-params; no episode\n"
    "  --kick-distance-m D   ... for a kick asked to go D m (default: the long kick)\n"
    "  --print-kick-params   print the built-in long kick of --type (a --kick-params file)\n"
    "  --get-up-params FILE  as rc3d-agent --get-up-params (default: the built-in get-ups)\n"
    "  --print-get-up-params print the built-in get-up shape of --type (a --get-up-params file;\n"
    "                        type 4: its back get-up's, its front runs type 0's)\n"
    "  --seed N              simserver-lite seed: beam and vision noise (default 1)\n"
    "  --noise on|off        vision and beam noise (default on)\n"
    "  --decimals 2|3        percept number decimals (default 2, the release server)\n"
    "  --kickoff-cycle N     run (kickOff Left)(playMode PlayOn) at cycle N (even);\n"
    "                        default: the runner's rule (1 s at the start pose)\n"
    "  --max-cycles N        stop after N cycles (default 100000)\n"
    "  --out DIR             write ground_truth.txt, server_log.csv, agent.csv,\n"
    "                        agent_summary.json, preview_gains.csv into DIR\n"
    "  --progress            the agent's progress lines on stderr\n"
    "  --pose-source vision|odometry  as rc3d-agent --pose-source (default vision)\n"
    "  --no-head-scan        as rc3d-agent: keep the head still\n"
    "Exit codes: as rc3d-agent (0 the scenario ran to its end, 2 bad options or files).\n";

bool to_u64(std::string_view s, std::uint64_t& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::string json_string(const std::string& v) {
  std::string out = "\"";
  for (const char c : v) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + '"';
}

/// The kick episodes' figures: lowest torso, and the ball when the scenario placed it.
std::string kick_json(const rc3d::optimize::EpisodeResult& r) {
  const auto num = [](double v) {
    if (!std::isfinite(v)) return std::string("null");
    char b[32];
    std::snprintf(b, sizeof b, "%.4f", v);
    return std::string(b);
  };
  std::string out = ", \"min_torso_z_m\": " + num(r.min_torso_z_m);
  if (r.ball)
    out += ", \"ball\": {\"placed_m\": [" + num(r.ball->placed_x_m) + ", " +
           num(r.ball->placed_y_m) + "], \"final_m\": [" + num(r.ball->final_x_m) + ", " +
           num(r.ball->final_y_m) + "], \"final_speed_mps\": " + num(r.ball->final_speed_mps) +
           ", \"robot_yaw_rad\": " + num(r.ball->robot_yaw_rad) +
           ", \"moved_s\": " + (r.ball->moved_s ? num(*r.ball->moved_s) : "null") + "}";
  return out;
}

}  // namespace

/// The episode's JSON line on stdout.
void print_result(const rc3d::optimize::EpisodeResult& r) {
  char numbers[256];
  std::snprintf(numbers, sizeof numbers,
                "\"cycles\": %llu, \"simulated_s\": %.2f, \"wall_s\": %.4f, \"realtime_factor\": "
                "%.1f",
                static_cast<unsigned long long>(r.cycles), r.simulated_s, r.wall_s,
                r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0);
  std::cout << "{\"exit_code\": " << r.agent_exit_code << ", \"error\": " << json_string(r.error)
            << ", \"completed\": " << (r.completed ? "true" : "false") << ", \"kickoff_cycle\": "
            << (r.kickoff_cycle ? std::to_string(*r.kickoff_cycle) : "null") << ", " << numbers
            << kick_json(r) << "}\n";
}

/// --print-kick-params: the built-in long kick (the lifted kick) of --type.
int print_long_kick(const rc3d::optimize::EpisodeOptions& o) {
  std::cout << rc3d::agent::to_text(
      rc3d::agent::lift_kick_params(*rc3d::nao::robot_type_from_int(std::max(o.robot_type, 0))));
  return 0;
}

/// --print-get-up-params: the built-in get-up shape of --type.
int print_get_up(const rc3d::optimize::EpisodeOptions& o) {
  std::cout << rc3d::agent::to_text(
      rc3d::agent::get_up_params(*rc3d::nao::robot_type_from_int(std::max(o.robot_type, 0))));
  return 0;
}

/// --print-kick-ball: the kick's wanted ball position for the options' type and shape.
int print_kick_ball(const rc3d::optimize::EpisodeOptions& o, rc3d::agent::KickFoot foot,
                    std::optional<double> distance_m) {
  namespace agent = rc3d::agent;
  const auto type = *rc3d::nao::robot_type_from_int(std::max(o.robot_type, 0));
  agent::KickShape shape = agent::kick_params_for(type, agent::KickRequest{foot, distance_m, 0.0});
  if (!o.kick_params.empty()) {
    std::ifstream f(o.kick_params);
    std::ostringstream text;
    text << f.rdbuf();
    auto parsed = agent::parse_kick_shape(text.str());
    if (!f || std::holds_alternative<agent::KickParamsError>(parsed)) {
      const auto* e = std::get_if<agent::KickParamsError>(&parsed);
      std::cerr << "rc3d-episode: " << o.kick_params << ":" << (e ? e->line : 0) << ": "
                << (e ? e->reason : "cannot read") << "\n";
      return 2;
    }
    shape = std::get<agent::KickShape>(parsed);
  }
  const Eigen::Vector2d p = agent::kick_ball_position_m(type, foot, shape);
  std::printf("{\"forward_m\": %.4f, \"left_m\": %.4f}\n", p.x(), p.y());
  return 0;
}

int main(int argc, char** argv) {
  rc3d::optimize::EpisodeOptions o;
  std::optional<rc3d::agent::KickFoot> kick_ball_foot;
  std::optional<double> kick_distance_m;
  bool print_kick_params = false;
  bool print_get_up_params = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (arg == "--no-head-scan") {
      o.head_scan = false;
      continue;
    }
    if (arg == "--print-kick-params") {
      print_kick_params = true;
      continue;
    }
    if (arg == "--print-get-up-params") {
      print_get_up_params = true;
      continue;
    }
    if (arg == "--progress") {
      o.quiet = false;
      continue;
    }
    if (i + 1 >= argc) {
      std::cerr << "rc3d-episode: option " << arg << " needs a value\n" << kUsage;
      return 2;
    }
    const std::string value = argv[++i];
    std::uint64_t n = 0;
    const auto bad = [&](std::string_view expected) {
      std::cerr << "rc3d-episode: " << arg << " " << value << ": expected " << expected << "\n";
      return 2;
    };
    if (arg == "--scenario") {
      o.scenario = value;
    } else if (arg == "--type") {
      if (!to_u64(value, n) || n > 4) return bad("0-4");
      o.robot_type = static_cast<int>(n);
    } else if (arg == "--walk-params") {
      o.walk_params = value;
    } else if (arg == "--kick-params") {
      o.kick_params = value;
    } else if (arg == "--get-up-params") {
      o.get_up_params = value;
    } else if (arg == "--print-kick-ball") {
      if (value != "left" && value != "right") return bad("left or right");
      kick_ball_foot =
          value == "left" ? rc3d::agent::KickFoot::kLeft : rc3d::agent::KickFoot::kRight;
    } else if (arg == "--kick-distance-m") {
      kick_distance_m = std::strtod(value.c_str(), nullptr);
      if (!(*kick_distance_m > 0.0)) return bad("a distance > 0");
    } else if (arg == "--seed") {
      if (!to_u64(value, n)) return bad("a whole number >= 0");
      o.seed = n;
    } else if (arg == "--noise") {
      if (value != "on" && value != "off") return bad("on or off");
      o.noise = value == "on";
    } else if (arg == "--decimals") {
      if (value != "2" && value != "3") return bad("2 or 3");
      o.percept_decimals = value == "2" ? 2 : 3;
    } else if (arg == "--kickoff-cycle") {
      if (!to_u64(value, n) || n == 0 || n % 2 != 0) return bad("an even cycle number > 0");
      o.kickoff_cycle = n;
    } else if (arg == "--max-cycles") {
      if (!to_u64(value, n) || n == 0) return bad("a whole number > 0");
      o.max_cycles = n;
    } else if (arg == "--out") {
      o.out_dir = value;
    } else if (arg == "--pose-source") {
      if (value == "vision")
        o.pose_source = rc3d::agent::PoseSource::kVision;
      else if (value == "odometry")
        o.pose_source = rc3d::agent::PoseSource::kOdometry;
      else
        return bad("vision or odometry (simserver-lite sends no mypos in process)");
    } else {
      std::cerr << "rc3d-episode: unknown option " << arg << "\n" << kUsage;
      return 2;
    }
  }
  if (kick_ball_foot) return print_kick_ball(o, *kick_ball_foot, kick_distance_m);
  if (print_kick_params) return print_long_kick(o);
  if (print_get_up_params) return print_get_up(o);
  const auto r = rc3d::optimize::run_episode(o, std::cerr);
  if (!r.error.empty()) std::cerr << "rc3d-episode: " << r.error << "\n";
  print_result(r);
  return r.agent_exit_code;
}
