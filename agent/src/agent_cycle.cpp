// The agent's cycle without a transport (agent_cycle.hpp).
#include "rc3d/agent/agent_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <numbers>
#include <optional>
#include <ostream>
#include <variant>

#include "rc3d/agent/behaviour.hpp"
#include "rc3d/agent/scenario_behaviour.hpp"
#include "rc3d/agent/camera.hpp"
#include "rc3d/agent/cycle_log.hpp"
#include "rc3d/agent/head_scan.hpp"
#include "rc3d/agent/localizer.hpp"
#include "rc3d/agent/motion.hpp"
#include "rc3d/agent/motion_selector.hpp"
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
constexpr double kMaxSightingRangeM = 40.0;  // farther points are not used for localising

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

/// A --kick-params or --get-up-params file, read by `parse` over `base`, into
/// `out`; false with `error` (file, line, reason).
template <typename Params, typename Error>
bool load_params(const std::string& path, std::string_view what,
                 std::variant<Params, Error> (*parse)(std::string_view, const Params&),
                 const Params& base, std::optional<Params>& out, std::string& error) {
  std::ifstream f(path);
  if (!f) {
    error = "cannot read the " + std::string(what) + " parameter file " + path;
    return false;
  }
  std::ostringstream text;
  text << f.rdbuf();
  auto parsed = parse(text.str(), base);
  if (const auto* e = std::get_if<Error>(&parsed)) {
    error = path + ":" + std::to_string(e->line) + ": " + e->reason;
    return false;
  }
  out = std::get<Params>(parsed);
  return true;
}

/// parse_kick_shape in load_params's form: a kick file names its own shape, over
/// that shape's defaults, so there is no base to read it over.
std::variant<KickShape, KickParamsError> parse_kick_file(std::string_view text,
                                                         const KickShape& /*base*/) {
  return parse_kick_shape(text);
}

enum class Phase { kWaitBody, kWaitInit, kWaitKickOff, kRunning, kDone };

}  // namespace

struct AgentCycle::Impl {
  Impl(const Options& options, std::ostream& err_stream, scenario::Scenario scn,
       std::unique_ptr<Behaviour> given)
      : o(options),
        err(err_stream),
        scenario(std::move(scn)),
        behaviour(given ? std::move(given) : std::make_unique<ScenarioBehaviour>(scenario)),
        match(behaviour->plays_match()) {}

  Options o;
  std::ostream& err;
  scenario::Scenario scenario;
  nao::RobotType type = nao::RobotType::kType0;
  RunSummary summary;
  WorldModel world;
  std::unique_ptr<Behaviour> behaviour;
  bool match = false;  ///< Behaviour::plays_match()
  std::unique_ptr<Motion> motion;
  ThinkTimer think;
  CycleLog log;
  parser::CommandWriter writer;
  parser::FrameDecoder decoder;
  parser::Perception perception;
  Phase phase = Phase::kWaitBody;
  double init_sent_at_s = 0.0, wait_kickoff_since_s = 0.0, start_time_s = 0.0, last_time_s = NAN;
  double last_progress_s = -1e9;
  bool beamed = false, warned_no_beam = false;
  Pose2 start_pose;
  Pose2 estimate;       ///< the pose the behaviour uses (Options::pose_source)
  Pose2 odometry_pose;  ///< walk odometry from the beam pose
  nao::RobotModel model;  ///< for the camera's pose (head forward kinematics)
  Localizer localizer;
  HeadScan head;
  std::optional<Sightings> sightings;  ///< from the last See, until the localiser took it
  nao::WalkCommand command;
  std::optional<scenario::FallDirection> fall_request;  ///< a scenario `fall` entry started
  std::optional<KickRequest> kick;                      ///< the behaviour asked for a kick
  /// A match's behaviour sees the last See of the cycle's percepts and every hear.
  parser::Vision vision;
  CameraPose vision_camera;
  bool vision_now = false;
  std::vector<parser::Hear> heard;
  MotionOutput motion_out;

  void fail(int code, std::string why) {
    summary.exit_code = code;
    summary.error = std::move(why);
    summary.falls = world.state().fall.falls;
    summary.think = think.summary();
    err << "rc3d-agent: error: " << summary.error << "\n";
    phase = Phase::kDone;
  }

