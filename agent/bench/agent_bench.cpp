// rc3d-agent-bench: the agent's per-cycle work without sockets, on a percept
// captured from the real rcssserver3d (tests/data/rcssserver3d/standing.txt):
// parse, world model, motion (walk engine when built), command writing.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>
#include <vector>

#include "rc3d/agent/motion.hpp"
#include "rc3d/agent/world_model.hpp"
#include "rc3d/parser/effectors.hpp"
#include "rc3d/parser/perception.hpp"

namespace {

std::vector<std::string> captured_percepts() {
  std::vector<std::string> lines;
  std::ifstream in(std::string(RC3D_SHARED_DATA_DIR) + "/standing.txt");
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] == '(') lines.push_back(line);
  return lines;
}

void BM_ParseAndWorldModel(benchmark::State& state) {
  const auto lines = captured_percepts();
  if (lines.empty()) {
    state.SkipWithError("standing.txt capture not found");
    return;
  }
  rc3d::parser::Perception p;
  rc3d::agent::WorldModel world;
  std::size_t i = 0;
  for (auto _ : state) {
    if (!rc3d::parser::parse_perception(lines[i++ % lines.size()], p)) continue;
    benchmark::DoNotOptimize(world.update(p, 0.02));
  }
}
BENCHMARK(BM_ParseAndWorldModel);

/// One full agent cycle minus the socket: parse, world model, motion, 22 hinges + syn.
void BM_AgentCycle(benchmark::State& state) {
  const auto lines = captured_percepts();
  if (lines.empty()) {
    state.SkipWithError("standing.txt capture not found");
    return;
  }
  rc3d::parser::Perception p;
  rc3d::agent::WorldModel world;
  std::string error;
  auto motion = rc3d::agent::make_motion(rc3d::nao::RobotType::kType0, "", error);
  if (!motion) {
    state.SkipWithError(error.c_str());
    return;
  }
  rc3d::parser::CommandWriter writer;
  const rc3d::nao::WalkCommand walk{state.range(0) / 10.0, 0.0, 0.0};
  std::size_t i = 0;
  for (auto _ : state) {
    if (rc3d::parser::parse_perception(lines[i++ % lines.size()], p)) world.update(p, 0.02);
    const rc3d::agent::MotionInput in{
        .command = walk, .world = &world.state(), .fall_request = std::nullopt, .kick = std::nullopt};
    const auto out = motion->update(in, 0.02);
    writer.clear();
    for (int j = 0; j < rc3d::nao::kJointCountNoToes; ++j)
      (void)writer.hinge(rc3d::nao::joint_at(j), out.velocity_radps[static_cast<std::size_t>(j)]);
    writer.syn();
    benchmark::DoNotOptimize(writer.message().data());
  }
  state.SetLabel(motion->name());
}
BENCHMARK(BM_AgentCycle)->Arg(0)->Arg(3)->ArgName("vx_dmps");

}  // namespace

BENCHMARK_MAIN();
