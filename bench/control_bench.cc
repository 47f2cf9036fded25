// Cost of the control module on the PR2 (models/pr2/pr2_scene.xml), each
// measured against a baseline timed in the same loop:
//
//   build-control/bench/control_bench
//
// BM_StepperStep/<variant>: one physics step through control::Stepper
//   (mj_step1, gravity compensation on 21 DoFs, controllers, mj_step2, warning
//   check) against a bare mj_step on a second mjData of the same model and
//   posture (held by its servos plus constant gravity torques), alternating
//   chunks of 50 steps of each (in alternating order) so both see the same
//   machine load.
//   Variants: 0 = gravity compensation only; 1 = plus the right arm tracking
//   a trajectory back and forth between two IK solutions, the right gripper
//   squeezing, the head moving. Counters: steps_per_s, baseline_steps_per_s,
//   x_baseline = cost per step / bare mj_step cost per step.
// BM_IkSolve: IkSolver::SolveInBase on 200 targets from forward kinematics of
//   random in-range right-arm configurations, seeded with the arm's current
//   joints (the hard case: far from the answer). Counters: median_ms, p95_ms,
//   success (fraction), and baseline_iteration_us = one solver iteration's
//   MuJoCo work (mj_kinematics + mj_comPos + mj_jacSite) timed in the same run.
// BM_ArmPlan: ArmPlanner::Plan for the right arm sweeping (shoulder pan
//   -1.0 -> -0.1 rad, arm straight and level) past a post standing 0.71 m
//   from the pan axis and reaching above the arm: the straight path collides,
//   RRTConnect plans around it (the tests' problem,
//   tests/control/arm_planner_test.cc). Baselines in the same run, on the same
//   scene: the straight-path check of the same sweep with the post 3 cm
//   below the arm (free: every configuration checked), one bare
//   mj_kinematics + mj_collision on the unmodified model, one bare mj_step.
//   Counters: plan_ms, straight_check_ms, collision_us, step_us, and the
//   ratios plan_x_straight, plan_x_step, check_x_collision (one planner
//   configuration check / a bare mj_collision).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "roboflow/control/arm_motion.h"
#include "roboflow/control/arm_planner.h"
#include "roboflow/control/gripper.h"
#include "roboflow/control/head.h"
#include "roboflow/control/ik.h"
#include "roboflow/control/stepper.h"
#include "roboflow/core/files.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/core/paths.h"

