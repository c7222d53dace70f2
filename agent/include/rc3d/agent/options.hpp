#pragma once
// What one agent run is asked to do: rc3d-agent's flags as a value, and the
// parser of those flags. Shared by the TCP runner (agent.hpp), the agent's cycle
// (agent_cycle.hpp) and the in-process episode (optimize/).

#include <chrono>
#include <string>
#include <variant>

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
  std::string
      kick_params_path;  ///< every kick with this shape (kick_keyframes.hpp), empty = built in
  /// Both get-ups with this shape (get_up_keyframes.hpp) over the type's, empty = built in.
  std::string get_up_params_path;
  std::chrono::milliseconds connect_timeout{3000};
  std::chrono::milliseconds read_timeout{5000};
  /// How long to wait in BeforeKickOff for a kick-off (0 = forever).
  double kickoff_timeout_s = 120.0;
  bool quiet = false;  ///< no progress lines
  PoseSource pose_source = PoseSource::kVision;
  bool head_scan = true;  ///< pan the head while walking (HeadScan); false = look ahead
  /// Play a match (the soccer behaviour) instead of a scenario: from the init in
  /// every play mode until the server closes the connection.
  bool soccer = false;
};

struct HelpRequested {};
/// Flags -> Options, or an error message (or help).
std::variant<Options, std::string, HelpRequested> parse_options(int argc, const char* const* argv);
std::string usage_text();

}  // namespace rc3d::agent
