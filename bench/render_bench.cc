// Frames per second of the render module (render + readPixels, RGB and metric
// depth) with the perception and report presets, against a bare
// mjv_updateScene + mjr_render + mjr_readPixels with MuJoCo's default visual
// settings, measured in the same run on a tabletop scene (floor, table, ten
// blocks, two lights, a head-height camera).
//
//   LP_NUM_THREADS=1 build-render/bench/render_bench
//
// Counters: fps = frames per wall-clock second; x_baseline = fps over the
// bare MuJoCo baseline's fps at the same resolution (benchmarks run in
// registration order, so the baseline is measured first).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/render/gl_context.h"
#include "roboflow/render/offscreen_renderer.h"

namespace {

using roboflow::render::ImageSize;
using roboflow::render::NamedCamera;
using roboflow::render::OffscreenRenderer;
using roboflow::render::RenderPreset;

// Defaults a scene author would leave in: a textured, slightly reflective
// floor, a skybox, shadow-casting lights (MuJoCo's default light casts).
std::string TabletopXml() {
  std::string blocks;
  const char* colours[] = {"0.9 0.1 0.1 1", "0.1 0.8 0.1 1", "0.1 0.2 0.9 1", "0.9 0.8 0.1 1",
                           "0.8 0.2 0.8 1"};
  for (int i = 0; i < 10; ++i) {
    const double x = 0.75 + 0.12 * (i % 4);
    const double y = -0.35 + 0.2 * (i / 4) + 0.03 * (i % 3);
    blocks += fmt::format(
        R"(<body name="block{0}" pos="{1} {2} 0.745"><freejoint/><geom type="box" size="0.025 0.03 0.025" rgba="{3}"/></body>)",
        i, x, y, colours[i % 5]);
    blocks += "\n";
  }
  return fmt::format(R"(
<mujoco model="tabletop_bench">
  <visual><global offwidth="640" offheight="480"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".2 .3 .4" rgb2=".1 .2 .3" width="512" height="512"/>
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0.2"/>
    <texture type="skybox" builtin="gradient" rgb1="0.4 0.6 0.8" rgb2="0 0 0" width="256" height="256"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <light pos="2 -2 3" dir="-0.5 0.5 -1"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="floor"/>
    <geom name="table" type="box" pos="1 0 0.36" size="0.4 0.6 0.36" rgba="0.6 0.45 0.3 1"/>
    {}
    <camera name="head" pos="0.1 0 1.3" xyaxes="0 -1 0 0.6 0 0.8" fovy="50"/>
  </worldbody>
</mujoco>)",
                     blocks);
}

struct Scene {
  roboflow::core::ModelPtr model;
  roboflow::core::DataPtr data;
};

Scene MakeScene() {
  Scene scene;
  scene.model = roboflow::core::LoadModelFromXml(TabletopXml());
  scene.data = roboflow::core::MakeData(scene.model.get());
  mj_forward(scene.model.get(), scene.data.get());
  return scene;
}

// Baseline fps per resolution, filled by the baseline benchmarks.
using BaselineFps = std::map<std::pair<int, int>, double>;

