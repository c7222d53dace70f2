#pragma once
// The agent: connection sequence (protocol.md §3), then one cycle per percept:
// frame -> parse -> world model -> behaviour -> motion -> hinge commands -> frame.

#include <chrono>
#include <iosfwd>
#include <string>
#include <variant>

#include "rc3d/agent/think_time.hpp"
#include "rc3d/nao/joints.hpp"

namespace rc3d::agent {

/// Where the agent's own position comes from (go_to_start, the log's est_*).
enum class PoseSource {
  kVision,    ///< the localiser: odometry and gyro corrected by landmarks and lines (default)
  kOdometry,  ///< the walk's odometry from the beam pose only
  kMyPos,     ///< the server's `mypos`/`myorien` ground truth in See (when it sends it)
};

struct Options {
  std::string host = "127.0.0.1";
  int port = 3100;
  std::string team = "rc3d";
  int unum = 1;                      ///< 0 = the server picks
  int robot_type = -1;               ///< 0-4; -1 = the scenario's robot_type
  std::string scenario = "forward";  ///< bundled NAME or a file
  bool sync = false;
  std::string log_path;            ///< per-cycle CSV, empty = none
  std::string summary_path;        ///< JSON summary at exit, empty = none
  std::string preview_gains_path;  ///< CSV of the walk's preview gains, empty = none
  std::string walk_params_path;    ///< walk parameter file, empty = the defaults
  std::chrono::milliseconds connect_timeout{3000};
  std::chrono::milliseconds read_timeout{5000};
  /// How long to wait in BeforeKickOff for a kick-off (0 = forever).
  double kickoff_timeout_s = 120.0;
  bool quiet = false;  ///< no progress lines
  PoseSource pose_source = PoseSource::kVision;
  bool head_scan = true;  ///< pan the head while walking (HeadScan); false = look ahead
};

/// Exit codes of rc3d-agent.
enum ExitCode : int {
  kExitOk = 0,
  kExitServer = 1,    ///< connection failed, server died or closed, or timed out
  kExitUsage = 2,     ///< bad flags or a bad scenario file
  kExitProtocol = 3,  ///< the run could not go on (framing broken, init never accepted)
};

struct HelpRequested {};
/// Flags -> Options, or an error message (or help).
std::variant<Options, std::string, HelpRequested> parse_options(int argc, const char* const* argv);
std::string usage_text();

struct RunSummary {
  int exit_code = kExitOk;
  std::string error;  ///< why the run stopped early, empty when it completed
  long cycles = 0;
  long malformed_messages = 0;
  int falls = 0;
  double scenario_time_s = 0.0;  ///< scenario time reached
  bool completed = false;        ///< scenario duration reached
  std::string motion;            ///< which motion generator ran
  ThinkTimeSummary think;
  double final_roll_rad = 0, final_pitch_rad = 0;
  int robot_type = 0;  ///< the type that ran
};

/// Runs one agent to the end of its scenario. Progress and errors go to `err`.
RunSummary run_agent(const Options& options, std::ostream& err);

/// The summary as one JSON object.
std::string to_json(const RunSummary& summary, const Options& options);

}  // namespace rc3d::agent
