#include "rc3d/agent/agent.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <memory>
#include <numbers>
#include <ostream>
#include <sstream>

#include "rc3d/agent/behaviour.hpp"
#include "rc3d/agent/motion.hpp"
#include "rc3d/agent/tcp_client.hpp"
#include "rc3d/agent/world_model.hpp"
#include "rc3d/parser/effectors.hpp"
#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/scenario/scenario.hpp"

namespace rc3d::agent {
namespace {

using parser::PlayMode;
using Clock = std::chrono::steady_clock;

constexpr double kCycleS = 0.02;        // SimSpark cycle (protocol.md §2.1)
constexpr double kMaxDtS = 0.5;         // larger gaps: treat as one cycle (filters guard dt)
constexpr double kInitWaitS = 3.0;      // percept time to wait for unum/team after init
constexpr double kVisionFreshS = 0.25;  // vision pose older than this is not used
constexpr int kMaxReportedParseErrors = 5;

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

bool beam_allowed(PlayMode m) {
  return m == PlayMode::kBeforeKickOff || m == PlayMode::kGoalLeft || m == PlayMode::kGoalRight;
}

/// The walk starts in PlayOn, or in the own team's kick-off (the kicking team plays then).
bool play_started(const GameInfo& g) {
  if (g.play_mode == PlayMode::kPlayOn) return true;
  if (!g.side) return false;
  return (g.play_mode == PlayMode::kKickOffLeft && *g.side == parser::TeamSide::kLeft) ||
         (g.play_mode == PlayMode::kKickOffRight && *g.side == parser::TeamSide::kRight);
}

/// Compose start pose (world) with odometry (start frame).
Pose2 compose(const Pose2& start, const Pose2& odo) {
  const double c = std::cos(start.yaw_rad), s = std::sin(start.yaw_rad);
  return {start.x_m + c * odo.x_m - s * odo.y_m, start.y_m + s * odo.x_m + c * odo.y_m,
          std::remainder(start.yaw_rad + odo.yaw_rad, 2.0 * std::numbers::pi)};
}

class CycleLog {
 public:
  bool open(const std::string& path) {
    out_.open(path);
    if (!out_) return false;
    out_ << "server_time_s,t_s,play_mode,roll_rad,pitch_rad,yaw_rad,tilt_rad,gyro_x_radps,"
            "gyro_y_radps,gyro_z_radps,acc_x_mps2,acc_y_mps2,acc_z_mps2,cmd_vx_mps,cmd_vy_mps,"
            "cmd_omega_rps,contact_left,contact_right,fall_state,est_x_m,est_y_m,est_yaw_rad,"
            "com_x_m,com_y_m,zmp_ref_x_m,zmp_ref_y_m,zmp_x_m,zmp_y_m,left_foot_x_m,"
            "left_foot_y_m,right_foot_x_m,right_foot_y_m,support,think_ms\n";
    return true;
  }
  bool is_open() const { return out_.is_open(); }
  void row(const WorldState& w, double t_s, const scenario::WalkCommand& cmd, const Pose2& est,
           const MotionDebug& d, double think_ms) {
    char buf[1024];
    const int n = std::snprintf(
        buf, sizeof buf,
        "%.3f,%.3f,%s,%.5f,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%d,%d,%d,"
        "%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%d,%.4f\n",
        w.server_time_s, t_s, std::string(parser::to_string(w.game.play_mode)).c_str(),
        w.trunk.roll_rad, w.trunk.pitch_rad, w.trunk.yaw_rad, w.trunk.tilt_rad, w.gyro_radps.x(),
        w.gyro_radps.y(), w.gyro_radps.z(), w.acc_mps2.x(), w.acc_mps2.y(), w.acc_mps2.z(),
        cmd.vx_mps, cmd.vy_mps, cmd.omega_rps, w.foot(parser::FootSensor::kLeftFoot).in_contact,
        w.foot(parser::FootSensor::kRightFoot).in_contact, static_cast<int>(w.fall.state), est.x_m,
        est.y_m, est.yaw_rad, d.com_m.x(), d.com_m.y(), d.zmp_ref_m.x(), d.zmp_ref_m.y(),
        d.zmp_model_m.x(), d.zmp_model_m.y(), d.left_foot_m.x(), d.left_foot_m.y(),
        d.right_foot_m.x(), d.right_foot_m.y(), d.support, think_ms);
    if (n > 0) out_.write(buf, std::min<int>(n, static_cast<int>(sizeof buf) - 1));
  }

