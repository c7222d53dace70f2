#pragma once
// The transport-free part of simserver-lite's cycle (server.hpp has the order):
// the world, the referee, the per-agent rules (scene, init, beam, hinge, say,
// percept schedule, self-collision freeze) and the trainer commands (kick-off, play
// mode, placement, kill, push, ...). The Asio Server feeds it commands read from
// sockets; rc3d-episode (optimize/) feeds it an agent and its trainer commands in
// the same process. Both run exactly these steps, so one seed gives one trajectory
// either way.

#include "rc3d/parser/server.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/sim/server/game_state.hpp"
#include "rc3d/sim/server/hear.hpp"
#include "rc3d/sim/server/options.hpp"
#include "rc3d/sim/server/trainer.hpp"
#include "rc3d/sim/referee/referee.hpp"
#include "rc3d/sim/referee/team_registry.hpp"
#include "rc3d/sim/world.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rc3d::sim::server {

/// What the server knows of one agent apart from its connection: the commands
/// waiting for the next StartCycle, its robot, its identity and percept count.
struct Player {
  std::vector<parser::Command> pending;  ///< commands to execute at the next StartCycle
  std::optional<RobotId> robot;
  nao::RobotType type = nao::RobotType::kType0;
  Team team = Team::kNone;
  int unum = 0;
  bool initialised = false;  ///< an init was accepted once (a refused one may be retried)
  bool announce = false;     ///< next GS carries unum/team
  bool killed = false;       ///< trainer kill: robot gone, last percept repeated
  std::uint64_t percepts_made = 0;
  HearBudget hear_budget;
  std::vector<parser::Hear> hear;
};

/// Receives a complaint about one player's input (the server logs it with the peer).
using Complaint = std::function<void(std::string_view reason)>;

/// A self-collision that froze joints this cycle (the stock server logs each as
/// `ANALYSECOLLISIONS: Collision GTime ...`).
struct SelfCollisionFreeze {
  const Player* player;
  nao::BodyId a, b;
  double game_time_s;
};

/// What the referee of one cycle leaves for the log.
struct RefereeReport {
  std::vector<SelfCollisionFreeze> freezes;
  std::vector<std::string> log;  ///< the referee's complaints (stock: error lines)
};

/// What a trainer command leaves to the transport; the Simulation did the rest.
struct TrainerOutcome {
  bool kill_simulation = false;       ///< (killsim): the server shuts down
  bool full_state_requested = false;  ///< (reqfullstate): the sender's next message is a full state
  /// (rc3dGroundTruth on|off|once): the sender's ground-truth stream.
  std::optional<trainer::GroundTruthStream::Mode> ground_truth;
  /// (kill ..): this player's robot and team slot are gone (Player::killed is set);
  /// its connection keeps getting its last percept.
  Player* killed = nullptr;
};

class Simulation {
 public:
  /// Uses options.noise, seed, ground_truth_in_see, percept_decimals and first_see_message.
  explicit Simulation(const ServerOptions& options);

  World world;
  std::mt19937_64 rng;  ///< beam noise and the kick-off coin
  referee::TeamRegistry teams;
  referee::Referee referee;

  /// The game state: play mode, clock, score, half (the referee's).
  const referee::MatchState& game() const { return referee.state(); }

  /// StartCycle for one player: its pending commands in arrival order (`syn` is
  /// the transport's business and never reaches here). Say events are kept for
  /// deliver_says().
  void execute_commands(Player& player, const Complaint& complain);
  /// Say events of this StartCycle -> hear entries of every listener, in the
  /// order self, teammate, opponent. `players` in connection order.
  void deliver_says(const std::vector<Player*>& players);
  /// Steps 3 and 4 of the cycle: World::step(), then the referee (clock, play modes,
  /// fouls, self-collision freezes; docs/referee.md). Returns what it logs.
  RefereeReport physics_and_referee(const std::vector<Player*>& players);
  /// EndCycle for one player: the framed percept to send at the next SenseAgent,
  /// or an empty string (no robot, or before its first percept).
  std::string make_percept(Player& player);

