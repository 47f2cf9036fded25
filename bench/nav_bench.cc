// Navigation costs, each against a baseline measured in the same run:
//
//   build-nav/bench/nav_bench
//
// - BM_Plan10x10: the global planner on a 10 m x 10 m map at 5 cm cells with
//   seeded random boxes (seed = the benchmark argument), corner to corner.
//   Counters: expansions, path length, found (1 when a path exists).
// - BM_CSpaceBuild / BM_CSpaceRebuild: the configuration space's kernels (once
//   per navigator) and layers (once per plan or replan) on that map.
// - BM_LaserScanVsStep: one 640-beam scan of the two-table room against bare
//   mj_step on the same model, interleaved in batches so a loaded machine
//   slows both alike. x_step = scan time / step time; at_20Hz = the scan's
//   share of simulation time when scanning at 20 Hz with a 2 ms step
//   (x_step / 25).
// - BM_FollowerUpdateVsStep: PathFollower::Update against bare mj_step
//   (interleaved); x_step as above.
// - BM_NavigateVsStep: a whole navigation in the two-table room (start to
//   table_2, through the corridor: scans at 20 Hz, planning, following),
//   Navigator::Update time against mj_step time over the same steps.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <random>

#include "roboflow/core/mujoco.h"
#include "roboflow/core/paths.h"
#include "roboflow/core/version.h"
#include "roboflow/nav/navigator.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

