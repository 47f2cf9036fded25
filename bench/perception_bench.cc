// Cost of perception from one head-camera frame, against the bare render +
// read-back of that frame (same renderer, perception preset, same size),
// measured in the same loop: one baseline frame alternating with one
// measured frame, so both see the same machine load.
//
//   LP_NUM_THREADS=1 build-perception/bench/perception_bench
//
// Counters: ms = milliseconds per measured call (a frame through the Kinect
// noise model); ideal_ms = the same frame with the ideal sensor; baseline_ms
// = the bare render + read-back; x_render = ms / baseline_ms (how many
// renders one perception frame costs); x_ideal = ms / ideal_ms (what the
// noise model costs, its own time and the noisier processing). Scene: the PR2 in front of a table with six
// objects (blocks, a cup, a bottle, an open box) and two ArUco markers.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/perception/perception.h"
#include "roboflow/perception/sensor_noise.h"
#include "roboflow/render/gl_context.h"
#include "roboflow/render/offscreen_renderer.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"
#include "scene.h"

namespace {

namespace perception = roboflow::perception;
namespace render = roboflow::render;
using perception::testing::ObjectKind;

perception::testing::Scene BenchScene() {
  perception::testing::Scene scene;
  scene.objects = {
      {ObjectKind::kBlock, "red", {0.05, 0.05, 0.05}, {0.85, 0.20}, 0.3, 0.0, "0.8 0.1 0.1 1"},
      {ObjectKind::kBlock, "green", {0.05, 0.08, 0.05}, {0.95, 0.05}, 1.0, 0.0, "0.1 0.7 0.15 1"},
      {ObjectKind::kBlock, "yellow", {0.07, 0.14, 0.06}, {1.15, 0.30}, -0.4, 0.0, "0.9 0.8 0.1 1"},
      {ObjectKind::kCup, "cup", {0.08, 0.08, 0.10}, {0.90, -0.15}, 0.0, 0.0, "0.92 0.92 0.92 1"},
      {ObjectKind::kBottle, "bottle", {0.066, 0.066, 0.22}, {1.20, -0.05}, 0.0, 0.0, "0.1 0.6 0.2 1"},
      {ObjectKind::kOpenBox, "bin", {0.22, 0.30, 0.12}, {1.15, -0.35}, 0.2, 0.0, "0.1 0.2 0.85 1"},
  };
  for (int id : {4, 7}) {
    perception::testing::SceneMarker marker;
    marker.id = id;
    marker.side = 0.06;
    marker.X_WM.translation() = Eigen::Vector3d(0.80, id == 4 ? -0.35 : 0.0, 0.751);
    scene.markers.push_back(marker);
  }
  return scene;
}

struct Bench {
  perception::testing::Loaded loaded = perception::testing::Load(BenchScene());
  Eigen::Isometry3d X_WB = perception::testing::BasePose(*loaded.model, *loaded.data);
  render::OffscreenRenderer renderer{*loaded.model, render::RenderPreset::kPerception};
  perception::PerceptionParams params;

  Bench() {
    perception::testing::AimHead(*loaded.model, *loaded.data, {1.0, 0.0, 0.75});
    params.markers.default_side = 0.06;
  }
};

const render::NamedCamera kHead{"head_camera"};

// One perception frame through each sensor model, and the bare render +
// read-back, one after the other in every iteration: the timed frame is
// the Kinect's (render, noise, processing); `ideal_ms` the same frame
// without the noise model.
void PerceptionFrame(benchmark::State& state, render::ImageSize size) {
  Bench bench;
  // Warm-up: buffer growth, first-use allocations.
  benchmark::DoNotOptimize(bench.renderer.Render(*bench.loaded.data, kHead, size));
  perception::Perceiver ideal(bench.params), kinect(bench.params);
  perception::KinectNoise noise(1);
  auto noisy_frame = [&] {
    render::RgbdFrame frame = bench.renderer.Render(*bench.loaded.data, kHead, size);
    noise.Apply(frame);
    return kinect.Perceive(frame, bench.X_WB);
  };
  const perception::Perception check = noisy_frame();
  if (check.status != perception::PerceptionStatus::kOk) {
    state.SkipWithError(("perception failed: " + check.message).c_str());
    return;
  }
  benchmark::DoNotOptimize(ideal.PerceiveFrom(bench.renderer, *bench.loaded.data, kHead, size, bench.X_WB));
  double baseline_seconds = 0.0, ideal_seconds = 0.0, frame_seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(bench.renderer.Render(*bench.loaded.data, kHead, size));
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(ideal.PerceiveFrom(bench.renderer, *bench.loaded.data, kHead, size, bench.X_WB));
    const auto t2 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(noisy_frame());
    const auto t3 = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(t3 - t2).count();
    state.SetIterationTime(seconds);
    frame_seconds += seconds;
    ideal_seconds += std::chrono::duration<double>(t2 - t1).count();
    baseline_seconds += std::chrono::duration<double>(t1 - t0).count();
  }
  const auto frames = static_cast<double>(state.iterations());
  state.counters["ms"] = 1000 * frame_seconds / frames;
  state.counters["ideal_ms"] = 1000 * ideal_seconds / frames;
  state.counters["baseline_ms"] = 1000 * baseline_seconds / frames;
  state.counters["x_render"] = frame_seconds / baseline_seconds;
  state.counters["x_ideal"] = frame_seconds / ideal_seconds;
  state.counters["objects"] = static_cast<double>(check.objects.size());
  state.counters["markers"] = static_cast<double>(check.markers.size());
}

