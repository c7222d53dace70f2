// rc3d-agent: one NAO agent that runs a scenario, or plays soccer (--soccer),
// against a SimSpark server.
#include <fstream>
#include <iostream>
#include <memory>
#include <variant>

#include "rc3d/agent/agent.hpp"
#include "rc3d/soccer/soccer_behaviour.hpp"

int main(int argc, char** argv) {
  const auto parsed = rc3d::agent::parse_options(argc, argv);
  if (std::holds_alternative<rc3d::agent::HelpRequested>(parsed)) {
    std::cout << rc3d::agent::usage_text();
    return 0;
  }
  if (const auto* err = std::get_if<std::string>(&parsed)) {
    std::cerr << "rc3d-agent: " << *err << "\n";
    return rc3d::agent::kExitUsage;
  }
  const auto& options = std::get<rc3d::agent::Options>(parsed);
  std::unique_ptr<rc3d::agent::Behaviour> soccer;
  if (options.soccer)
    soccer = std::make_unique<rc3d::soccer::SoccerBehaviour>(
        options.team, options.unum,
        rc3d::soccer::SoccerBehaviour::Params::for_type(
            rc3d::nao::robot_type_from_int(options.robot_type).value_or(rc3d::nao::RobotType::kType0)));
  const rc3d::agent::RunSummary summary =
      rc3d::agent::run_agent(options, std::move(soccer), std::cerr);
  const auto& t = summary.think;
  const char* done = options.soccer ? "match over" : "scenario completed";
  std::cerr << "rc3d-agent: " << (summary.completed ? done : "stopped") << " after "
            << summary.cycles << " cycles, " << (options.soccer ? "play" : "scenario") << " time "
            << summary.scenario_time_s
            << " s, falls " << summary.falls << ", malformed messages "
            << summary.malformed_messages << "\n"
            << "rc3d-agent: think time per cycle: p50 " << t.p50_ms << " ms, p99 " << t.p99_ms
            << " ms, max " << t.max_ms << " ms\n";
  if (!options.summary_path.empty()) {
    std::ofstream out(options.summary_path);
    out << rc3d::agent::to_json(summary, options) << "\n";
    if (!out) {
      std::cerr << "rc3d-agent: cannot write " << options.summary_path << "\n";
      if (summary.exit_code == 0) return rc3d::agent::kExitUsage;
    }
  }
  return summary.exit_code;
}
