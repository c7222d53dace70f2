// rc3d-agent's TCP runner (agent.hpp).
#include "rc3d/agent/agent.hpp"

#include <chrono>
#include <ostream>
#include <string>

#include "rc3d/agent/agent_cycle.hpp"
#include "rc3d/agent/tcp_client.hpp"

namespace rc3d::agent {

RunSummary run_agent(const Options& o, std::ostream& err) { return run_agent(o, nullptr, err); }

RunSummary run_agent(const Options& o, std::unique_ptr<Behaviour> behaviour, std::ostream& err) {
  AgentCycle agent(o, std::move(behaviour), err);
  if (agent.finished()) return agent.summary();
  TcpClient net;
  if (NetStatus st = net.connect(o.host, o.port, o.connect_timeout); !st.ok()) {
    agent.fail_transport(kExitServer, st.reason, false);
    return agent.summary();
  }
  if (!o.quiet) {
    const auto& scn = agent.scenario();
    err << "rc3d-agent: connected to " << o.host << ":" << o.port << ", "
        << (agent.plays_match() ? "soccer" : "scenario " + scn.name + " (" + scn.source_path + ")")
        << ", motion: " << agent.summary().motion << "\n";
  }
  const auto send = [&](const std::string& bytes) {
    if (bytes.empty()) return true;
    NetStatus st = net.write(bytes, o.read_timeout);
    if (!st.ok()) agent.fail_transport(kExitServer, st.reason, false);
    return st.ok();
  };
  if (!send(agent.start())) return agent.summary();
  std::string in_bytes;
  while (!agent.finished()) {
    in_bytes.clear();
    if (NetStatus st = net.read_some(in_bytes, o.read_timeout); !st.ok()) {
      agent.fail_transport(kExitServer, st.reason, st.code == NetStatus::Code::kTimeout);
      break;
    }
    if (!send(agent.on_bytes(in_bytes, std::chrono::steady_clock::now()))) break;
  }
  return agent.summary();
}

}  // namespace rc3d::agent