template <typename Frame>
void MeasureFrames(benchmark::State& state, ImageSize size, BaselineFps& baseline, bool is_baseline,
                   Frame&& frame) {
  frame();  // warm-up: first-use costs (shader compilation, buffer growth)
  const auto start = std::chrono::steady_clock::now();
  std::int64_t frames = 0;
  for (auto _ : state) {
    frame();
    ++frames;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double fps = frames / seconds;
  state.counters["fps"] = fps;
  const auto key = std::make_pair(size.width, size.height);
  if (is_baseline) baseline[key] = fps;
  if (baseline.contains(key)) state.counters["x_baseline"] = fps / baseline[key];
}

// Bare MuJoCo: its own mjrContext from the unmodified model (4x multisampling,
// 4096^2 shadow map) and default mjvOption and scene flags.
void BareMujoco(benchmark::State& state, ImageSize size, BaselineFps& baseline) {
  roboflow::render::GlContext::Acquire();
  Scene scene = MakeScene();
  mjvScene mj_scene;
  mjvOption option;
  mjvCamera camera;
  mjvPerturb perturb;
  mjrContext context;
  mjv_defaultScene(&mj_scene);
  mjv_defaultOption(&option);
  mjv_defaultCamera(&camera);
  mjv_defaultPerturb(&perturb);
  mjr_defaultContext(&context);
  mjv_makeScene(scene.model.get(), &mj_scene, 2000);
  mjr_makeContext(scene.model.get(), &context, mjFONTSCALE_100);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = mj_name2id(scene.model.get(), mjOBJ_CAMERA, "head");
  std::vector<unsigned char> rgb(static_cast<std::size_t>(size.width) * size.height * 3);
  std::vector<float> depth(static_cast<std::size_t>(size.width) * size.height);
  const mjrRect viewport{0, 0, size.width, size.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &context);
  MeasureFrames(state, size, baseline, /*is_baseline=*/true, [&] {
    mjv_updateScene(scene.model.get(), scene.data.get(), &option, &perturb, &camera, mjCAT_ALL, &mj_scene);
    mjr_render(viewport, &mj_scene, &context);
    mjr_readPixels(rgb.data(), depth.data(), viewport, &context);
    benchmark::DoNotOptimize(rgb.data());
    benchmark::DoNotOptimize(depth.data());
  });
  mjr_freeContext(&context);
  mjv_freeScene(&mj_scene);
}

void RenderRgbd(benchmark::State& state, RenderPreset preset, ImageSize size, BaselineFps& baseline) {
  Scene scene = MakeScene();
  OffscreenRenderer renderer(*scene.model, preset);
  MeasureFrames(state, size, baseline, /*is_baseline=*/false,
                [&] { benchmark::DoNotOptimize(renderer.Render(*scene.data, NamedCamera{"head"}, size)); });
}

void RenderRgbOnly(benchmark::State& state, RenderPreset preset, ImageSize size, BaselineFps& baseline) {
  Scene scene = MakeScene();
  OffscreenRenderer renderer(*scene.model, preset);
  MeasureFrames(state, size, baseline, /*is_baseline=*/false, [&] {
    benchmark::DoNotOptimize(renderer.RenderRgb(*scene.data, NamedCamera{"head"}, size));
  });
}

void RenderSegmentation(benchmark::State& state, ImageSize size, BaselineFps& baseline) {
  Scene scene = MakeScene();
  OffscreenRenderer renderer(*scene.model, RenderPreset::kPerception);
  MeasureFrames(state, size, baseline, /*is_baseline=*/false, [&] {
    benchmark::DoNotOptimize(renderer.RenderSegmentation(*scene.data, NamedCamera{"head"}, size));
  });
}

}  // namespace

int main(int argc, char** argv) {
  // One llvmpipe thread per process, as the test suite and batch workers run
  // (shared/notes: several single-threaded processes beat one with threads).
  setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
  roboflow::core::InstallMujocoHandlers();
  benchmark::Initialize(&argc, argv);
  const roboflow::render::GlContext& gl = roboflow::render::GlContext::Acquire();
  benchmark::AddCustomContext("gl_renderer", gl.renderer());
  benchmark::AddCustomContext("gl_version", gl.version());
  benchmark::AddCustomContext("LP_NUM_THREADS", std::getenv("LP_NUM_THREADS"));
  benchmark::AddCustomContext("mujoco", mj_versionString());

  BaselineFps baseline;
  const std::vector<ImageSize> sizes = {{640, 480}, {320, 240}};
  auto name = [](const char* what, ImageSize size) {
    return fmt::format("{}/{}x{}", what, size.width, size.height);
  };
  for (ImageSize size : sizes) {
    benchmark::RegisterBenchmark(
        name("BareMujocoDefaults", size).c_str(),
        [size, &baseline](benchmark::State& state) { BareMujoco(state, size, baseline); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  for (ImageSize size : sizes) {
    for (auto [label, preset] :
         {std::pair{"Perception", RenderPreset::kPerception}, std::pair{"Report", RenderPreset::kReport}}) {
      benchmark::RegisterBenchmark(
          name(fmt::format("Rgbd{}", label).c_str(), size).c_str(),
          [size, preset, &baseline](benchmark::State& state) { RenderRgbd(state, preset, size, baseline); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
    benchmark::RegisterBenchmark(name("RgbOnlyPerception", size).c_str(),
                                 [size, &baseline](benchmark::State& state) {
                                   RenderRgbOnly(state, RenderPreset::kPerception, size, baseline);
                                 })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(
        name("Segmentation", size).c_str(),
        [size, &baseline](benchmark::State& state) { RenderSegmentation(state, size, baseline); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
