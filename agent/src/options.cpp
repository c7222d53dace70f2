// rc3d-agent's flags (options.hpp).
#include "rc3d/agent/options.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <string>
#include <string_view>

#include "rc3d/nao/joints.hpp"
#include "rc3d/parser/effectors.hpp"

namespace rc3d::agent {
namespace {

bool parse_int(std::string_view s, int& out) {
  const auto* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

bool parse_double(const std::string& s, double& out) {
  try {
    std::size_t used = 0;
    out = std::stod(s, &used);
    return used == s.size() && std::isfinite(out);
  } catch (...) {
    return false;
  }
}

}  // namespace

std::string usage_text() {
  return "usage: rc3d-agent [options]\n"
         "  --soccer             play a match (with --team, --unum, --type) instead of a\n"
         "                       scenario: beams to its formation place before each kick-off,\n"
         "                       plays every play mode, runs until the server closes the\n"
         "                       connection (exit 0 after GameOver, 1 if it went away before)\n"
         "  --host HOST          server address (default 127.0.0.1)\n"
         "  --port N             agent port (default 3100)\n"
         "  --team NAME          team name (default rc3d)\n"
         "  --unum N             uniform number 0-11, 0 = server picks (default 1)\n"
         "  --type N             robot type 0-4 (default: the scenario's robot_type; 0 with\n"
         "                       --soccer)\n"
         "  --scenario NAME|FILE bundled scenario name or a scenario file (default forward)\n"
         "  --sync               agent sync mode: send (syn) after every percept\n"
         "  --log FILE           per-cycle CSV (trunk roll/pitch, walk command, CoM/ZMP)\n"
         "  --summary FILE       JSON summary at exit (think time, falls, cycles)\n"
         "  --preview-gains FILE write the walk's preview gains G_p as CSV (paper Fig. 5)\n"
         "  --walk-params FILE|tuned|paper\n"
         "                       walk parameters: a YAML file (walk/params) over the paper's\n"
         "                       Table 1, 'tuned' (default: walk/config/simserver-lite.yaml\n"
         "                       built in) or 'paper' (Table 1 itself)\n"
         "  --kick-params FILE   every kick with this shape ('key: value' lines of\n"
         "                       KickParams, or of LiftKickParams after 'shape: lift';\n"
         "                       agent/include/rc3d/agent/kick_keyframes.hpp)\n"
         "  --get-up-params FILE both get-ups with this shape ('key: value' lines of\n"
         "                       GetUpParams, agent/include/rc3d/agent/get_up_keyframes.hpp,\n"
         "                       over the robot type's built-in get-up)\n"
         "  --connect-timeout-ms N  (default 3000)\n"
         "  --read-timeout-ms N  no percept for this long = dead server (default 5000)\n"
         "  --kickoff-timeout-s S   give up waiting for kick-off (default 120, 0 = never)\n"
         "  --pose-source vision|odometry|mypos\n"
         "                       own position: the localiser (default; odometry corrected\n"
         "                       by landmarks and field lines in See), walk odometry from\n"
         "                       the beam only, or the server's mypos/myorien ground truth\n"
         "  --no-head-scan       keep the head still (default: pan it while walking)\n"
         "  --quiet              no progress lines\n"
         "  --help               this text\n"
         "Exit codes: 0 scenario ran to its end (a match: the server closed after GameOver),\n"
         "            1 server unreachable/closed/timed out,\n"
         "            2 bad flags or scenario file, 3 protocol failure.\n";
}

namespace {

/// An option without a value: true (and `o` set) if `arg` is one.
bool set_flag(const std::string& arg, Options& o) {
  if (arg == "--sync") {
    o.sync = true;
  } else if (arg == "--quiet") {
    o.quiet = true;
  } else if (arg == "--no-head-scan") {
    o.head_scan = false;
  } else if (arg == "--soccer") {
    o.soccer = true;
  } else {
    return false;
  }
  return true;
}

std::string set_int(const std::string& arg, const std::string& value, int lo, int hi, int& dst) {
  int n = 0;
  if (!parse_int(value, n) || n < lo || n > hi)
    return arg + " " + value + ": expected a whole number in " + std::to_string(lo) + "-" +
           std::to_string(hi);
  dst = n;
  return {};
}

std::string set_pose_source(const std::string& value, PoseSource& dst) {
  if (value == "vision")
    dst = PoseSource::kVision;
  else if (value == "odometry")
    dst = PoseSource::kOdometry;
  else if (value == "mypos")
    dst = PoseSource::kMyPos;
  else
    return "--pose-source " + value + ": expected vision, odometry or mypos";
  return {};
}

/// An option with a value: the error text, empty if `o` took it.
std::string set_valued(const std::string& arg, const std::string& value, Options& o) {
  if (arg == "--host") {
    o.host = value;
  } else if (arg == "--port") {
    return set_int(arg, value, 1, 65535, o.port);
  } else if (arg == "--team") {
    if (!parser::validate_team_name(value)) return "--team '" + value + "': not a valid team name";
    o.team = value;
  } else if (arg == "--unum") {
    return set_int(arg, value, 0, 11, o.unum);
  } else if (arg == "--type") {
    return set_int(arg, value, 0, nao::kRobotTypeCount - 1, o.robot_type);
  } else if (arg == "--scenario") {
    o.scenario = value;
  } else if (arg == "--log") {
    o.log_path = value;
  } else if (arg == "--summary") {
    o.summary_path = value;
  } else if (arg == "--preview-gains") {
    o.preview_gains_path = value;
  } else if (arg == "--pose-source") {
    return set_pose_source(value, o.pose_source);
  } else if (arg == "--walk-params") {
    o.walk_params_path = value;
  } else if (arg == "--kick-params") {
    o.kick_params_path = value;
  } else if (arg == "--get-up-params") {
    o.get_up_params_path = value;
  } else if (arg == "--connect-timeout-ms" || arg == "--read-timeout-ms") {
    int ms = 0;
    if (auto err = set_int(arg, value, 1, 600000, ms); !err.empty()) return err;
    (arg == "--connect-timeout-ms" ? o.connect_timeout : o.read_timeout) =
        std::chrono::milliseconds(ms);
  } else if (arg == "--kickoff-timeout-s") {
    double d = 0.0;
    if (!parse_double(value, d) || d < 0) return arg + " " + value + ": expected seconds >= 0";
    o.kickoff_timeout_s = d;
  } else {
    return "unknown option " + arg + " (see --help)";
  }
  return {};
}

}  // namespace

std::variant<Options, std::string, HelpRequested> parse_options(int argc, const char* const* argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") return HelpRequested{};
    if (set_flag(arg, o)) continue;
    if (i + 1 >= argc) return "option " + arg + " needs a value (see --help)";
    if (auto err = set_valued(arg, argv[++i], o); !err.empty()) return err;
  }
  return o;
}

}  // namespace rc3d::agent
