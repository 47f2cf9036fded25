// Cost of one cell of `roboflow reach` (reach::ReachChecker::Check: the
// manipulate step's IK check for one grasp pose, plus the collision check of
// its solution) on scenarios/blocks_in_box/one_block.scenario.yaml, against a
// bare mj_kinematics of the same model timed in the same loop:
//
//   build/bench/reach_bench
//
// BM_ReachCell/<kind>: kind 0 = a point the right arm reaches (top grasp,
//   0.55 m ahead, 3 cm above the table: IK converges from the initial seed,
//   then one collision check); kind 1 = a point out of reach (1.5 m ahead: IK
//   runs all its attempts and fails). The cell and the baseline alternate in
//   chunks so both see the same machine load. Counters: cell_us,
//   kinematics_us and x_kinematics = cell_us / kinematics_us.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "roboflow/core/mujoco.h"
#include "roboflow/reach/reach.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/changes.h"
#include "roboflow/world/compose.h"

namespace {

using namespace roboflow;
using Clock = std::chrono::steady_clock;

world::ComposedWorld OneBlock() {
  const std::filesystem::path file =
      std::filesystem::path(ROBOFLOW_SOURCE_DIR) / "scenarios/blocks_in_box/one_block.scenario.yaml";
  scenario::ScenarioLoadResult loaded = scenario::LoadScenario(file);
  if (!loaded.scenario) throw std::runtime_error(loaded.diagnostics.FormatAll());
  world::ComposeResult composed = world::ComposeWorld(*loaded.scenario);
  if (!composed.world) throw std::runtime_error(composed.diagnostics.FormatAll());
  return std::move(*composed.world);
}

void BM_ReachCell(benchmark::State& state) {
  const world::ComposedWorld world = OneBlock();
  const double top = world.index.FindSurface("table_1")->geometry.top_z;
  const Eigen::Vector3d p_WTool =
      state.range(0) == 0 ? Eigen::Vector3d(0.55, -0.2, top + 0.03) : Eigen::Vector3d(1.5, -0.2, top + 0.03);
  reach::ReachChecker checker(world, control::Arm::kRight, {});
  core::DataPtr data = core::MakeData(world.model.get());
  world::ResetToInitialState(world, data.get());
  constexpr int kChunk = 5;
  constexpr int kKinematicsPerChunk = 200;
  double cell_s = 0.0, kinematics_s = 0.0;
  long cells = 0, kinematics = 0;
  bool expected = true;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (int i = 0; i < kChunk; ++i) {
      const reach::PointReach reach = checker.Check(p_WTool, reach::Grasp::kTop);
      expected = expected && (reach.reachable() == (state.range(0) == 0));
      benchmark::DoNotOptimize(reach.ik.position_error);
    }
    const auto t1 = Clock::now();
    for (int i = 0; i < kKinematicsPerChunk; ++i) {
      data->qpos[0] += 1e-9;  // a change, so nothing can be skipped
      mj_kinematics(world.model.get(), data.get());
      benchmark::DoNotOptimize(data->xpos[3]);
    }
    const auto t2 = Clock::now();
    cell_s += std::chrono::duration<double>(t1 - t0).count();
    kinematics_s += std::chrono::duration<double>(t2 - t1).count();
    cells += kChunk;
    kinematics += kKinematicsPerChunk;
  }
  if (!expected) state.SkipWithError("the point's verdict is not the expected one");
  const double cell_us = 1e6 * cell_s / cells, kinematics_us = 1e6 * kinematics_s / kinematics;
  state.counters["cell_us"] = cell_us;
  state.counters["kinematics_us"] = kinematics_us;
  state.counters["x_kinematics"] = cell_us / kinematics_us;
}
BENCHMARK(BM_ReachCell)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
