// rc3d-sim-bench: simulated seconds per wall second of rc3d::sim::World::step()
// plus perceive() (vision every third cycle, noise on), with 1 and with 11 NAOs
// (and 22, a full game), with one physics thread and with two. The counter `x_realtime` is
// simulated time / wall time (UseRealTime: rates are per wall second; the CPU column gives the
// CPU-bound figure).
//
// Load: every robot stands on both feet and keeps moving head, arms and knees
// with sines (a slow squat), so no body falls asleep (auto-disable) and the foot
// contacts stay active, as in a game.

#include "rc3d/parser/perception.hpp"
#include "rc3d/sim/world.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

using rc3d::nao::JointId;
using rc3d::sim::kStep_s;
using rc3d::sim::RobotId;
using rc3d::sim::TeamSide;
using rc3d::sim::World;

void drive(World& world, RobotId id, std::uint64_t cycle) {
  const double t = static_cast<double>(cycle) * kStep_s;
  const double w = 2 * 3.14159265 * 0.5;  // 0.5 Hz
  world.set_joint_velocity(id, JointId::kHeadYaw, 0.8 * std::cos(w * t));
  world.set_joint_velocity(id, JointId::kHeadPitch, 0.3 * std::cos(w * t));
  world.set_joint_velocity(id, JointId::kLShoulderPitch, -1.0 * std::cos(w * t));
  world.set_joint_velocity(id, JointId::kRShoulderPitch, 1.0 * std::cos(w * t));
  // Squat: hip +a, knee -2a, ankle +a keeps the torso upright over the feet.
  const double a = 0.4 * std::sin(w * t);
  for (auto [hip, knee, ankle] :
       {std::tuple{JointId::kLHipPitch, JointId::kLKneePitch, JointId::kLAnklePitch},
        std::tuple{JointId::kRHipPitch, JointId::kRKneePitch, JointId::kRAnklePitch}}) {
    world.set_joint_velocity(id, hip, a);
    world.set_joint_velocity(id, knee, -2 * a);
    world.set_joint_velocity(id, ankle, a);
  }
}

void BM_StepAndPerceive(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  World world(rc3d::sim::WorldParams{
      .vision_noise = true, .seed = 1, .physics_threads = static_cast<int>(state.range(1))});
  std::vector<RobotId> ids;
  for (int i = 0; i < robots; ++i) {
    const RobotId id = world.add_robot(rc3d::nao::RobotType::kType0);
    const bool left = i % 2 == 0;
    world.set_robot_identity(id, left ? "Left" : "Right", i / 2 + 1,
                             left ? TeamSide::kLeft : TeamSide::kRight);
    // Spread over the field, 2 m apart, away from the ball.
    world.place_robot(id, (left ? -1 : 1) * (3.0 + 2.0 * (i / 2 % 5)),
                      -8.0 + 2.0 * (i / 10 + i % 5), 0.4, left ? 0.0 : 3.14159265);
    ids.push_back(id);
  }
  for (int i = 0; i < 25; ++i) world.step();  // land on the feet
  rc3d::parser::Perception p;
  std::uint64_t cycle = 0;
  for (auto _ : state) {
    for (RobotId id : ids) drive(world, id, cycle);
    world.step();
    const bool vision = cycle % 3 == 0;
    for (RobotId id : ids) {
      world.perceive(id, vision, p);
      benchmark::DoNotOptimize(p);
    }
    ++cycle;
  }
  int standing = 0;
  for (RobotId id : ids) standing += world.ground_truth(id).torso.p_world_m.z() > 0.25 ? 1 : 0;
  state.counters["x_realtime"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kStep_s, benchmark::Counter::kIsRate);
  state.counters["standing_at_end"] = standing;
}

// Args: robots, physics threads (WorldParams::physics_threads).
BENCHMARK(BM_StepAndPerceive)
    ->ArgNames({"naos", "threads"})
    ->Args({1, 1})
    ->Args({11, 1})
    ->Args({11, 2})
    ->Args({22, 1})
    ->Args({22, 2})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
