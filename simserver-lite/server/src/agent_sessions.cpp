// Agent sessions: a new connection, its messages in (queued for StartCycle, (syn)
// noted for sync mode) and its percepts out (SenseAgent, EndCycle).
#include "server_impl.hpp"

#include <variant>

namespace rc3d::sim::server {

void Server::Impl::on_agent_connected(const std::shared_ptr<AgentSession>& agent) {
  agent->id = next_connection_id++;
  agent->connected_at = Clock::now();
  if (!agents.empty()) agent->first_cycle = counters.cycles + 2;
  agent->waiting_since = agent->connected_at;
  agent->last_wait_log = agent->waiting_since;
  agents.emplace(agent->id, agent);
  ++counters.agents_connected;
  log("simserver-lite: agent " + agent->peer + " (#" + std::to_string(agent->id) + ") connected");
  read_agent(agent);
}

void Server::Impl::on_agent_frame(AgentSession& agent, std::string_view frame) {
  agent.any_frame = true;
  ++agent.frames_received;
  agent.frame_since_percept = true;
  parser::parse_effector_message(frame, agent.scratch);
  for (const auto& error : agent.scratch.errors)
    log_client(agent, "agent",
               "command dropped: " + error.reason + " (byte " + std::to_string(error.offset) +
                   " of a " + std::to_string(frame.size()) + "-byte message)");
  for (auto& command : agent.scratch.commands) {
    if (std::holds_alternative<parser::command::Syn>(command)) {
      agent.synced = true;
    } else {
      agent.pending.push_back(std::move(command));
    }
  }
}

void Server::Impl::execute_agent_commands(AgentSession& agent) {
  sim.execute_commands(agent, [&](std::string_view reason) { log_client(agent, "agent", reason); });
}

std::vector<Player*> Server::Impl::players() {
  std::vector<Player*> list;
  list.reserve(agents.size());
  for (auto& [id, agent] : agents) list.push_back(agent.get());
  return list;
}

void Server::Impl::sense_agents() {
  for (auto& [id, agent] : agents) {
    if (agent->killed) {
      // Upstream keeps re-sending the last percept verbatim after a kill.
      if (!agent->last_percept.empty()) {
        send(*agent, agent->last_percept);
        ++agent->percepts_sent;
        agent->synced = false;
      }
      continue;
    }
    if (agent->next_percept.empty()) continue;
    agent->last_percept = std::move(agent->next_percept);
    agent->next_percept.clear();
    agent->frame_since_percept = false;
    agent->grace_expired = false;
    ++agent->percepts_sent;
    send(*agent, agent->last_percept);
  }
  // send() may have dropped a client that does not read; it is closed later, from
  // the io_context, so the session list of this cycle holds.
}

void Server::Impl::make_percept(AgentSession& agent) {
  std::string framed = sim.make_percept(agent);
  if (framed.empty()) return;
  agent.next_percept = std::move(framed);
  agent.synced = false;
}

}  // namespace rc3d::sim::server
