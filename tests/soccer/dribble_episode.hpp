#pragma once
// One unopposed dribble on simserver-lite, in process (in_process_match.hpp): one
// player of the left team, the ball and the player put at a start spot by the
// trainer, play on, until a goal, the ball out of play or a timeout. The figures
// of the dribble benchmark (rc3d-dribble, ./run experiment dribble) and the
// dribble's scenario test.

#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "rc3d/soccer/geometry.hpp"
#include "rc3d/soccer/soccer_behaviour.hpp"

namespace rc3d::soccer::test {

/// Where an episode starts: the ball and the player (world frame = the left team's
/// field frame).
struct DribbleSpot {
  std::string name;
  Vec2 ball_m = Vec2::Zero();
  Pose2 robot;
};

/// The benchmark's spots: the ball at the centre (the player behind it, or beside
/// it facing the touch line), and 5 m out from the goal at 40 deg either side (the
/// player 0.8 m behind it, facing along the field).
std::span<const DribbleSpot> dribble_spots();

struct DribbleEpisodeOptions {
  std::uint64_t seed = 1;
  int robot_type = 0;
  DribbleSpot spot;
  double timeout_s = 120.0;  ///< of play, after the ball is put
  bool noise = true;         ///< the server's vision and beam noise
  /// Every trace_every_s of play: time, the player (truth), the ball, the walk
  /// command and whether it dribbles, one line to `trace` (none if null).
  std::ostream* trace = nullptr;
  /// Parameters of the player changed from its type's defaults (dribble_param_names()).
  std::vector<std::pair<std::string, double>> params;
  double trace_every_s = 0.5;
};

struct DribbleEpisodeResult {
  /// "goal", "timeout", or the play mode that ended play ("goal_kick_right", ...).
  std::string end;
  bool goal = false;
  double time_s = 0.0;          ///< of play, to the goal or the end
  double start_to_goal_m = 0.0; ///< the ball's distance to the centre of their goal line at the start
  double progress_m = 0.0;      ///< ... minus that distance at the end
  double ball_speed_mps = 0.0;  ///< progress_m / time_s: toward the goal
  int losses = 0;               ///< the dribble lost the ball (back to lining up)
  int falls = 0;                ///< the ground-truth torso below 0.25 m
  double dribbling_fraction = 0.0;  ///< of the cycles with the player on its feet
  double mean_abs_vy_mps = 0.0;     ///< commanded sideways speed while dribbling
  double mean_vx_mps = 0.0;         ///< commanded forward speed while dribbling
  long kicks = 0;
  Vec2 ball_end_m = Vec2::Zero();
};

/// The player's parameters a benchmark may change, by name ("dribble.speed_mps", ...).
std::vector<std::string> dribble_param_names();
/// Sets the parameter `name` of `params`; false if there is no such name.
bool set_dribble_param(SoccerBehaviour::Params& params, const std::string& name, double value);

DribbleEpisodeResult run_dribble_episode(const DribbleEpisodeOptions& options);

/// The result as one JSON object (one line).
std::string to_json(const DribbleEpisodeOptions& options, const DribbleEpisodeResult& result);

}  // namespace rc3d::soccer::test