  /// The framed reply in the writer (with (syn) in sync mode), or nothing.
  std::string take_reply() {
    if (o.sync) writer.syn();
    std::string out;
    if (!writer.empty()) writer.append_frame_to(out);
    writer.clear();
    return out;
  }

  /// Every whole percept in `bytes` into the world model; false if none.
  bool take_percepts(std::string_view bytes) {
    decoder.feed(bytes);
    if (decoder.failed()) {
      fail(kExitProtocol, "broken framing from the server: " + decoder.error()->reason);
      return false;
    }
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
      const WorldState& w = world.update(perception, dt);
      if (perception.has_vision && w.trunk.initialised) {
        const CameraPose camera = camera_pose(model, w.joint_angle_rad, w.trunk.q_world_torso);
        sightings = sightings_of(perception.vision, camera, kMaxSightingRangeM,
                                 w.game.side.value_or(parser::TeamSide::kLeft));
        if (match) {
          vision = perception.vision;
          vision_camera = camera;
          vision_now = true;
        }
      }
      if (match) heard.insert(heard.end(), perception.hear.begin(), perception.hear.end());
    }
    return percepts > 0;
  }

  /// The connection sequence: init, beam, wait for the kick-off.
  void advance_phase(const WorldState& w) {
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
          phase = match ? Phase::kRunning : Phase::kWaitKickOff;
          wait_kickoff_since_s = start_time_s = now_s;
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
          localizer.reset(start_pose);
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
  }

  /// The behaviour's walk command (zero outside kRunning), kick, beam and say.
  void run_behaviour(const WorldState& w) {
    command = {};
    fall_request.reset();
    kick.reset();
    if (phase != Phase::kRunning) return;
    const double now_s = w.server_time_s;
    const double t_s = now_s - start_time_s;
    summary.scenario_time_s = t_s;
    BehaviourInput in;
    in.world = &w;
    in.t_s = t_s;
    in.pose = estimate;
    if (o.pose_source == PoseSource::kMyPos)
      in.pose = w.vision_pose && now_s - w.vision_pose_time_s < kVisionFreshS
                    ? w.vision_pose
                    : std::optional<Pose2>{};
    in.localizer = &localizer.output();
    in.fallen = w.fall.state == FallDetector::State::kFallen;
    in.active_motion = motion_out.active;
    in.vision = vision_now ? &vision : nullptr;
    in.camera = vision_camera;
    in.hear = heard;
    in.beam_allowed = beam_allowed(w.game.play_mode);
    const BehaviourOutput b = behaviour->update(in, kCycleS);
    command = b.walk;
    fall_request = b.fall_request;
    kick = b.kick;
    if (b.beam && in.beam_allowed) beam_to(*b.beam);
    if (b.say) (void)writer.say(*b.say);  // the behaviour checks its messages
    if (w.fall.fell_now)
      err << "rc3d-agent: FALL detected at t = " << std::fixed << std::setprecision(2) << t_s
          << std::defaultfloat << " s\n";
    if (b.finished) {
      summary.completed = b.completed;
      phase = Phase::kDone;
    }
    if (!o.quiet && t_s - last_progress_s >= 2.0) {
      last_progress_s = t_s;
      err << "rc3d-agent: t " << std::fixed << std::setprecision(1) << t_s;
      if (match)
        err << " s  " << parser::to_string(w.game.play_mode) << "  " << behaviour->progress();
      else
        err << "/" << scenario.duration_s << " s";
      err << "  cmd (" << std::setprecision(2) << command.vx_mps << ", " << command.vy_mps << ", "
          << command.omega_radps * 180 / std::numbers::pi << " deg/s)  roll "
          << w.trunk.roll_rad * 180 / std::numbers::pi << " pitch "
          << w.trunk.pitch_rad * 180 / std::numbers::pi << " deg" << std::defaultfloat << "\n";
    }
  }

  /// A match's beam: the robot stands at `pose` (own team field frame), upright, so
  /// the heading filter, the localiser and the walk's odometry start again there.
  void beam_to(const Pose2& pose) {
    (void)writer.beam(pose.x_m, pose.y_m, pose.yaw_rad);
    beamed = true;
    world.on_beam(pose.yaw_rad);
    localizer.reset(pose);
    start_pose = estimate = odometry_pose = pose;
    motion->reset();
  }

  /// Motion, odometry and the hinge commands of this cycle.
  void run_motion(const WorldState& w) {
    motion_out = motion->update({command, &w, fall_request, kick}, kCycleS);
    if (motion_out.odometry) odometry_pose = place_odometry(start_pose, *motion_out.odometry);
    if (!motion_out.odometry && phase == Phase::kRunning) {
      // Dead reckoning from the command and the IMU heading.
      odometry_pose.yaw_rad = w.trunk.yaw_rad;
      const double c = std::cos(odometry_pose.yaw_rad), s = std::sin(odometry_pose.yaw_rad);
      odometry_pose.x_m += (c * command.vx_mps - s * command.vy_mps) * kCycleS;
      odometry_pose.y_m += (s * command.vx_mps + c * command.vy_mps) * kCycleS;
    }
    if (phase == Phase::kRunning && o.head_scan && walk_drives(motion_out.active))
      scan_head(w);
    localise(w);
    const int joints = nao::joint_count(type);
    for (int j = 0; j < joints; ++j) {
      const double v =
          phase == Phase::kDone ? 0.0 : motion_out.velocity_radps[static_cast<std::size_t>(j)];
      (void)writer.hinge(nao::joint_at(j), v);
    }
  }

  /// The neck pans while walking, so that landmarks stay in view.
  void scan_head(const WorldState& w) {
    const HeadScan::Output h = head.update({summary.scenario_time_s, w.joint(nao::JointId::kHeadYaw),
                                            w.joint(nao::JointId::kHeadPitch)});
    motion_out.velocity_radps[static_cast<std::size_t>(nao::index(nao::JointId::kHeadYaw))] =
        h.yaw_velocity_radps;
    motion_out.velocity_radps[static_cast<std::size_t>(nao::index(nao::JointId::kHeadPitch))] =
        h.pitch_velocity_radps;
  }

  /// Odometry, gyro heading and this cycle's sightings into the localiser; the
  /// pose the behaviour uses next cycle.
  void localise(const WorldState& w) {
    Localizer::Input in;
    in.odometry = motion_out.odometry;
    if (w.trunk.initialised) in.imu_yaw_rad = w.trunk.yaw_rad;
    in.walking = phase == Phase::kRunning && walk_drives(motion_out.active);
    in.fell_now = w.fall.fell_now;
    in.upright = w.fall.state == FallDetector::State::kUpright &&
                 walk_drives(motion_out.active);
    if (sightings) in.sightings = &*sightings;
    localizer.update(in, kCycleS);
    sightings.reset();
    estimate = o.pose_source == PoseSource::kVision ? localizer.output().pose : odometry_pose;
  }

  std::string on_bytes(std::string_view bytes, Clock::time_point arrived) {
    if (phase == Phase::kDone) return {};
    vision_now = false;
    heard.clear();
    if (!take_percepts(bytes)) return {};  // only part of a frame arrived, or broken framing
    ++summary.cycles;
    const WorldState& w = world.state();
    advance_phase(w);
    if (summary.exit_code != kExitOk) return {};
    const bool running = phase == Phase::kRunning;
    run_behaviour(w);
    const double t_s = running ? summary.scenario_time_s : 0.0;
    if (phase != Phase::kWaitBody) run_motion(w);
    const double think_ms = std::chrono::duration<double, std::milli>(Clock::now() - arrived).count();
    think.add(think_ms);
    if (log.is_open() && phase != Phase::kWaitBody)
      log.row({w, t_s, command, estimate, odometry_pose, localizer.output(), motion_out.debug,
               think_ms, motion_out.active});
    if (phase == Phase::kDone) finish();
    return take_reply();
  }

  void finish() {
    const WorldState& w = world.state();
    summary.falls = w.fall.falls;
    summary.think = think.summary();
    summary.final_roll_rad = w.trunk.roll_rad;
    summary.final_pitch_rad = w.trunk.pitch_rad;
  }
};

