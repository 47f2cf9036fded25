// Step rate of the PR2 model (models/pr2/pr2_scene.xml) with the stepping
// loop the project uses (mj_step1, qfrc_applied = qfrc_bias on the robot's
// non-base DoFs, mj_step2) against a bare mj_step, and the cost of the noslip
// solver on a busy table, each against a baseline timed in the same loop.
//
//   build-model/bench/model_bench
//
// Counters: steps_per_s = measured steps per second of thread CPU time;
// baseline_steps_per_s = the baseline's, timed in the same iterations (the
// two alternate in blocks of 50 steps); x_baseline = the ratio.

#include <benchmark/benchmark.h>

#include <time.h>

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "roboflow/core/files.h"
#include "roboflow/core/mujoco.h"

namespace {

constexpr int kBlock = 50;

// Thread CPU time: the machine is shared, and wall time would charge the
// loops for other processes.
double ThreadSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::string ModelDir() { return std::string(ROBOFLOW_SOURCE_DIR) + "/models/pr2/"; }

std::vector<int> CompensatedDofs(const mjModel* m) {
  const int root = mj_name2id(m, mjOBJ_BODY, "base_footprint");
  std::vector<int> dofs;
  for (int dof = 0; dof < m->nv; ++dof) {
    const char* joint = mj_id2name(m, mjOBJ_JOINT, m->dof_jntid[dof]);
    const std::string name = joint ? joint : "";
    if (m->body_rootid[m->dof_bodyid[dof]] != root || name == "base_x" || name == "base_y" ||
        name == "base_yaw") {
      continue;
    }
    dofs.push_back(dof);
  }
  return dofs;
}

void CompensatedStep(const mjModel* m, mjData* d, const std::vector<int>& dofs) {
  mj_step1(m, d);
  for (int dof : dofs) d->qfrc_applied[dof] = d->qfrc_bias[dof];
  mj_step2(m, d);
}

// Starts (and every simulated second restarts) from the untucked keyframe,
// so both loops keep seeing the same kind of state.
void Restart(const mjModel* m, mjData* d) {
  if (d->time > 0.0 && d->time < 1.0) return;
  mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "untucked"));
  mj_forward(m, d);
}

template <typename Measured, typename Baseline>
void Alternate(benchmark::State& state, Measured measured, Baseline baseline) {
  double measured_s = 0.0, baseline_s = 0.0;
  long steps = 0;
  for (auto _ : state) {
    const double t0 = ThreadSeconds();
    for (int i = 0; i < kBlock; ++i) measured();
    const double t1 = ThreadSeconds();
    for (int i = 0; i < kBlock; ++i) baseline();
    const double t2 = ThreadSeconds();
    measured_s += t1 - t0;
    baseline_s += t2 - t1;
    steps += kBlock;
  }
  state.counters["steps_per_s"] = steps / measured_s;
  state.counters["baseline_steps_per_s"] = steps / baseline_s;
  state.counters["x_baseline"] = baseline_s / measured_s;
}

// Compensated loop vs bare mj_step on the same model with gravity off: both
// hold the arms still, so the ratio is the loop's own overhead.
void BM_CompensatedStepVsBareStep(benchmark::State& state) {
  roboflow::core::ModelPtr model = roboflow::core::LoadModelFromFile(ModelDir() + "pr2_scene.xml");
  roboflow::core::ModelPtr weightless(mj_copyModel(nullptr, model.get()));
  weightless->opt.gravity[2] = 0.0;
  roboflow::core::DataPtr compensated = roboflow::core::MakeData(model.get());
  roboflow::core::DataPtr bare = roboflow::core::MakeData(weightless.get());
  const std::vector<int> dofs = CompensatedDofs(model.get());
  Alternate(
      state,
      [&] {
        Restart(model.get(), compensated.get());
        CompensatedStep(model.get(), compensated.get(), dofs);
      },
      [&] {
        Restart(weightless.get(), bare.get());
        mj_step(weightless.get(), bare.get());
      });
}
BENCHMARK(BM_CompensatedStepVsBareStep)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// 24 objects on a table (blocks, footed bottles, 16-wall paper cups; ~360
// contacts), compensated loop: noslip_iterations = Arg vs 0 (the model's).
void BM_BusyTableNoslipVsNone(benchmark::State& state) {
  std::string world = R"(<geom type="box" size="0.4 0.8 0.3625" pos="0.95 0 0.3625"/>)";
  for (int index = 0; index < 24; ++index) {
    const double x = 0.80 + 0.1 * (index / 6), y = -0.5 + 0.2 * (index % 6);
    std::string geoms;
    if (index % 3 == 0) {
      geoms = R"(<geom type="box" size="0.025 0.025 0.025" pos="0 0 0.025" mass="0.08"/>)";
    } else if (index % 3 == 1) {
      geoms = R"(<geom type="box" size="0.0224 0.0224 0.002" pos="0 0 0.002" mass="0.01"/>)"
              R"(<geom type="cylinder" size="0.033 0.1095" pos="0 0 0.1105" mass="0.49"/>)";
    } else {
      // Tapered: each wall box turned to its azimuth, then leaning out.
      const double tilt = std::atan2(0.01, 0.1), r = 0.035 - 0.00125;
      for (int s = 0; s < 16; ++s) {
        const double a = 2 * M_PI * s / 16;
        const mjtNum q_z[4] = {std::cos(a / 2), 0, 0, std::sin(a / 2)};
        const mjtNum q_y[4] = {std::cos(tilt / 2), 0, std::sin(tilt / 2), 0};
        mjtNum q[4];
        mju_mulQuat(q, q_z, q_y);
        geoms += fmt::format(
            R"(<geom type="box" size="0.00125 0.0079 0.05025" pos="{} {} 0.05" quat="{} {} {} {}" mass="0.0009"/>)",
            r * std::cos(a), r * std::sin(a), q[0], q[1], q[2], q[3]);
      }
      geoms += R"(<geom type="cylinder" size="0.028 0.00125" pos="0 0 0.00425" mass="0.005"/>)";
    }
    world += fmt::format(R"(<body pos="{} {} 0.725"><freejoint/>{}</body>)", x, y, geoms);
  }
  const std::string scene = R"(<mujoco><include file="pr2.xml"/><worldbody>
      <light directional="true" pos="0 0 3" dir="0 0 -1"/><geom type="plane" size="5 5 0.1"/>)" +
                            world + "</worldbody></mujoco>";
  const std::string pr2 = roboflow::core::ReadExistingFile(ModelDir() + "pr2.xml");
  roboflow::core::ModelPtr plain = roboflow::core::LoadModelFromXml(scene, {{"pr2.xml", pr2}});
  roboflow::core::ModelPtr noslip(mj_copyModel(nullptr, plain.get()));
  noslip->opt.noslip_iterations = static_cast<int>(state.range(0));
  roboflow::core::DataPtr with = roboflow::core::MakeData(noslip.get());
  roboflow::core::DataPtr without = roboflow::core::MakeData(plain.get());
  const std::vector<int> dofs = CompensatedDofs(plain.get());
  // Let the objects settle onto the table first: the contacts are then the
  // resting ones the benchmark is about.
  for (int i = 0; i < 250; ++i) {
    CompensatedStep(noslip.get(), with.get(), dofs);
    CompensatedStep(plain.get(), without.get(), dofs);
  }
  Alternate(
      state, [&] { CompensatedStep(noslip.get(), with.get(), dofs); },
      [&] { CompensatedStep(plain.get(), without.get(), dofs); });
  state.counters["contacts"] = with->ncon;
}
BENCHMARK(BM_BusyTableNoslipVsNone)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