  /// One trainer command, at StartCycle on a monitor cycle (protocol.md §10.4 and
  /// ours, trainer.hpp). A player is named by team and unum (the first of `players`,
  /// in connection order, that has a robot); (select) keeps the selection that an
  /// incomplete (kill)/(repos) falls back on. A command naming no player is a
  /// complaint, and has no effect.
  TrainerOutcome execute_trainer(const TrainerCommand& command,
                                 const std::vector<Player*>& players, const Complaint& complain);

  /// The trainer's (kickOff TEAM): the coin for kNone is drawn in every case, as
  /// the server always drew it.
  void kick_off(Team team);
  /// Frees the player's robot and team slot (connection closed or trainer kill);
  /// the player is team-less afterwards.
  void remove_player(Player& player);

  /// `wanted`, or the first of wanted + (1, 0, 0), wanted - (1, 0, 0), wanted +
  /// (2, 0, 0), ... whose 1 m x 1 m column is clear of every other robot's bounds.
  Eigen::Vector3d free_spot(RobotId self, const Eigen::Vector3d& wanted) const;

 private:
  struct SayEvent {
    const Player* speaker;
    std::string message;
  };

  void execute(Player& p, const Complaint& c, parser::command::Scene& scene);
  void execute(Player& p, const Complaint& c, parser::command::Init& init);
  void execute(Player& p, const Complaint& c, parser::command::Beam& beam);
  void execute(Player& p, const Complaint& c, parser::command::Hinge& hinge);
  void execute(Player& p, const Complaint& c, parser::command::Say& say);
  void execute(Player& p, const Complaint& c, parser::command::Syn& syn);
  void execute(Player& p, const Complaint& c, parser::command::Pass& pass);
  void execute(Player& p, const Complaint& c, parser::command::Unknown& unknown);
  template <typename C>
  static void warn_before_body(const Complaint& complain, const C& command);
  static void warn_no_effector(const Complaint& complain, std::string_view name);
  /// The arguments of one execute_trainer call.
  struct TrainerCall {
    const std::vector<Player*>& players;
    const Complaint& complain;
    TrainerOutcome outcome;
  };
  void trainer_command(const trainer::SetPlayMode& c, TrainerCall& call);
  void trainer_command(const trainer::KickOff& c, TrainerCall& call);
  void trainer_command(const trainer::DropBall& c, TrainerCall& call);
  void trainer_command(const trainer::Ball& c, TrainerCall& call);
  void trainer_command(const trainer::Agent& c, TrainerCall& call);
  void trainer_command(const trainer::Select& c, TrainerCall& call);
  void trainer_command(const trainer::Kill& c, TrainerCall& call);
  void trainer_command(const trainer::Repos& c, TrainerCall& call);
  void trainer_command(const trainer::Time& c, TrainerCall& call);
  void trainer_command(const trainer::Score& c, TrainerCall& call);
  void trainer_command(const trainer::ReqFullState& c, TrainerCall& call);
  void trainer_command(const trainer::KillSim& c, TrainerCall& call);
  void trainer_command(const trainer::GetAck& c, TrainerCall& call);
  void trainer_command(const trainer::GroundTruthStream& c, TrainerCall& call);
  void trainer_command(const trainer::Push& c, TrainerCall& call);
  void trainer_command(const trainer::Ignored& c, TrainerCall& call);
  static Player* find_player(const std::vector<Player*>& players, Team team, int unum);
  /// The player a PlayerRef names, or the selected one when it is incomplete.
  Player* resolve(const std::vector<Player*>& players, const trainer::PlayerRef& ref) const;
  void select_next(const std::vector<Player*>& players);
  /// The referee's view of the agent list (killed players are gone).
  static std::vector<referee::AgentEntry> referee_agents(const std::vector<Player*>& players);

  bool noise_;
  int percept_decimals_;
  int first_see_message_;
  std::vector<SayEvent> says_;
  /// Players whose (pass) ran at this StartCycle, for the pre-physics update.
  std::vector<const Player*> pass_requests_;
  /// The trainer's selected player (team, unum), set by (select ..).
  std::optional<std::pair<Team, int>> selected_;
};

}  // namespace rc3d::sim::server