 private:
  std::ofstream out_;
};

enum class Phase { kWaitBody, kWaitInit, kWaitKickOff, kRunning, kDone };

}  // namespace

std::string usage_text() {
  return "usage: rc3d-agent [options]\n"
         "  --host HOST          server address (default 127.0.0.1)\n"
         "  --port N             agent port (default 3100)\n"
         "  --team NAME          team name (default rc3d)\n"
         "  --unum N             uniform number 0-11, 0 = server picks (default 1)\n"
         "  --type N             robot type 0-4 (default: the scenario's robot_type)\n"
         "  --scenario NAME|FILE bundled scenario name or a scenario file (default forward)\n"
         "  --sync               agent sync mode: send (syn) after every percept\n"
         "  --log FILE           per-cycle CSV (trunk roll/pitch, walk command, CoM/ZMP)\n"
         "  --summary FILE       JSON summary at exit (think time, falls, cycles)\n"
         "  --preview-gains FILE write the walk's preview gains G_p as CSV (paper Fig. 5)\n"
         "  --walk-params FILE|tuned|paper\n"
         "                       walk parameters: a YAML file (walk/params) over the paper's\n"
         "                       Table 1, 'tuned' (default: walk/config/simserver-lite.yaml\n"
         "                       built in) or 'paper' (Table 1 itself)\n"
         "  --connect-timeout-ms N  (default 3000)\n"
         "  --read-timeout-ms N  no percept for this long = dead server (default 5000)\n"
         "  --kickoff-timeout-s S   give up waiting for kick-off (default 120, 0 = never)\n"
         "  --quiet              no progress lines\n"
         "  --help               this text\n"
         "Exit codes: 0 scenario ran to its end, 1 server unreachable/closed/timed out,\n"
         "            2 bad flags or scenario file, 3 protocol failure.\n";
}

std::variant<Options, std::string, HelpRequested> parse_options(int argc, const char* const* argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") return HelpRequested{};
    if (arg == "--sync") {
      o.sync = true;
      continue;
    }
    if (arg == "--quiet") {
      o.quiet = true;
      continue;
    }
    if (i + 1 >= argc) return "option " + arg + " needs a value (see --help)";
    const std::string value = argv[++i];
    int n = 0;
    double d = 0.0;
    const auto need_int = [&](int lo, int hi, int& dst) -> std::string {
      if (!parse_int(value, n) || n < lo || n > hi)
        return arg + " " + value + ": expected a whole number in " + std::to_string(lo) + "-" +
               std::to_string(hi);
      dst = n;
      return {};
    };
    std::string err;
    if (arg == "--host") {
      o.host = value;
    } else if (arg == "--port") {
      err = need_int(1, 65535, o.port);
    } else if (arg == "--team") {
      if (!parser::validate_team_name(value))
        return "--team '" + value + "': not a valid team name";
      o.team = value;
    } else if (arg == "--unum") {
      err = need_int(0, 11, o.unum);
    } else if (arg == "--type") {
      err = need_int(0, nao::kRobotTypeCount - 1, o.robot_type);
    } else if (arg == "--scenario") {
      o.scenario = value;
    } else if (arg == "--log") {
      o.log_path = value;
    } else if (arg == "--summary") {
      o.summary_path = value;
    } else if (arg == "--preview-gains") {
      o.preview_gains_path = value;
    } else if (arg == "--walk-params") {
      o.walk_params_path = value;
    } else if (arg == "--connect-timeout-ms" || arg == "--read-timeout-ms") {
      int ms = 0;
      err = need_int(1, 600000, ms);
      (arg == "--connect-timeout-ms" ? o.connect_timeout : o.read_timeout) =
          std::chrono::milliseconds(ms);
    } else if (arg == "--kickoff-timeout-s") {
      if (!parse_double(value, d) || d < 0) return arg + " " + value + ": expected seconds >= 0";
      o.kickoff_timeout_s = d;
    } else {
      return "unknown option " + arg + " (see --help)";
    }
    if (!err.empty()) return err;
  }
  return o;
}