namespace {

namespace nav = roboflow::nav;
namespace rc = roboflow::core;
namespace rw = roboflow::world;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

rw::ComposedWorld TwoTableRoom() {
  const std::filesystem::path file =
      std::filesystem::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "examples" / "two_table_room.scenario.yaml";
  auto loaded = roboflow::scenario::LoadScenario(file);
  if (!loaded.scenario) throw std::runtime_error(loaded.diagnostics.FormatAll());
  rw::ComposeResult result = rw::ComposeWorld(*loaded.scenario);
  if (!result.world) throw std::runtime_error(result.diagnostics.FormatAll());
  return std::move(*result.world);
}

// 10 m x 10 m, 5 cm cells, `count` boxes of 0.2-0.8 m drawn from a seeded
// generator, none within 1.2 m of the two corners the planner joins.
nav::StaticMap RandomMap(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> where(0.0, 10.0);
  std::uniform_real_distribution<double> extent(0.2, 0.8);
  std::vector<nav::StaticObstacle> obstacles;
  while (static_cast<int>(obstacles.size()) < count) {
    const double x = where(rng), y = where(rng), w = extent(rng), h = extent(rng);
    const Eigen::Vector2d centre(x + 0.5 * w, y + 0.5 * h);
    if ((centre - Eigen::Vector2d(0.6, 0.6)).norm() < 1.2 ||
        (centre - Eigen::Vector2d(9.4, 9.4)).norm() < 1.2) {
      continue;
    }
    nav::StaticObstacle obstacle;
    obstacle.shape = nav::AxisAlignedBox(x, y, x + w, y + h);
    obstacle.name = "box";
    obstacles.push_back(obstacle);
  }
  nav::GridSpec spec;
  spec.resolution = 0.05;
  spec.width = 200;
  spec.height = 200;
  return nav::MakeStaticMap(spec, std::move(obstacles));
}

void BM_Plan10x10(benchmark::State& state) {
  const nav::StaticMap map = RandomMap(static_cast<std::uint64_t>(state.range(0)), 30);
  nav::ConfigurationSpace cspace(map.grid.spec(), nav::Footprint{});
  cspace.Rebuild(map.grid);
  const nav::CollisionChecker checker(map, nav::Footprint{});
  nav::Planner planner;
  nav::PlanResult result;
  for (auto _ : state) {
    result = planner.Plan(cspace, checker, {0.6, 0.6, 0.0}, {9.4, 9.4, M_PI / 2});
    benchmark::DoNotOptimize(result);
  }
  state.counters["found"] = result.status == nav::PlanStatus::kFound;
  state.counters["expansions"] = static_cast<double>(result.expansions);
  state.counters["length_m"] = result.path.Length();
  state.counters["waypoints"] = static_cast<double>(result.path.waypoints.size());
}
BENCHMARK(BM_Plan10x10)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Arg(5)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_CSpaceBuild(benchmark::State& state) {
  const nav::StaticMap map = RandomMap(1, 30);
  for (auto _ : state) {
    nav::ConfigurationSpace cspace(map.grid.spec(), nav::Footprint{});
    benchmark::DoNotOptimize(cspace);
  }
}
BENCHMARK(BM_CSpaceBuild)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_CSpaceRebuild(benchmark::State& state) {
  const nav::StaticMap map = RandomMap(1, 30);
  nav::ConfigurationSpace cspace(map.grid.spec(), nav::Footprint{});
  for (auto _ : state) cspace.Rebuild(map.grid);
}
BENCHMARK(BM_CSpaceRebuild)->Unit(benchmark::kMillisecond)->MinTime(2.0);

struct Room {
  rw::ComposedWorld world = TwoTableRoom();
  rc::DataPtr data = rc::MakeData(world.model.get());
  rc::DataPtr baseline = rc::MakeData(world.model.get());
  nav::BaseLayout base;
  Room() {
    rw::ResetToInitialState(world, data.get());
    rw::ResetToInitialState(world, baseline.get());
    base = nav::ResolveBase(world.model.get(), data.get());
  }
};

void BM_LaserScanVsStep(benchmark::State& state) {
  Room room;
  const mjModel* model = room.world.model.get();
  nav::Laser laser(model, room.base.robot_body);
  constexpr int kBatch = 50;
  double scans = 0, steps = 0;
  long count = 0;
  for (auto _ : state) {
    const auto a = Clock::now();
    for (int i = 0; i < kBatch; ++i) benchmark::DoNotOptimize(laser.Cast(model, room.data.get()));
    const auto b = Clock::now();
    for (int i = 0; i < kBatch; ++i) mj_step(model, room.baseline.get());
    const auto c = Clock::now();
    scans += Seconds(a, b);
    steps += Seconds(b, c);
    count += kBatch;
  }
  state.counters["scan_us"] = 1e6 * scans / count;
  state.counters["step_us"] = 1e6 * steps / count;
  state.counters["x_step"] = scans / steps;
  state.counters["at_20Hz"] = scans / steps / 25.0;
  state.counters["beams"] = laser.options().samples;
}
BENCHMARK(BM_LaserScanVsStep)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_FollowerUpdateVsStep(benchmark::State& state) {
  Room room;
  const mjModel* model = room.world.model.get();
  nav::PathFollower follower(room.base);
  follower.Follow(nav::Path{{{0.0, 0.0, 0.0}, {1.0, 0.5, 0.3}, {1.4, 0.0, 0.0}}}, room.data.get());
  mj_step1(model, room.data.get());
  constexpr int kBatch = 500;
  double updates = 0, steps = 0;
  long count = 0;
  for (auto _ : state) {
    const auto a = Clock::now();
    for (int i = 0; i < kBatch; ++i) {
      room.data->time += 1e-4;  // walks along the trajectory
      follower.Update(model, room.data.get());
    }
    const auto b = Clock::now();
    for (int i = 0; i < kBatch; ++i) mj_step(model, room.baseline.get());
    const auto c = Clock::now();
    updates += Seconds(a, b);
    steps += Seconds(b, c);
    count += kBatch;
  }
  state.counters["update_us"] = 1e6 * updates / count;
  state.counters["step_us"] = 1e6 * steps / count;
  state.counters["x_step"] = updates / steps;
}
BENCHMARK(BM_FollowerUpdateVsStep)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_NavigateVsStep(benchmark::State& state) {
  Room room;
  const mjModel* model = room.world.model.get();
  const nav::StaticMap map = nav::BuildStaticMap(model, room.data.get(), room.base.robot_body);
  const rw::LocationEntry* target = room.world.index.FindLocation("table_2");
  double navigating = 0, stepping = 0, simulated = 0;
  long steps = 0;
  int successes = 0, runs = 0;
  for (auto _ : state) {
    rw::ResetToInitialState(room.world, room.data.get());
    nav::Navigator navigator(model, map, room.base, {target->pose.x, target->pose.y, target->pose.yaw});
    while (!navigator.done() && room.data->time < 60.0) {
      const auto a = Clock::now();
      mj_step1(model, room.data.get());
      const auto b = Clock::now();
      navigator.Update(model, room.data.get());
      const auto c = Clock::now();
      mj_step2(model, room.data.get());
      const auto d = Clock::now();
      navigating += Seconds(b, c);
      stepping += Seconds(a, b) + Seconds(c, d);
      ++steps;
    }
    simulated += room.data->time;
    successes += navigator.report().outcome == nav::NavOutcome::kSuccess;
    ++runs;
  }
  state.counters["success_rate"] = static_cast<double>(successes) / runs;
  state.counters["sim_s_per_run"] = simulated / runs;
  state.counters["update_us"] = 1e6 * navigating / steps;
  state.counters["step_us"] = 1e6 * stepping / steps;
  state.counters["x_step"] = navigating / stepping;
}
BENCHMARK(BM_NavigateVsStep)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::AddCustomContext("roboflow", roboflow::core::RoboflowVersion());
  benchmark::AddCustomContext("mujoco", roboflow::core::MujocoVersion());
  benchmark::AddCustomContext("map", "10 m x 10 m, 5 cm cells, 30 boxes 0.2-0.8 m, seed = argument");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
