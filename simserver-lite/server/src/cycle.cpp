// One cycle of the Server, in the order of server.hpp (protocol.md §2.2).
#include "server_impl.hpp"

namespace rc3d::sim::server {

void Server::Impl::run_cycle() {
  cycle_posted = false;
  if (finished) return;
  const std::uint64_t cycle = ++counters.cycles;
  // The stock MonitorControl (step 0.04 s) runs its StartCycle (the trainer's
  // commands) in a cycle whose start its due time has reached; its EndCycle is checked
  // again after the step moved the clock 0.02 s on, and runs one cycle later. So its
  // message goes out at the end of the cycle after the one that read the trainer.
  const bool trainer_cycle = cycle % 2 == 0;
  const bool monitor_output_cycle = cycle > 1 && !trainer_cycle;

  // 1. StartCycle.
  for (auto& [id, agent] : agents)
    if (cycle >= agent->first_cycle) execute_agent_commands(*agent);
  if (trainer_cycle) execute_trainer_commands();
  if (finished) return;
  const std::vector<Player*> cycle_players = players();
  sim.deliver_says(cycle_players);

  // 2. SenseAgent.
  sense_agents();

  // 3. Physics, 4. game control.
  const RefereeReport report = sim.physics_and_referee(cycle_players);
  for (const auto& f : report.freezes) log_freeze(f);
  for (const auto& line : report.log) log("simserver-lite: " + line);

  // 5. EndCycle.
  for (auto& [id, agent] : agents) make_percept(*agent);
  const auto entries = ground_truth_entries();
  send_monitor_output(monitor_output_cycle, entries);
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
