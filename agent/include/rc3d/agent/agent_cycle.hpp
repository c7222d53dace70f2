#pragma once
// The agent without its transport: the connection sequence of protocol.md §3 and
// one cycle per percept (frame -> parse -> world model -> behaviour -> motion ->
// hinge commands -> frame), as bytes in and bytes out. run_agent() puts a TCP
// client around it; rc3d-episode (optimize/) wires it to an in-process
// simserver-lite, so both run the same agent.

#include <chrono>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>

#include "rc3d/agent/behaviour.hpp"
#include "rc3d/agent/options.hpp"
#include "rc3d/agent/run_summary.hpp"
#include "rc3d/scenario/scenario.hpp"

namespace rc3d::agent {

class AgentCycle {
 public:
  /// Loads the scenario and the walk parameters and opens the log. On failure
  /// finished() is true and summary() says why (exit code kExitUsage).
  /// Progress and warnings go to `err`, which must outlive this object.
  AgentCycle(const Options& options, std::ostream& err);
  /// With `behaviour` instead of the scenario of `options` (nullptr: the scenario).
  AgentCycle(const Options& options, std::unique_ptr<Behaviour> behaviour, std::ostream& err);
  ~AgentCycle();
  AgentCycle(AgentCycle&&) noexcept;
  AgentCycle& operator=(AgentCycle&&) noexcept;

  /// The first message after connecting (scene), framed.
  std::string start();
  /// Bytes received from the server (any cut); returns the framed reply to send
  /// (empty when no whole percept arrived). `arrived` is when they were read,
  /// for the think time.
  std::string on_bytes(std::string_view bytes,
                       std::chrono::steady_clock::time_point arrived =
                           std::chrono::steady_clock::now());
  /// The run is over: scenario done, a fall timeout, a failure, or a match's end.
  bool finished() const;
  /// Ends the run with a transport failure (exit code and reason), adding where
  /// the scenario was.
  void fail_transport(int exit_code, const std::string& reason, bool read_timeout);
  /// What happened so far (final once finished()).
  RunSummary summary() const;
  /// The scenario being run (empty when it failed to load, or for a match).
  const scenario::Scenario& scenario() const;
  /// The behaviour plays a match (Behaviour::plays_match()).
  bool plays_match() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rc3d::agent
