#pragma once
// simserver-lite's referee: the stock rcssserver3d 0.7.3 SoccerRuleAspect and
// BallStateAspect, rule for rule (docs/referee.md). One update() per cycle after the
// physics step, in the stock's order: clock, ball state, half time, the kick-off
// scoring ban, the play mode's rules (kicks, goals, ball out, clearings), the velocity
// history, then the automatic fouls. It moves robots and the ball in the World itself,
// as the stock referee does in ODE, and it draws from glibc's rand() stream exactly as
// the stock referee does.

#include "rc3d/nao/joints.hpp"
#include "rc3d/nao/model.hpp"
#include "rc3d/sim/referee/fouls.hpp"
#include "rc3d/sim/referee/glibc_rand.hpp"
#include "rc3d/sim/referee/match_state.hpp"
#include "rc3d/sim/referee/params.hpp"
#include "rc3d/sim/world.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rc3d::sim::referee {

/// One agent connection as the referee sees it (the GameControlServer's agent list).
struct AgentEntry {
  std::optional<RobotId> robot;  ///< none: connected, no body yet (counts as connected)
  Team team = Team::kNone;       ///< kNone until an init succeeded
  int unum = 0;
  nao::RobotType type = nao::RobotType::kType0;
};

/// What one referee update needs besides the World.
struct RefereeInput {
  /// Every connected agent, in connection order (the stock's agent map order).
  std::vector<AgentEntry> agents;
  /// The ball centre at the collision pass of the last step, i.e. before that step:
  /// the stock goal sensor boxes record the ball there (docs/referee.md §3.2).
  Eigen::Vector3d ball_before_step_m = Eigen::Vector3d::Zero();
};

/// A self collision that froze joints in this update (the stock logs each one).
struct SelfCollisionFreeze {
  RobotId robot;
  Team team = Team::kNone;
  int unum = 0;
  nao::BodyId a, b;
  double game_time_s = 0;
};

/// What one update leaves for the caller: log lines and the self-collision freezes.
struct RefereeOutput {
  std::vector<std::string> log;  ///< the stock referee's error lines, our wording
  std::vector<SelfCollisionFreeze> freezes;
};

/// The result of a `(pass)` request.
struct PassResult {
  bool accepted = false;
  std::string reason;  ///< why not, when refused
};

class Referee {
 public:
  explicit Referee(RefereeParams params = {});
  ~Referee();
  Referee(Referee&&) noexcept;
  Referee& operator=(Referee&&) noexcept;

  const RefereeParams& params() const;

  /// One cycle after World::step(): `dt_s` is the step (0.02 s, passed on as the
  /// stock's float).
  RefereeOutput update(World& world, const RefereeInput& input, float dt_s);

  // ---- trainer commands (executed at StartCycle, before the step) ----
  void set_play_mode(PlayMode mode);
  /// (kickOff Left|Right|None); `coin` is the caller's draw for None.
  void kick_off(Team team, Team coin);
  /// (dropBall): the ball is dropped where it is (DropBall, docs/referee.md §3.2).
  void drop_ball(World& world, const std::vector<AgentEntry>& agents);
  /// (time t), t ≥ 0: the game time only.
  void set_time(float game_time_s);
  void set_score(int left, int right);
  /// (agent) without team and unum: every selected robot is moved 2.5 m towards its
  /// own side (ClearSelectedPlayers), after a shuffle of the agent list.
  void clear_selected(World& world, const std::vector<AgentEntry>& agents,
                      const std::vector<RobotId>& selected);
  /// (repos): the robot to the stock's place outside the field beside the ball
  /// (RepositionOutsidePos with z 1.0), an unsafe move.
  void reposition_outside(World& world, const AgentEntry& agent);

  // ---- effectors (executed before the step) ----
  /// (pass) of `agent` (docs/referee.md §4.7): starts pass mode if every condition
  /// holds, else says which failed.
  PassResult request_pass(World& world, const std::vector<AgentEntry>& agents,
                          const AgentEntry& agent);

  // ---- state ----
  const MatchState& state() const;
  /// Every foul record so far, index 1, 2, ... (the monitor's `foul` predicates).
  const std::vector<FoulRecord>& fouls() const;
  /// True while the self-collision rule keeps `joint` of `robot` frozen.
  bool joint_frozen(RobotId robot, nao::JointId joint) const;
  /// The glibc rand() calls drawn so far (for tests that pin the stream).
  std::uint64_t rand_calls() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rc3d::sim::referee
