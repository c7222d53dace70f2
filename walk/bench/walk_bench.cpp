// rc3d-walk-bench: the cost of the walk engine per agent cycle.
//   BM_WalkEngineUpdate/<mode>  one WalkEngine::update (20 ms: ten 2 ms preview
//                               steps per axis, plan, IK, joint control)
//   BM_PreviewGains             compute_preview_gains (DARE + 500 preview gains)
//   BM_LegIk, BM_CentreOfMass   the kinematics inside each update

#include <benchmark/benchmark.h>

#include "rc3d/nao/kinematics.hpp"
#include "rc3d/walk/walk_engine.hpp"

#include <random>
#include <variant>

namespace {

using rc3d::walk::WalkCommand;
using rc3d::walk::WalkEngine;

WalkEngine make_engine() {
  auto made = WalkEngine::create(rc3d::walk::WalkParams{});
  return std::move(std::get<WalkEngine>(made));
}

/// mode 0: steady forward walk; 1: a new random walk vector every cycle (the
/// plan and the ZMP window are redone each cycle); 2: standing.
void BM_WalkEngineUpdate(benchmark::State& state) {
  WalkEngine engine = make_engine();
  const int mode = static_cast<int>(state.range(0));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  rc3d::walk::MeasuredState measured;
  measured.joints_valid = true;
  measured.trunk_valid = true;
  // Warm up past the initial blend into a steady walk.
  for (int i = 0; i < 200; ++i)
    engine.update(mode == 2 ? WalkCommand{} : WalkCommand{0.5, 0, 0}, measured, 0.02);
  for (auto _ : state) {
    WalkCommand c{0.5, 0.0, 0.0};
    if (mode == 1) c = {0.6 * u(rng), 0.3 * u(rng), u(rng)};
    if (mode == 2) c = {};
    const WalkEngine::Output out = engine.update(c, measured, 0.02);
    measured.joint_angle_rad = out.target_rad;
    benchmark::DoNotOptimize(out.velocity_radps.data());
  }
}
BENCHMARK(BM_WalkEngineUpdate)->Arg(0)->Arg(1)->Arg(2)->ArgNames({"mode"});

void BM_PreviewGains(benchmark::State& state) {
  rc3d::walk::PreviewParams p;
  for (auto _ : state) {
    const rc3d::walk::PreviewGains g = rc3d::walk::compute_preview_gains(p);
    benchmark::DoNotOptimize(g.G_p.data());
  }
}
BENCHMARK(BM_PreviewGains)->Unit(benchmark::kMicrosecond);

void BM_LegIk(benchmark::State& state) {
  const auto model = rc3d::nao::make_robot_model(rc3d::nao::RobotType::kType0);
  const auto g = rc3d::nao::make_leg_geometry(model);
  rc3d::nao::LegAngles q{0.1 * -1, 0.05, 0.5, -1.0, 0.45, -0.05};
  const Eigen::Isometry3d target = rc3d::nao::leg_fk(g, rc3d::nao::Side::kRight, q);
  for (auto _ : state) {
    const auto r = rc3d::nao::leg_ik(g, rc3d::nao::Side::kRight, target);
    benchmark::DoNotOptimize(r.angles.data());
  }
}
BENCHMARK(BM_LegIk);

void BM_CentreOfMass(benchmark::State& state) {
  const auto model = rc3d::nao::make_robot_model(rc3d::nao::RobotType::kType0);
  rc3d::nao::JointAngles q{};
  q[rc3d::nao::index(rc3d::nao::JointId::kLKneePitch)] = -1.0;
  for (auto _ : state) {
    const Eigen::Vector3d c = rc3d::nao::com_torso(model, q);
    benchmark::DoNotOptimize(c.data());
  }
}
BENCHMARK(BM_CentreOfMass);

}  // namespace

BENCHMARK_MAIN();
