#pragma once
// A match on simserver-lite in one process, for the soccer tests: the Simulation
// (rc3d/sim/server/simulation.hpp) and one AgentCycle with a SoccerBehaviour per
// player, wired by the framed messages they would send over TCP, in the sync-mode
// cycle order of rc3d-episode (optimize/), with trainer commands on monitor cycles.

#include <deque>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "rc3d/agent/agent_cycle.hpp"
#include "rc3d/parser/server.hpp"
#include "rc3d/sim/server/simulation.hpp"
#include "rc3d/sim/server/trainer.hpp"
#include "rc3d/soccer/soccer_behaviour.hpp"

namespace rc3d::soccer::test {

class InProcessMatch {
 public:
  struct Seat {
    std::string team;
    int unum = 0;
    std::unique_ptr<agent::AgentCycle> agent;
    SoccerBehaviour* behaviour = nullptr;  ///< owned by `agent`
    sim::server::Player player;
  };

  explicit InProcessMatch(std::uint64_t seed, bool noise = true);

  /// Adds a player (before the first step): it connects and inits in the next cycles.
  Seat& add_player(const std::string& team, int unum, int robot_type = 0,
                   SoccerBehaviour::Params params = {});
  /// Runs at the next monitor cycle.
  void trainer(sim::server::TrainerCommand command) { trainer_queue_.push_back(std::move(command)); }
  /// One 20 ms cycle.
  void step();
  void run_cycles(int cycles) {
    for (int i = 0; i < cycles; ++i) step();
  }

  sim::server::Simulation& sim() { return sim_; }
  std::deque<Seat>& seats() { return seats_; }
  std::uint64_t cycle() const { return cycle_; }
  /// Ball centre, world frame.
  Eigen::Vector3d ball_world_m() const { return sim_.world.ball().p_world_m; }
  /// A player's torso position and heading (world frame).
  Pose2 truth(const Seat& seat) const;

 private:
  sim::server::Simulation sim_;
  std::ostringstream agent_log_;  ///< the agents' warnings (outlives them)
  std::deque<Seat> seats_;
  std::vector<sim::server::Player*> players_;
  std::vector<sim::server::TrainerCommand> trainer_queue_;
  parser::EffectorMessage scratch_;
  std::vector<std::string> next_percepts_;
  std::uint64_t cycle_ = 0;
  sim::server::Complaint complain_;
};

}  // namespace rc3d::soccer::test
