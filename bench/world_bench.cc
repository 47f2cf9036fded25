// Composition time of a scenario's world, and simulation speed of composed
// worlds with bare mj_step, against the robot alone on a floor
// (models/pr2/pr2_scene.xml, the baseline) measured in the same run.
//
//   build-world/bench/world_bench
//
// Counters: steps_per_s = mj_step calls per wall-clock second;
// x_robot_alone = steps_per_s / the baseline's (interleaved: one batch of the
// measured model, one of the baseline, alternating, so a loaded machine slows
// both alike); realtime = simulated seconds per wall second.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/core/paths.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

namespace {

namespace rw = roboflow::world;
namespace rc = roboflow::core;

roboflow::scenario::Scenario LoadExample(const std::string& name) {
  const std::filesystem::path file =
      std::filesystem::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "examples" / (name + ".scenario.yaml");
  auto loaded = roboflow::scenario::LoadScenario(file);
  if (!loaded.scenario) throw std::runtime_error(loaded.diagnostics.FormatAll());
  return *loaded.scenario;
}

rw::ComposedWorld Compose(const roboflow::scenario::Scenario& scenario, bool robot = true) {
  rw::ComposeOptions options;
  options.include_robot = robot;
  rw::ComposeResult result = rw::ComposeWorld(scenario, options);
  if (!result.world) throw std::runtime_error(result.diagnostics.FormatAll());
  return std::move(*result.world);
}

// A tabletop with 20 objects (blocks, cups, bottles, boxes) and the PR2.
roboflow::scenario::Scenario Busy() {
  std::string yaml = R"(roboflow_scenario: 1
name: busy
robot: {base: [0.0, 0.0, 0.0], torso: 0.3, arms: tucked}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.95, 0.0], size: [0.8, 1.6, 0.74]}
  objects:
)";
  const char* shapes[] = {"type: block, size: [0.05, 0.05, 0.05]", "type: cup, radius: 0.04, height: 0.1",
                          "type: bottle, radius: 0.033, height: 0.22", "type: box, size: [0.14, 0.16, 0.08]"};
  for (int i = 0; i < 20; ++i) {
    const int row = i / 5, column = i % 5;
    yaml += fmt::format("    - {{{}, name: o{}, surface: table_1, at: [{}, {}]}}\n",
                        shapes[(row + column) % 4], i, -0.3 + 0.2 * row, -0.6 + 0.3 * column);
  }
  auto loaded = roboflow::scenario::ParseScenario(yaml, "busy.scenario.yaml");
  if (!loaded.scenario) throw std::runtime_error(loaded.diagnostics.FormatAll());
  return *loaded.scenario;
}

void BM_ComposeTabletop(benchmark::State& state) {
  const auto scenario = LoadExample("tabletop");
  for (auto _ : state) benchmark::DoNotOptimize(Compose(scenario));
  state.counters["ms"] =
      benchmark::Counter(1e3, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ComposeTabletop)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// Steps `model` in batches alternating with the baseline, so the ratio holds
// when the machine is busy.
void StepAgainstBaseline(benchmark::State& state, const rw::ComposedWorld& world) {
  const rc::ModelPtr baseline = rc::LoadModelFromFile(rc::ModelPath("pr2/pr2_scene.xml").string());
  rc::DataPtr baseline_data = rc::MakeData(baseline.get());
  mj_resetDataKeyframe(baseline.get(), baseline_data.get(), mj_name2id(baseline.get(), mjOBJ_KEY, "tucked"));
  rc::DataPtr data = rc::MakeData(world.model.get());
  rw::ResetToInitialState(world, data.get());
  constexpr int kBatch = 500;
  double measured = 0, base = 0;
  long steps = 0;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kBatch; ++i) mj_step(world.model.get(), data.get());
    auto middle = std::chrono::steady_clock::now();
    for (int i = 0; i < kBatch; ++i) mj_step(baseline.get(), baseline_data.get());
    auto end = std::chrono::steady_clock::now();
    measured += std::chrono::duration<double>(middle - start).count();
    base += std::chrono::duration<double>(end - middle).count();
    steps += kBatch;
  }
  state.counters["steps_per_s"] = steps / measured;
  state.counters["robot_alone_steps_per_s"] = steps / base;
  state.counters["x_robot_alone"] = base / measured;
  state.counters["realtime"] = steps * world.model->opt.timestep / measured;
  state.counters["ncon"] = data->ncon;
  if (rc::DescribeDataWarnings(data.get())) state.SkipWithError("MuJoCo warning while stepping");
}

void BM_StepTabletop(benchmark::State& state) {
  const auto world = Compose(LoadExample("tabletop"));
  StepAgainstBaseline(state, world);
}
BENCHMARK(BM_StepTabletop)->Unit(benchmark::kMillisecond)->MinTime(5.0);

void BM_StepTabletopWithoutRobot(benchmark::State& state) {
  const auto world = Compose(LoadExample("tabletop"), false);
  StepAgainstBaseline(state, world);
}
BENCHMARK(BM_StepTabletopWithoutRobot)->Unit(benchmark::kMillisecond)->MinTime(5.0);

void BM_StepTwoTableRoom(benchmark::State& state) {
  const auto world = Compose(LoadExample("two_table_room"));
  StepAgainstBaseline(state, world);
}
BENCHMARK(BM_StepTwoTableRoom)->Unit(benchmark::kMillisecond)->MinTime(5.0);

void BM_StepTwentyObjects(benchmark::State& state) {
  const auto world = Compose(Busy());
  StepAgainstBaseline(state, world);
}
BENCHMARK(BM_StepTwentyObjects)->Unit(benchmark::kMillisecond)->MinTime(5.0);

}  // namespace

BENCHMARK_MAIN();
