#pragma once
// One headless walk episode: simserver-lite's cycle (rc3d/sim/server/simulation.hpp)
// and the real agent (rc3d/agent/agent_cycle.hpp) in one process, wired by the
// framed messages they would send over TCP. Everything a socket run has is here:
// the parser on both sides, the world model, the walk, the one-cycle action
// latency, beam and vision noise by seed, the sync-mode cycle order. What the
// socket path adds is only time: the runner's kick-off lands a few cycles later
// or earlier depending on the machine, so `kickoff_cycle` can pin it (the
// faithfulness test takes it from a socket run's --log).

#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "rc3d/agent/options.hpp"

namespace rc3d::optimize {

struct EpisodeOptions {
  std::string scenario = "forward";  ///< bundled NAME or a scenario file
  int robot_type = -1;               ///< 0-4; -1 = the scenario's robot_type
  std::string walk_params;           ///< walk parameter file, 'tuned' or 'paper'; empty = tuned
  std::string kick_params;           ///< kick shape file (rc3d-agent --kick-params); empty = built in
  std::string get_up_params;  ///< get-up shape file (rc3d-agent --get-up-params); empty = built in
  std::uint64_t seed = 1;            ///< simserver-lite --seed
  bool noise = true;                 ///< simserver-lite --noise (vision and beam noise)
  int percept_decimals = 2;          ///< simserver-lite --decimals
  /// Cycle whose StartCycle runs (kickOff Left)(playMode PlayOn); must be even (a
  /// monitor cycle). nullopt = the runner's rule: the first monitor cycle after the
  /// ground truth has shown the torso within 0.3 m of the start for 1 s.
  std::optional<std::uint64_t> kickoff_cycle;
  std::uint64_t max_cycles = 100000;  ///< safety stop (33 simulated minutes)
  std::string out_dir;     ///< when set: ground_truth.txt (rc3dGT lines), agent.csv,
                           ///< agent_summary.json, server_log.csv, preview_gains.csv
  bool quiet = true;       ///< agent progress lines off
  agent::PoseSource pose_source = agent::PoseSource::kVision;  ///< rc3d-agent --pose-source
  bool head_scan = true;                                       ///< rc3d-agent --no-head-scan
};

struct EpisodeResult {
  int agent_exit_code = 0;
  std::string error;  ///< why the episode could not run or the agent stopped early
  bool completed = false;
  std::uint64_t cycles = 0;
  std::optional<std::uint64_t> kickoff_cycle;  ///< when the kick-off ran
  double wall_s = 0.0;                          ///< wall time of the cycles
  double simulated_s = 0.0;
  /// Ball and torso ground truth after the kick-off (the kick episodes' score).
  struct Ball {
    double placed_x_m = NAN, placed_y_m = NAN;  ///< world frame, where the scenario put it
    double final_x_m = NAN, final_y_m = NAN;    ///< at the episode's end
    double final_speed_mps = NAN;               ///< still rolling when > 0
    double robot_yaw_rad = NAN;                 ///< torso heading when it was placed
    /// Since PlayOn, when the ball was first 0.02 m from where it was placed, s.
    std::optional<double> moved_s;
  };
  std::optional<Ball> ball;     ///< set when the scenario places the ball
  double min_torso_z_m = NAN;   ///< lowest ground-truth torso after the kick-off (a fall: < 0.25)
};

/// Runs one episode to the agent's end. Agent warnings go to `err`.
EpisodeResult run_episode(const EpisodeOptions& options, std::ostream& err);

}  // namespace rc3d::optimize
