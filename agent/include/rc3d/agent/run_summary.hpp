#pragma once
// How one agent run ended: its exit code and what it counted, and that summary
// as the JSON object rc3d-agent --summary writes.

#include <string>

#include "rc3d/agent/options.hpp"
#include "rc3d/agent/think_time.hpp"

namespace rc3d::agent {

/// Exit codes of rc3d-agent.
enum ExitCode : int {
  kExitOk = 0,
  kExitServer = 1,    ///< connection failed, server died or closed, or timed out
  kExitUsage = 2,     ///< bad flags or a bad scenario file
  kExitProtocol = 3,  ///< the run could not go on (framing broken, init never accepted)
};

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

/// The summary as one JSON object (with the run's scenario and sync flag).
std::string to_json(const RunSummary& summary, const Options& options);

}  // namespace rc3d::agent