AgentCycle::AgentCycle(const Options& o, std::ostream& err)
    : AgentCycle(o, nullptr, err) {}

AgentCycle::AgentCycle(const Options& o, std::unique_ptr<Behaviour> behaviour, std::ostream& err) {
  if (behaviour) {
    impl_ = std::make_unique<Impl>(o, err, scenario::Scenario{}, std::move(behaviour));
  } else {
    scenario::LoadResult loaded = scenario::load_scenario(o.scenario);
    if (auto* e = std::get_if<scenario::ScenarioError>(&loaded)) {
      impl_ = std::make_unique<Impl>(o, err, scenario::Scenario{}, nullptr);
      impl_->fail(kExitUsage, e->message());
      return;
    }
    impl_ = std::make_unique<Impl>(o, err, std::move(std::get<scenario::Scenario>(loaded)),
                                   nullptr);
  }
  Impl& a = *impl_;
  const nao::RobotType default_type = a.match ? nao::RobotType::kType0 : a.scenario.robot_type;
  a.type = o.robot_type >= 0 ? *nao::robot_type_from_int(o.robot_type) : default_type;
  a.summary.robot_type = static_cast<int>(a.type);
  a.start_pose = a.behaviour->start_pose();
  a.estimate = a.odometry_pose = a.start_pose;
  a.model = nao::make_robot_model(a.type);
  a.localizer.reset(a.start_pose);
  std::string motion_error;
  a.motion = make_motion(a.type, o.walk_params_path, motion_error);
  MotionSelector::Params selector;
  if (!o.kick_params_path.empty() &&
      !load_params(o.kick_params_path, "kick", parse_kick_file, KickShape{},
                   selector.kick_params, motion_error))
    a.motion.reset();
  if (!o.get_up_params_path.empty() &&
      !load_params(o.get_up_params_path, "get-up", parse_get_up_params, get_up_params(a.type),
                   selector.get_up_shape, motion_error))
    a.motion.reset();
  if (a.motion)
    a.motion = std::make_unique<MotionSelector>(std::move(a.motion), a.type, selector);
  if (!a.motion) {
    a.fail(kExitUsage, motion_error);
    return;
  }
  a.summary.motion = a.motion->name();
  if (!o.preview_gains_path.empty() && !a.motion->write_preview_gains(o.preview_gains_path))
    err << "rc3d-agent: warning: no preview gains written to " << o.preview_gains_path << " ("
        << a.summary.motion << ")\n";
  if (!o.log_path.empty() && !a.log.open(o.log_path))
    a.fail(kExitUsage, "cannot write the log file " + o.log_path);
}