// The processing stages alone, on one rendered frame.
enum class Stage { kAll, kNoise, kCloud, kSurface, kObjects, kMarkers };

void Processing(benchmark::State& state, Stage stage, render::ImageSize size) {
  Bench bench;
  const render::RgbdFrame frame = bench.renderer.Render(*bench.loaded.data, kHead, size);
  const perception::OrganizedCloud cloud =
      perception::MakeCloud(frame.depth, frame.camera, bench.X_WB, bench.params.max_range);
  const perception::SurfaceSearch search = perception::FindSupportSurface(cloud, bench.params.surface);
  if (search.chosen < 0) {
    state.SkipWithError("no support surface");
    return;
  }
  const perception::SupportSurface& surface = search.planes[static_cast<std::size_t>(search.chosen)];
  perception::Perceiver perceiver(bench.params);
  perception::OrganizedCloud reused;
  perception::SegmentationWorkspace workspace;
  perception::KinectNoise noise(1);
  render::RgbdFrame noisy = frame;
  for (auto _ : state) {
    switch (stage) {
      case Stage::kNoise:
        // Copying the ideal frame back in is part of the measured time
        // (~0.3 ms at 640x480); Apply overwrites both images.
        noisy.depth.metres = frame.depth.metres;
        noisy.rgb.pixels = frame.rgb.pixels;
        noise.Apply(noisy);
        benchmark::DoNotOptimize(noisy.depth.metres.data());
        break;
      case Stage::kAll:
        benchmark::DoNotOptimize(perceiver.Perceive(frame, bench.X_WB));
        break;
      case Stage::kCloud:
        benchmark::DoNotOptimize(
            perception::MakeCloud(frame.depth, frame.camera, bench.X_WB, bench.params.max_range));
        break;
      case Stage::kSurface:
        benchmark::DoNotOptimize(perception::FindSupportSurface(cloud, bench.params.surface));
        break;
      case Stage::kObjects:
        benchmark::DoNotOptimize(
            perception::SegmentObjects(cloud, frame.rgb, surface, bench.params.objects, &workspace));
        break;
      case Stage::kMarkers:
        benchmark::DoNotOptimize(perception::DetectMarkers(frame.rgb, &frame.depth, frame.camera, bench.X_WB,
                                                           bench.params.markers));
        break;
    }
  }
}

