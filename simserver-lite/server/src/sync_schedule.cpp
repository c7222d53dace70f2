// When the next cycle runs: every 20 ms in real-time mode; in sync mode once every
// agent is ready (the policies of server.hpp: grace, new connections, the start
// hold, silent agents and --sync-timeout), paused while nobody is there to simulate.
#include "server_impl.hpp"

#include <algorithm>

namespace rc3d::sim::server {

void Server::Impl::start() {
  accept_agent();
  accept_monitor();
  if (options.sync_mode) {
    schedule_sync_cycle();
  } else {
    next_deadline = Clock::now() + kCyclePeriod;
    arm_cycle_timer();
  }
}

void Server::Impl::arm_cycle_timer() {
  cycle_timer.expires_at(next_deadline);
  cycle_timer.async_wait([self = shared_from_this()](boost::system::error_code ec) {
    if (ec || self->finished) return;
    self->run_cycle();
    // No catch-up after a slow cycle: surplus real time is discarded (§2.1).
    self->next_deadline = std::max(self->next_deadline + kCyclePeriod, Clock::now());
    if (!self->finished) self->arm_cycle_timer();
  });
}

/// --sync-start-agents N: no first cycle before N agent connections have each sent
/// a message.
bool Server::Impl::start_held() const {
  if (counters.cycles > 0 || options.sync_start_agents == 0) return false;
  const auto heard = std::count_if(agents.begin(), agents.end(),
                                   [](const auto& entry) { return entry.second->any_frame; });
  return static_cast<std::size_t>(heard) < options.sync_start_agents;
}

/// One agent's part of sync_readiness(): may the next cycle start as far as this
/// agent is concerned? Sets `any_active` if the agent needs the simulation to run.
bool Server::Impl::agent_ready(AgentSession& agent, Clock::time_point now, bool& any_active) {
  const auto grace_wait = std::chrono::duration<double>(options.sync_grace_wait_s);
  if (agent.killed) {
    // Its client still gets the last percept each cycle; wait for its (syn) as for
    // any agent (it is not in the grace period any more).
    any_active = true;
    return agent.synced || agent.percepts_sent == 0;
  }
  if (!agent.robot) {
    if (!agent.any_frame) {
      // A new connection: wait (briefly) for its first message so that the cycle
      // of its scene does not depend on timing; a client that connects and stays
      // silent (a port probe) must not stop the simulation.
      const bool ready = now - agent.connected_at >= grace_wait;
      if (!ready) any_active = true;
      return ready;
    }
    if (!agent.pending.empty()) any_active = true;  // a scene to execute
    return true;
  }
  any_active = true;
  if (agent.percepts_sent == 0 || agent.synced) return true;
  if (agent.percepts_made > kSyncGraceCycles) return false;
  const bool ready =
      agent.frame_since_percept || agent.grace_expired || now - agent.waiting_since >= grace_wait;
  if (ready && !agent.frame_since_percept) agent.grace_expired = true;
  return ready;
}

/// Sync mode: may the next cycle start? Handles grace, logs and timeouts.
Server::Impl::Readiness Server::Impl::sync_readiness() {
  if (start_held()) return Readiness::kPaused;
  const auto now = Clock::now();
  bool any_active = false;
  bool all_ready = true;
  std::vector<std::uint64_t> timed_out;
  for (auto& [id, agent] : agents) {
    if (agent_ready(*agent, now, any_active)) {
      agent->waiting_since = now;
      agent->last_wait_log = now;
      continue;
    }
    all_ready = false;
    const auto waited = std::chrono::duration<double>(now - agent->waiting_since).count();
    if (options.sync_timeout_s > 0 && waited >= options.sync_timeout_s) {
      timed_out.push_back(id);
    } else if (now - agent->last_wait_log >= std::chrono::seconds(1)) {
      agent->last_wait_log = now;
      log_client(*agent, "agent",
                 "sync mode: waiting for (syn) for " + format_seconds(waited) + " s (" +
                     std::to_string(agent->percepts_sent) + " percepts sent, " +
                     std::to_string(agent->frames_received) + " messages received)");
    }
  }
  for (const auto id : timed_out)
    close_agent(id, "sync mode: no (syn) for " + format_seconds(options.sync_timeout_s) +
                        " s (--sync-timeout): connection closed");
  if (!timed_out.empty()) return sync_readiness();
  if (!any_active) return Readiness::kPaused;
  return all_ready ? Readiness::kReady : Readiness::kWaiting;
}

void Server::Impl::schedule_sync_cycle() {
  if (finished || cycle_posted) return;
  if (sync_readiness() == Readiness::kReady) {
    cycle_posted = true;
    asio::post(io, [self = shared_from_this()] { self->run_cycle(); });
    return;
  }
  if (waiting) return;
  waiting = true;
  wait_timer.expires_after(kSyncPoll);
  wait_timer.async_wait([self = shared_from_this()](boost::system::error_code ec) {
    self->waiting = false;
    if (ec || self->finished) return;
    // Paused (no active agent, or the start held): trainer commands still work.
    if (self->sync_readiness() == Readiness::kPaused) self->run_paused_trainer();
    self->schedule_sync_cycle();
  });
}

void Server::Impl::run_paused_trainer() {
  bool any = false;
  for (auto& [id, monitor] : monitors) any = any || !monitor->pending.empty();
  if (!any) return;
  execute_trainer_commands();
  if (finished) return;
  const auto fouls = take_new_fouls();
  for (auto& [id, monitor] : monitors) send(*monitor, monitor_message(*monitor, false, fouls));
}

}  // namespace rc3d::sim::server