AgentCycle::~AgentCycle() = default;
AgentCycle::AgentCycle(AgentCycle&&) noexcept = default;
AgentCycle& AgentCycle::operator=(AgentCycle&&) noexcept = default;

std::string AgentCycle::start() {
  if (finished()) return {};
  impl_->writer.scene(impl_->type);
  return impl_->take_reply();
}

std::string AgentCycle::on_bytes(std::string_view bytes, Clock::time_point arrived) {
  return impl_->on_bytes(bytes, arrived);
}

bool AgentCycle::finished() const { return impl_->phase == Phase::kDone; }

void AgentCycle::fail_transport(int exit_code, const std::string& reason, bool read_timeout) {
  const Impl& a = *impl_;
  if (a.match) {
    const GameInfo& g = a.world.state().game;
    const std::string mode = g.play_mode == PlayMode::kUnknown
                                 ? "unknown"
                                 : std::string(parser::to_string(g.play_mode));
    const std::string state = "play mode " + mode + ", game time " +
                              std::to_string(g.game_time_s) + " s, score " +
                              std::to_string(g.score_left) + ":" + std::to_string(g.score_right);
    if (g.play_mode == PlayMode::kGameOver) {
      // The normal end of a match: the server closes the connection after GameOver.
      if (!a.o.quiet) a.err << "rc3d-agent: the server ended the match (" << state << ")\n";
      impl_->finish();
      impl_->summary.completed = true;
      impl_->phase = Phase::kDone;
      return;
    }
    impl_->fail(exit_code, reason + " during the match (" + state + ")");
    return;
  }
  const std::string where =
      a.phase == Phase::kRunning
          ? " during the scenario at t = " + std::to_string(a.summary.scenario_time_s) + " s"
          : "";
  const bool maybe_sync = read_timeout && !a.o.sync && a.summary.cycles > 0;
  impl_->fail(exit_code,
              reason + where +
                  (maybe_sync ? " (a server in sync mode waits for (syn): try --sync)" : ""));
}

RunSummary AgentCycle::summary() const { return impl_->summary; }

const scenario::Scenario& AgentCycle::scenario() const { return impl_->scenario; }

bool AgentCycle::plays_match() const { return impl_->match; }

}  // namespace rc3d::agent