// What the further supports (docs/perception.md, several supports) cost:
// the same Kinect frame perceived with only the support surface segmented
// (`before`) and with every support (`after`), alternating in one loop.
// Scenes: the bench's table (no further support) and a cabinet with its top
// drawer open 0.2 m, a block on the drawer's floor and one on the top (one
// further support), composed from a scenario as a run composes it.
void FurtherSupports(benchmark::State& state, bool drawer) {
  render::RgbdFrame frame;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  if (drawer) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / "roboflow_bench_drawer.scenario.yaml";
    std::ofstream(path) << R"(roboflow_scenario: 1
name: bench_drawer
robot: {base: [0.0, 0.0, 0.0], torso: 0.1, arms: tucked, head: [0.0, 0.6]}
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [1.05, 0.0], yaw: 3.14159265, size: [0.5, 0.45, 0.75],
       drawers: {drawer_1: 0.2, drawer_2: 0}}
  objects:
    - {type: block, name: in_drawer, surface: cabinet.drawer_1, at: [0.04, 0.0], size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: on_top, surface: cabinet, at: [-0.12, 0.12], size: [0.05, 0.05, 0.05], color: blue}
)";
    const auto loaded = roboflow::scenario::LoadScenario(path);
    std::filesystem::remove(path);
    if (!loaded.scenario) {
      state.SkipWithError("cannot load the drawer scenario");
      return;
    }
    auto composed = roboflow::world::ComposeWorld(*loaded.scenario);
    if (!composed.world) {
      state.SkipWithError("cannot compose the drawer scenario");
      return;
    }
    roboflow::core::DataPtr data = roboflow::core::MakeData(composed.world->model.get());
    roboflow::world::ResetToInitialState(*composed.world, data.get());
    X_WB = perception::testing::BasePose(*composed.world->model, *data);
    perception::testing::AimHead(*composed.world->model, *data, {0.845, 0.0, 0.55});
    render::OffscreenRenderer renderer(*composed.world->model);
    frame = renderer.Render(*data, kHead, {640, 480});
  } else {
    Bench bench;
    frame = bench.renderer.Render(*bench.loaded.data, kHead, {640, 480});
    X_WB = bench.X_WB;
  }
  perception::KinectNoise(1).Apply(frame);
  perception::PerceptionParams only_surface, every_support;
  only_surface.further_supports = false;
  perception::Perceiver before(only_surface), after(every_support);
  const perception::Perception check = after.Perceive(frame, X_WB);
  if (check.status != perception::PerceptionStatus::kOk) {
    state.SkipWithError(("perception failed: " + check.message).c_str());
    return;
  }
  benchmark::DoNotOptimize(before.Perceive(frame, X_WB));
  double before_seconds = 0.0, after_seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(before.Perceive(frame, X_WB));
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(after.Perceive(frame, X_WB));
    const auto t2 = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(t2 - t1).count();
    state.SetIterationTime(seconds);
    after_seconds += seconds;
    before_seconds += std::chrono::duration<double>(t1 - t0).count();
  }
  const auto frames = static_cast<double>(state.iterations());
  state.counters["before_ms"] = 1000 * before_seconds / frames;
  state.counters["after_ms"] = 1000 * after_seconds / frames;
  state.counters["x_before"] = after_seconds / before_seconds;
  state.counters["supports"] = static_cast<double>(check.supports.size());
  state.counters["objects"] = static_cast<double>(check.objects.size());
}

}  // namespace

int main(int argc, char** argv) {
  // One llvmpipe thread per process, as the test suite and batch workers run.
  setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
  roboflow::core::InstallMujocoHandlers();
  benchmark::Initialize(&argc, argv);
  const render::GlContext& gl = render::GlContext::Acquire();
  benchmark::AddCustomContext("gl_renderer", gl.renderer());
  benchmark::AddCustomContext("LP_NUM_THREADS", std::getenv("LP_NUM_THREADS"));
  benchmark::AddCustomContext("mujoco", mj_versionString());
  for (render::ImageSize size : {render::ImageSize{640, 480}, render::ImageSize{320, 240}}) {
    const std::string suffix = fmt::format("/{}x{}", size.width, size.height);
    benchmark::RegisterBenchmark(("PerceptionFrame" + suffix).c_str(),
                                 [size](benchmark::State& state) { PerceptionFrame(state, size); })
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
    for (auto [label, stage] :
         {std::pair{"ProcessAll", Stage::kAll}, std::pair{"SensorNoise", Stage::kNoise},
          std::pair{"ProcessCloud", Stage::kCloud}, std::pair{"ProcessSurface", Stage::kSurface},
          std::pair{"ProcessObjects", Stage::kObjects}, std::pair{"ProcessMarkers", Stage::kMarkers}}) {
      benchmark::RegisterBenchmark((label + suffix).c_str(), [stage, size](benchmark::State& state) {
        Processing(state, stage, size);
      })->Unit(benchmark::kMillisecond);
    }
  }
  for (bool drawer : {false, true}) {
    benchmark::RegisterBenchmark(drawer ? "FurtherSupports/drawer" : "FurtherSupports/table",
                                 [drawer](benchmark::State& state) { FurtherSupports(state, drawer); })
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
