// Frames per second of the render module (render + readPixels, RGB and metric
// depth) with the perception and report presets, against a bare
// mjv_updateScene + mjr_render + mjr_readPixels with MuJoCo's default visual
// settings, measured in the same run on a tabletop scene (floor, table, ten
// blocks, two lights, a head-height camera).
//
//   LP_NUM_THREADS=1 build-render/bench/render_bench
//
// Counters: fps = frames per wall-clock second of the measured call;
// baseline_fps = the same for the bare MuJoCo frame, timed in the same loop
// (one of each, alternating); x_baseline = fps / baseline_fps.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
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

// Bare MuJoCo: its own mjrContext from the unmodified model (4x multisampling,
// 4096^2 shadow map) and default mjvOption and scene flags, drawing and
// reading back RGB and depth of the same camera.
class BareMujoco {
 public:
  BareMujoco(const Scene& scene, ImageSize size)
      : scene_(scene),
        viewport_{0, 0, size.width, size.height},
        rgb_(static_cast<std::size_t>(size.width) * size.height * 3),
        depth_(static_cast<std::size_t>(size.width) * size.height) {
    roboflow::render::GlContext::Acquire();
    mjv_defaultScene(&mj_scene_);
    mjv_defaultOption(&option_);
    mjv_defaultCamera(&camera_);
    mjv_defaultPerturb(&perturb_);
    mjr_defaultContext(&context_);
    mjv_makeScene(scene.model.get(), &mj_scene_, 2000);
    mjr_makeContext(scene.model.get(), &context_, mjFONTSCALE_100);
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = mj_name2id(scene.model.get(), mjOBJ_CAMERA, "head");
  }
  ~BareMujoco() {
    mjr_freeContext(&context_);
    mjv_freeScene(&mj_scene_);
  }
  BareMujoco(const BareMujoco&) = delete;
  BareMujoco& operator=(const BareMujoco&) = delete;

  void Frame() {
    mjv_updateScene(scene_.model.get(), scene_.data.get(), &option_, &perturb_, &camera_, mjCAT_ALL,
                    &mj_scene_);
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    mjr_render(viewport_, &mj_scene_, &context_);
    mjr_readPixels(rgb_.data(), depth_.data(), viewport_, &context_);
    benchmark::DoNotOptimize(rgb_.data());
    benchmark::DoNotOptimize(depth_.data());
  }

 private:
  const Scene& scene_;
  mjrRect viewport_;
  std::vector<unsigned char> rgb_;
  std::vector<float> depth_;
  mjvScene mj_scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjvPerturb perturb_;
  mjrContext context_;
};

// Times `frame` against the bare MuJoCo baseline, alternating one frame of
// each so that both see the same machine load (the machine is shared). The
// benchmark's time is that of `frame` alone (manual time).
template <typename Frame>
void MeasureAgainstBaseline(benchmark::State& state, const Scene& scene, ImageSize size, Frame&& frame) {
  BareMujoco baseline(scene, size);
  baseline.Frame();  // warm-up: first-use costs (shader compilation, buffer growth)
  frame();
  double baseline_seconds = 0.0;
  double frame_seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    baseline.Frame();
    const auto t1 = std::chrono::steady_clock::now();
    frame();
    const auto t2 = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(t2 - t1).count();
    state.SetIterationTime(seconds);
    frame_seconds += seconds;
    baseline_seconds += std::chrono::duration<double>(t1 - t0).count();
  }
  const auto frames = static_cast<double>(state.iterations());
  state.counters["fps"] = frames / frame_seconds;
  state.counters["baseline_fps"] = frames / baseline_seconds;
  state.counters["x_baseline"] = baseline_seconds / frame_seconds;
}

void RenderRgbd(benchmark::State& state, RenderPreset preset, ImageSize size) {
  const Scene scene = MakeScene();
  OffscreenRenderer renderer(*scene.model, preset);
  MeasureAgainstBaseline(state, scene, size, [&] {
    benchmark::DoNotOptimize(renderer.Render(*scene.data, NamedCamera{"head"}, size));
  });
}

void RenderRgbOnly(benchmark::State& state, ImageSize size) {
  const Scene scene = MakeScene();
  OffscreenRenderer renderer(*scene.model, RenderPreset::kPerception);
  MeasureAgainstBaseline(state, scene, size, [&] {
    benchmark::DoNotOptimize(renderer.RenderRgb(*scene.data, NamedCamera{"head"}, size));
  });
}

void RenderSegmentation(benchmark::State& state, ImageSize size) {
  const Scene scene = MakeScene();
  OffscreenRenderer renderer(*scene.model, RenderPreset::kPerception);
  MeasureAgainstBaseline(state, scene, size, [&] {
    benchmark::DoNotOptimize(renderer.RenderSegmentation(*scene.data, NamedCamera{"head"}, size));
  });
}

}  // namespace

int main(int argc, char** argv) {
  // One llvmpipe thread per process, as the test suite and batch workers run
  // (docs/rendering.md, Pitfalls: several single-threaded processes beat one
  // with threads).
  setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
  roboflow::core::InstallMujocoHandlers();
  benchmark::Initialize(&argc, argv);
  const roboflow::render::GlContext& gl = roboflow::render::GlContext::Acquire();
  benchmark::AddCustomContext("gl_renderer", gl.renderer());
  benchmark::AddCustomContext("gl_version", gl.version());
  benchmark::AddCustomContext("LP_NUM_THREADS", std::getenv("LP_NUM_THREADS"));
  benchmark::AddCustomContext("mujoco", mj_versionString());

  const std::vector<ImageSize> sizes = {{640, 480}, {320, 240}};
  auto name = [](const std::string& what, ImageSize size) {
    return fmt::format("{}/{}x{}", what, size.width, size.height);
  };
  for (ImageSize size : sizes) {
    for (auto [label, preset] :
         {std::pair{"Perception", RenderPreset::kPerception}, std::pair{"Report", RenderPreset::kReport}}) {
      benchmark::RegisterBenchmark(
          name(fmt::format("Rgbd{}", label), size).c_str(),
          [size, preset](benchmark::State& state) { RenderRgbd(state, preset, size); })
          ->Unit(benchmark::kMillisecond)
          ->UseManualTime();
    }
    benchmark::RegisterBenchmark(name("RgbOnlyPerception", size).c_str(),
                                 [size](benchmark::State& state) { RenderRgbOnly(state, size); })
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
    benchmark::RegisterBenchmark(name("Segmentation", size).c_str(),
                                 [size](benchmark::State& state) { RenderSegmentation(state, size); })
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