std::string to_json(const RunSummary& s, const Options& o) {
  std::ostringstream os;
  os << std::setprecision(6);
  const auto str = [&](const std::string& v) {
    os << '"';
    for (const char c : v) {
      if (c == '"' || c == '\\') os << '\\';
      if (static_cast<unsigned char>(c) >= 0x20) os << c;
    }
    os << '"';
  };
  os << "{\"exit_code\": " << s.exit_code << ", \"error\": ";
  str(s.error);
  os << ", \"completed\": " << (s.completed ? "true" : "false") << ", \"scenario\": ";
  str(o.scenario);
  os << ", \"robot_type\": " << s.robot_type << ", \"sync\": " << (o.sync ? "true" : "false")
     << ", \"motion\": ";
  str(s.motion);
  os << ", \"cycles\": " << s.cycles << ", \"malformed_messages\": " << s.malformed_messages
     << ", \"falls\": " << s.falls << ", \"scenario_time_s\": " << s.scenario_time_s
     << ", \"final_roll_rad\": " << s.final_roll_rad
     << ", \"final_pitch_rad\": " << s.final_pitch_rad
     << ", \"think_time_ms\": {\"cycles\": " << s.think.cycles << ", \"p50\": " << s.think.p50_ms
     << ", \"p99\": " << s.think.p99_ms << ", \"max\": " << s.think.max_ms
     << ", \"mean\": " << s.think.mean_ms << "}}";
  return os.str();
}

