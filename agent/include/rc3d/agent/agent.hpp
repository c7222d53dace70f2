#pragma once
// The agent over TCP: connect, then AgentCycle (agent_cycle.hpp) on every read
// until the scenario ends or the server goes away.

#include <iosfwd>
#include <memory>

#include "rc3d/agent/behaviour.hpp"
#include "rc3d/agent/options.hpp"
#include "rc3d/agent/run_summary.hpp"

namespace rc3d::agent {

/// Runs one agent to the end of its scenario. Progress and errors go to `err`.
RunSummary run_agent(const Options& options, std::ostream& err);
/// The same with `behaviour` instead of the scenario (a match runs until the
/// server closes the connection).
RunSummary run_agent(const Options& options, std::unique_ptr<Behaviour> behaviour,
                     std::ostream& err);

}  // namespace rc3d::agent
