// One cycle of the Server, in the order of server.hpp (protocol.md §2.2).
#include "server_impl.hpp"

namespace rc3d::sim::server {

void Server::Impl::run_cycle() {
  cycle_posted = false;
  if (finished) return;
  const std::uint64_t cycle = ++counters.cycles;
  const bool monitor_cycle = cycle % 2 == 0;

  // 1. StartCycle.
  for (auto& [id, agent] : agents)
    if (cycle >= agent->first_cycle) execute_agent_commands(*agent);
  if (monitor_cycle) execute_trainer_commands();
  if (finished) return;
  const std::vector<Player*> cycle_players = players();
  sim.deliver_says(cycle_players);

  // 2. SenseAgent.
  sense_agents();

  // 3. Physics, 4. game control.
  for (const auto& f : sim.physics_and_referee(cycle_players)) log_freeze(f);

  // 5. EndCycle.
  for (auto& [id, agent] : agents) make_percept(*agent);
  const auto entries = ground_truth_entries();
  send_monitor_output(monitor_cycle, entries);
  write_log_row(entries);
  write_record_line(cycle);

  if (options.duration_s && world.time_s() >= *options.duration_s - 1e-9) {
    log("simserver-lite: --duration " + format_seconds(*options.duration_s) + " s reached after " +
        std::to_string(cycle) + " cycles");
    // Let the last percepts and monitor messages go out first.
    post_shutdown();
    return;
  }
  if (options.sync_mode) schedule_sync_cycle();
}

}  // namespace rc3d::sim::server