namespace {

using namespace roboflow;
using Clock = std::chrono::steady_clock;

constexpr control::ArmJoints kUntucked = {-0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0};

core::ModelPtr LoadPr2() { return core::LoadModelFromFile(core::ModelPath("pr2/pr2_scene.xml").string()); }

// The untucked posture (both arms, torso 0.1, grippers open), servos holding it.
core::DataPtr MakeUntucked(const mjModel* model, const control::RobotLayout& robot) {
  core::DataPtr data = core::MakeData(model);
  mj_resetDataKeyframe(model, data.get(), mj_name2id(model, mjOBJ_KEY, "untucked"));
  data->qpos[robot.torso->qpos] = 0.1;
  mj_forward(model, data.get());
  control::HoldCurrentPosture(model, data.get(), robot);
  return data;
}

void BM_StepperStep(benchmark::State& state) {
  const bool with_controllers = state.range(0) != 0;
  const core::ModelPtr model = LoadPr2();
  const control::RobotLayout robot = control::ResolveRobot(model.get());
  // The baseline robot holds the same posture: its gravity torques at the
  // start are applied as constant qfrc_applied (static compensation), so
  // both robots stand still in the same contact-free state instead of the
  // bare one sagging onto itself.
  const core::DataPtr bare = MakeUntucked(model.get(), robot);
  for (int dof : robot.GravityCompensatedDofs()) bare->qfrc_applied[dof] = bare->qfrc_bias[dof];
  const core::DataPtr data = MakeUntucked(model.get(), robot);
  control::Stepper stepper(model.get(), data.get(), robot);

  control::ArmController arm(model.get(), robot.arm(control::Arm::kRight));
  control::GripperController gripper(model.get(), robot.gripper(control::Arm::kRight));
  control::HeadController head(model.get(), *robot.head);
  control::IkSolver ik(model.get(), robot.arm(control::Arm::kRight));
  std::vector<control::ArmJoints> goals;
  if (with_controllers) {
    std::mt19937_64 rng(1);
    const Eigen::Quaterniond down(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.65, -0.2, 0.85), Eigen::Vector3d(0.5, -0.4, 1.0)}) {
      goals.push_back(ik.SolveInBase(data.get(), control::Pose{p, down}, std::nullopt, rng).joints);
    }
    stepper.AddController(&arm);
    stepper.AddController(&gripper);
    stepper.AddController(&head);
    arm.Hold(data.get());
    gripper.Close(data.get(), 20.0);
  }
  size_t next_goal = 0;
  int head_turn = 0;
  constexpr int kChunk = 50;
  double stepper_seconds = 0.0;
  double bare_seconds = 0.0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    if (with_controllers && !arm.moving()) {
      arm.MoveTo(data.get(), goals[next_goal], 1.0);
      next_goal = (next_goal + 1) % goals.size();
      head.LookAt(data.get(), (head_turn++ % 2) ? 0.3 : -0.3, 0.6);
    }
    // Which of the two goes first alternates, so neither always pays for the
    // other's cache footprint.
    const bool bare_first = (steps / kChunk) % 2 == 0;
    const auto time_bare = [&] {
      const auto start = Clock::now();
      for (int i = 0; i < kChunk; ++i) mj_step(model.get(), bare.get());
      return std::chrono::duration<double>(Clock::now() - start).count();
    };
    const auto time_stepper = [&] {
      const auto start = Clock::now();
      for (int i = 0; i < kChunk; ++i) stepper.Step();
      return std::chrono::duration<double>(Clock::now() - start).count();
    };
    double seconds = 0.0;
    if (bare_first) {
      bare_seconds += time_bare();
      seconds = time_stepper();
    } else {
      seconds = time_stepper();
      bare_seconds += time_bare();
    }
    state.SetIterationTime(seconds);
    stepper_seconds += seconds;
    steps += kChunk;
  }
  if (stepper.status() != control::SimStatus::kOk) state.SkipWithError(stepper.failure().c_str());
  state.counters["contacts"] = data->ncon;
  state.counters["baseline_contacts"] = bare->ncon;
  state.SetItemsProcessed(steps);
  state.counters["steps_per_s"] = static_cast<double>(steps) / stepper_seconds;
  state.counters["baseline_steps_per_s"] = static_cast<double>(steps) / bare_seconds;
  state.counters["x_baseline"] = stepper_seconds / bare_seconds;
}
BENCHMARK(BM_StepperStep)->Arg(0)->Arg(1)->UseManualTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);