RunSummary run_agent(const Options& o, std::ostream& err) {
  RunSummary summary;
  const scenario::LoadResult loaded = scenario::load_scenario(o.scenario);
  if (const auto* e = std::get_if<scenario::ScenarioError>(&loaded)) {
    summary.exit_code = kExitUsage;
    summary.error = e->message();
    err << "rc3d-agent: error: " << summary.error << "\n";
    return summary;
  }
  const scenario::Scenario& scn = std::get<scenario::Scenario>(loaded);
  const nao::RobotType type =
      o.robot_type >= 0 ? *nao::robot_type_from_int(o.robot_type) : scn.robot_type;
  summary.robot_type = static_cast<int>(type);

  WorldModel world;
  ScenarioBehaviour behaviour(scn);
  std::string motion_error;
  std::unique_ptr<Motion> motion = make_motion(type, o.walk_params_path, motion_error);
  ThinkTimer think;
  const auto fail = [&](int code, std::string why) {
    summary.exit_code = code;
    summary.error = std::move(why);
    summary.falls = world.state().fall.falls;
    summary.think = think.summary();
    err << "rc3d-agent: error: " << summary.error << "\n";
    return summary;
  };

  if (!motion) return fail(kExitUsage, motion_error);
  summary.motion = motion->name();
  if (!o.preview_gains_path.empty() && !motion->write_preview_gains(o.preview_gains_path))
    err << "rc3d-agent: warning: no preview gains written to " << o.preview_gains_path << " ("
        << summary.motion << ")\n";

  CycleLog log;
  if (!o.log_path.empty() && !log.open(o.log_path))
    return fail(kExitUsage, "cannot write the log file " + o.log_path);

  TcpClient net;
  if (NetStatus st = net.connect(o.host, o.port, o.connect_timeout); !st.ok())
    return fail(kExitServer, st.reason);
  if (!o.quiet)
    err << "rc3d-agent: connected to " << o.host << ":" << o.port << ", scenario " << scn.name
        << " (" << scn.source_path << "), motion: " << summary.motion << "\n";

  parser::CommandWriter writer;
  std::string out_bytes;
  const auto send = [&]() -> NetStatus {
    if (o.sync) writer.syn();
    out_bytes.clear();
    if (!writer.empty()) writer.append_frame_to(out_bytes);
    writer.clear();
    if (out_bytes.empty()) return {};
    return net.write(out_bytes, o.read_timeout);
  };

  writer.scene(type);
  if (NetStatus st = send(); !st.ok()) return fail(kExitServer, st.reason);

  parser::FrameDecoder decoder;
  parser::Perception perception;
  std::string in_bytes;
  Phase phase = Phase::kWaitBody;
  double init_sent_at_s = 0.0, wait_kickoff_since_s = 0.0, start_time_s = 0.0, last_time_s = NAN;
  double last_progress_s = -1e9;
  bool beamed = false, warned_no_beam = false;
  const Pose2 start_pose = behaviour.start_pose();
  Pose2 estimate = start_pose;
  scenario::WalkCommand command;
  MotionOutput motion_out;

  while (phase != Phase::kDone) {
    in_bytes.clear();
    if (NetStatus st = net.read_some(in_bytes, o.read_timeout); !st.ok()) {
      const std::string where =
          phase == Phase::kRunning
              ? " during the scenario at t = " + std::to_string(summary.scenario_time_s) + " s"
              : "";
      const bool maybe_sync = st.code == NetStatus::Code::kTimeout && !o.sync && summary.cycles > 0;
      return fail(kExitServer,
                  st.reason + where +
                      (maybe_sync ? " (a server in sync mode waits for (syn): try --sync)" : ""));
    }
    const Clock::time_point arrived = Clock::now();
    decoder.feed(in_bytes);
    if (decoder.failed())
      return fail(kExitProtocol, "broken framing from the server: " + decoder.error()->reason);

    int percepts = 0;
    while (auto frame = decoder.next()) {
      ++percepts;
      if (parser::Status st = parser::parse_perception(*frame, perception); !st) {
        ++summary.malformed_messages;
        if (summary.malformed_messages <= kMaxReportedParseErrors)
          err << "rc3d-agent: malformed message (byte " << st.error().offset << ": "
              << st.error().reason << "); keeping the last good state\n";
        continue;
      }
      double dt = kCycleS;
      if (perception.time_s && std::isfinite(last_time_s)) {
        const double d = *perception.time_s - last_time_s;
        if (d > 0.0 && d <= kMaxDtS) dt = d;
      }
      if (perception.time_s) last_time_s = *perception.time_s;
      world.update(perception, dt);
    }
    if (percepts == 0) continue;  // only part of a frame arrived
    ++summary.cycles;
    const WorldState& w = world.state();
    const double now_s = w.server_time_s;

    switch (phase) {
      case Phase::kWaitBody:
        if (parser::Status st = writer.init(o.unum, o.team); !st)
          return fail(kExitUsage, "init: " + st.error().reason);
        init_sent_at_s = now_s;
        phase = Phase::kWaitInit;
        break;
      case Phase::kWaitInit:
        if (w.game.unum && w.game.side) {
          phase = Phase::kWaitKickOff;
          wait_kickoff_since_s = now_s;
          if (!o.quiet)
            err << "rc3d-agent: playing as number " << *w.game.unum << " on the "
                << (*w.game.side == parser::TeamSide::kLeft ? "left" : "right") << "\n";
        } else if (now_s - init_sent_at_s > kInitWaitS) {
          return fail(kExitProtocol, "the server did not accept (init (unum " +
                                         std::to_string(o.unum) + ")(teamname " + o.team +
                                         ")) within " + std::to_string(kInitWaitS) +
                                         " s (team full or number taken?)");
        }
        break;
      case Phase::kWaitKickOff:
        if (!beamed && beam_allowed(w.game.play_mode)) {
          (void)writer.beam(start_pose.x_m, start_pose.y_m, start_pose.yaw_rad);
          beamed = true;
          world.on_beam(start_pose.yaw_rad);
        }
        if (play_started(w.game)) {
          if (!beamed && !warned_no_beam) {
            err << "rc3d-agent: warning: play started before a beam was possible; "
                   "starting from where the robot is\n";
            warned_no_beam = true;
          }
          phase = Phase::kRunning;
          start_time_s = now_s;
          motion->reset();
          if (!o.quiet)
            err << "rc3d-agent: " << parser::to_string(w.game.play_mode) << ", starting\n";
        } else if (o.kickoff_timeout_s > 0 && now_s - wait_kickoff_since_s > o.kickoff_timeout_s) {
          return fail(kExitProtocol, "no kick-off within " + std::to_string(o.kickoff_timeout_s) +
                                         " s (play mode " +
                                         std::string(w.game.play_mode == PlayMode::kUnknown
                                                         ? "unknown"
                                                         : parser::to_string(w.game.play_mode)) +
                                         "); send (kickOff Left) on the monitor port");
        }
        break;
      case Phase::kRunning:
      case Phase::kDone:
        break;
    }

    double t_s = 0.0;
    command = {};
    if (phase == Phase::kRunning) {
      t_s = now_s - start_time_s;
      summary.scenario_time_s = t_s;
      std::optional<Pose2> pose = estimate;
      if (w.vision_pose && now_s - w.vision_pose_time_s < kVisionFreshS) pose = w.vision_pose;
      const auto b =
          behaviour.update({t_s, pose, w.fall.state == FallDetector::State::kFallen}, kCycleS);
      command = b.command;
      if (w.fall.fell_now) err << "rc3d-agent: FALL detected at t = " << t_s << " s\n";
      if (b.finished) {
        summary.completed = t_s >= scn.duration_s;
        phase = Phase::kDone;
      }
      if (!o.quiet && t_s - last_progress_s >= 2.0) {
        last_progress_s = t_s;
        err << "rc3d-agent: t " << std::fixed << std::setprecision(1) << t_s << "/"
            << scn.duration_s << " s  cmd (" << std::setprecision(2) << command.vx_mps << ", "
            << command.vy_mps << ", " << command.omega_rps * 180 / std::numbers::pi
            << " deg/s)  roll " << w.trunk.roll_rad * 180 / std::numbers::pi << " pitch "
            << w.trunk.pitch_rad * 180 / std::numbers::pi << " deg" << std::defaultfloat << "\n";
      }
    }

    if (phase != Phase::kWaitBody) {
      motion_out = motion->update({command, &w}, kCycleS);
      if (motion_out.odometry) estimate = compose(start_pose, *motion_out.odometry);
      if (!motion_out.odometry && phase == Phase::kRunning) {
        // Dead reckoning from the command and the IMU heading.
        estimate.yaw_rad = w.trunk.yaw_rad;
        const double c = std::cos(estimate.yaw_rad), s = std::sin(estimate.yaw_rad);
        estimate.x_m += (c * command.vx_mps - s * command.vy_mps) * kCycleS;
        estimate.y_m += (s * command.vx_mps + c * command.vy_mps) * kCycleS;
      }
      const int joints = nao::joint_count(type);
      for (int j = 0; j < joints; ++j) {
        const double v =
            phase == Phase::kDone ? 0.0 : motion_out.velocity_radps[static_cast<std::size_t>(j)];
        (void)writer.hinge(nao::joint_at(j), v);
      }
    }
    const double think_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - arrived).count();
    think.add(think_ms);
    if (log.is_open() && phase != Phase::kWaitBody)
      log.row(w, t_s, command, estimate, motion_out.debug, think_ms);
    if (NetStatus st = send(); !st.ok()) return fail(kExitServer, st.reason);
  }

  const WorldState& w = world.state();
  summary.falls = w.fall.falls;
  summary.think = think.summary();
  summary.final_roll_rad = w.trunk.roll_rad;
  summary.final_pitch_rad = w.trunk.pitch_rad;
  return summary;
}

}  // namespace rc3d::agent