void BM_IkSolve(benchmark::State& state) {
  const core::ModelPtr model = LoadPr2();
  const control::RobotLayout robot = control::ResolveRobot(model.get());
  const core::DataPtr data = MakeUntucked(model.get(), robot);
  const control::ArmLayout& arm = robot.arm(control::Arm::kRight);
  control::IkSolver ik(model.get(), arm);

  std::mt19937_64 poses(2015);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<control::Pose> targets;
  const control::Pose X_BaseW = ik.BasePose(data.get()).Inverse();
  for (int i = 0; i < 200; ++i) {
    control::ArmJoints q{};
    for (size_t j = 0; j < q.size(); ++j) {
      const control::JointInfo& joint = arm.joints[j];
      q[j] = joint.limited ? joint.lower + unit(poses) * (joint.upper - joint.lower)
                           : (2.0 * unit(poses) - 1.0) * std::numbers::pi;
    }
    targets.push_back(X_BaseW * ik.ForwardKinematics(data.get(), q));
  }

  // Baseline: the MuJoCo work of one solver iteration.
  const core::DataPtr scratch = core::MakeData(model.get());
  mju_copy(scratch->qpos, data->qpos, model->nq);
  std::vector<mjtNum> jacp(static_cast<size_t>(3 * model->nv));
  std::vector<mjtNum> jacr(static_cast<size_t>(3 * model->nv));
  const auto b0 = Clock::now();
  constexpr int kIterations = 2000;
  for (int i = 0; i < kIterations; ++i) {
    scratch->qpos[arm.joints[1].qpos] = 0.001 * (i % 100);
    mj_kinematics(model.get(), scratch.get());
    mj_comPos(model.get(), scratch.get());
    mj_jacSite(model.get(), scratch.get(), jacp.data(), jacr.data(), arm.tool_site);
  }
  const double iteration_seconds = std::chrono::duration<double>(Clock::now() - b0).count() / kIterations;

  std::vector<double> times;
  int solved = 0;
  int total = 0;
  std::mt19937_64 restarts(7);
  size_t next = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const control::IkResult result = ik.SolveInBase(data.get(), targets[next], std::nullopt, restarts);
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    state.SetIterationTime(seconds);
    benchmark::DoNotOptimize(result.joints.data());
    times.push_back(seconds);
    solved += result.success ? 1 : 0;
    ++total;
    next = (next + 1) % targets.size();
  }
  std::sort(times.begin(), times.end());
  state.counters["median_ms"] = 1e3 * times[times.size() / 2];
  state.counters["p95_ms"] = 1e3 * times[std::min(times.size() - 1, times.size() * 95 / 100)];
  state.counters["success"] = static_cast<double>(solved) / total;
  state.counters["baseline_iteration_us"] = 1e6 * iteration_seconds;
  state.counters["median_x_iteration"] = times[times.size() / 2] / iteration_seconds;
}
BENCHMARK(BM_IkSolve)->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(2000);

// The PR2 (pr2.xml) on a floor with a post of height `top` at `post_xy`.
core::ModelPtr LoadPr2WithPost(const Eigen::Vector2d& post_xy, double top) {
  std::string scene =
      "<mujoco model=\"plan_bench\"><include file=\"pr2.xml\"/><worldbody>"
      "<geom name=\"floor\" type=\"plane\" size=\"5 5 0.1\"/>";
  if (top > 0.0) {
    scene += "<body name=\"post\" pos=\"" + std::to_string(post_xy.x()) + " " + std::to_string(post_xy.y()) +
             " " + std::to_string(0.5 * top) + "\"><geom type=\"box\" size=\"0.01 0.01 " +
             std::to_string(0.5 * top) + "\"/></body>";
  }
  scene += "</worldbody></mujoco>";
  return core::LoadModelFromXml(scene, {{"pr2.xml", core::ReadExistingFile(core::ModelPath("pr2/pr2.xml"))}},
                                "plan_bench.xml");
}

core::DataPtr PoseForSweep(const mjModel* model, const control::RobotLayout& robot,
                           const control::ArmJoints& q) {
  core::DataPtr data = core::MakeData(model);
  const control::ArmLayout& right = robot.arm(control::Arm::kRight);
  const control::ArmLayout& left = robot.arm(control::Arm::kLeft);
  for (size_t i = 0; i < q.size(); ++i) {
    data->qpos[right.joints[i].qpos] = q[i];
    data->qpos[left.joints[i].qpos] = std::array<double, 7>{0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0}[i];
  }
  data->qpos[robot.torso->qpos] = 0.1;
  mj_forward(model, data.get());
  control::HoldCurrentPosture(model, data.get(), robot);
  return data;
}

void BM_ArmPlan(benchmark::State& state) {
  constexpr control::ArmJoints kStart = {-1.0, 0.0, 0.0, 0.0, 0.0, -0.1, 0.0};
  constexpr control::ArmJoints kGoal = {-0.1, 0.0, 0.0, 0.0, 0.0, -0.1, 0.0};
  // Where the post goes and the forearm's lowest point above it.
  double bottom = 0.0;
  Eigen::Vector2d post_xy;
  {
    const core::ModelPtr bare = LoadPr2WithPost(Eigen::Vector2d::Zero(), 0.0);
    const control::RobotLayout robot = control::ResolveRobot(bare.get());
    control::ArmJoints mid = kStart;
    mid[0] = 0.5 * (kStart[0] + kGoal[0]);
    const core::DataPtr data = PoseForSweep(bare.get(), robot, mid);
    const int pan = mj_name2id(bare.get(), mjOBJ_BODY, "r_shoulder_pan_link");
    post_xy = Eigen::Vector2d(data->xpos[3 * pan], data->xpos[3 * pan + 1]) +
              0.71 * Eigen::Vector2d(std::cos(mid[0]), std::sin(mid[0]));
    const int forearm = mj_name2id(bare.get(), mjOBJ_GEOM, "r_forearm");
    bottom = data->geom_xpos[3 * forearm + 2] - bare->geom_size[3 * forearm];
  }
  const core::ModelPtr blocked = LoadPr2WithPost(post_xy, bottom + 0.22);
  const core::ModelPtr clear = LoadPr2WithPost(post_xy, bottom - 0.03);
  const control::RobotLayout robot = control::ResolveRobot(blocked.get());
  const core::DataPtr blocked_data = PoseForSweep(blocked.get(), robot, kStart);
  const core::DataPtr clear_data = PoseForSweep(clear.get(), robot, kStart);
  control::ArmPlanner planner(blocked.get(), robot.arm(control::Arm::kRight));
  control::ArmPlanner straight(clear.get(), robot.arm(control::Arm::kRight));

  // Baselines.
  const std::array<control::ArmJoints, 2> path = {kStart, kGoal};
  constexpr int kChecks = 20;
  const auto c0 = Clock::now();
  for (int i = 0; i < kChecks; ++i) {
    if (straight.CheckPath(clear_data.get(), path)) state.SkipWithError("the clear sweep collides");
  }
  const double check_seconds = std::chrono::duration<double>(Clock::now() - c0).count() / kChecks;
  const control::ArmPlan straight_plan = straight.Plan(clear_data.get(), kStart, kGoal);
  const core::DataPtr scratch = core::MakeData(blocked.get());
  mju_copy(scratch->qpos, blocked_data->qpos, blocked->nq);
  constexpr int kCollisions = 2000;
  const auto k0 = Clock::now();
  for (int i = 0; i < kCollisions; ++i) {
    scratch->qpos[robot.arm(control::Arm::kRight).joints[0].qpos] = kStart[0] + 0.0005 * (i % 1000);
    mj_kinematics(blocked.get(), scratch.get());
    mj_collision(blocked.get(), scratch.get());
  }
  const double collision_seconds = std::chrono::duration<double>(Clock::now() - k0).count() / kCollisions;
  const core::DataPtr stepping = PoseForSweep(blocked.get(), robot, kStart);
  constexpr int kSteps = 2000;
  const auto s0 = Clock::now();
  for (int i = 0; i < kSteps; ++i) mj_step(blocked.get(), stepping.get());
  const double step_seconds = std::chrono::duration<double>(Clock::now() - s0).count() / kSteps;

  std::vector<double> times;
  control::ArmPlan plan;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    plan = planner.Plan(blocked_data.get(), kStart, kGoal);
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    state.SetIterationTime(seconds);
    times.push_back(seconds);
    if (plan.status != control::PlanStatus::kPlanned) state.SkipWithError("no plan around the post");
  }
  std::sort(times.begin(), times.end());
  const double plan_seconds = times[times.size() / 2];
  state.counters["plan_ms"] = 1e3 * plan_seconds;
  state.counters["waypoints"] = static_cast<double>(plan.waypoints.size());
  state.counters["iterations"] = plan.iterations;
  state.counters["configurations"] = plan.checked_configurations;
  state.counters["straight_check_ms"] = 1e3 * check_seconds;
  state.counters["straight_configurations"] = straight_plan.checked_configurations;
  state.counters["collision_us"] = 1e6 * collision_seconds;
  state.counters["step_us"] = 1e6 * step_seconds;
  state.counters["plan_x_straight"] = plan_seconds / check_seconds;
  state.counters["plan_x_step"] = plan_seconds / step_seconds;
  state.counters["check_x_collision"] =
      check_seconds / std::max(1, straight_plan.checked_configurations) / collision_seconds;
}
BENCHMARK(BM_ArmPlan)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace

BENCHMARK_MAIN();
