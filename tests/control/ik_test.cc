#include "roboflow/control/ik.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "pr2_fixture.h"
#include "roboflow/core/mujoco.h"
#include "test_models.h"

namespace roboflow::control {
namespace {

// Uniform in-range joints; continuous joints in [-pi, pi].
ArmJoints RandomInRange(const ArmLayout& arm, std::mt19937_64& rng) {
  ArmJoints q{};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (size_t i = 0; i < q.size(); ++i) {
    const JointInfo& joint = arm.joints[i];
    q[i] = joint.limited ? joint.lower + unit(rng) * (joint.upper - joint.lower)
                         : (2.0 * unit(rng) - 1.0) * std::numbers::pi;
  }
  return q;
}

struct SweepStats {
  int count = 0;
  int solved = 0;
  double worst_position = 0.0;
  double worst_orientation = 0.0;
  double iterations = 0.0;
  double attempts = 0.0;
  std::vector<std::string> failures;
};

// Targets from forward kinematics of random in-range configurations: every
// one is reachable, so every miss is the solver's.
SweepStats SolveRandomPoses(IkSolver& solver, const mjData* reference, int count, std::uint64_t seed) {
  std::mt19937_64 poses(seed);
  std::mt19937_64 restarts(seed + 1);
  SweepStats stats;
  stats.count = count;
  for (int i = 0; i < count; ++i) {
    const Pose X_WTool = solver.ForwardKinematics(reference, RandomInRange(solver.arm(), poses));
    const IkResult result = solver.SolveWorld(reference, X_WTool, std::nullopt, restarts);
    stats.iterations += result.iterations;
    stats.attempts += result.attempts;
    // The residuals are real: the returned joints put the tool there.
    const Pose X_WCheck = solver.ForwardKinematics(reference, result.joints);
    EXPECT_NEAR((X_WCheck.p - X_WTool.p).norm(), result.position_error, 1e-9);
    EXPECT_NEAR(RotationAngle(X_WCheck.q, X_WTool.q), result.orientation_error, 1e-6);
    for (size_t j = 0; j < result.joints.size(); ++j) {
      EXPECT_TRUE(solver.arm().joints[j].Within(result.joints[j])) << solver.arm().joints[j].name;
    }
    if (result.success) {
      ++stats.solved;
      stats.worst_position = std::max(stats.worst_position, result.position_error);
      stats.worst_orientation = std::max(stats.worst_orientation, result.orientation_error);
    } else {
      char line[200];
      std::snprintf(line, sizeof(line), "pose %d at (%.3f, %.3f, %.3f): %.4f m, %.4f rad after %d attempts",
                    i, X_WTool.p.x(), X_WTool.p.y(), X_WTool.p.z(), result.position_error,
                    result.orientation_error, result.attempts);
      stats.failures.emplace_back(line);
    }
  }
  stats.iterations /= count;
  stats.attempts /= count;
  return stats;
}

void Print(const char* what, const SweepStats& stats) {
  std::printf(
      "%s: %d of %d solved (%.1f %%), %.2f attempts and %.1f iterations per pose, worst residual %.2e m %.2e "
      "rad\n",
      what, stats.solved, stats.count, 100.0 * stats.solved / stats.count, stats.attempts, stats.iterations,
      stats.worst_position, stats.worst_orientation);
  for (const std::string& failure : stats.failures) std::printf("  unsolved %s\n", failure.c_str());
}

class SmallArmIk : public ::testing::Test {
 protected:
  SmallArmIk()
      : model_(core::LoadModelFromXml(fixtures::SevenDofArmXml())),
        data_(core::MakeData(model_.get())),
        robot_(ResolveRobot(model_.get())) {
    mj_forward(model_.get(), data_.get());
  }

  core::ModelPtr model_;
  core::DataPtr data_;
  RobotLayout robot_;
};

TEST_F(SmallArmIk, SolvesPosesFromForwardKinematicsOfRandomConfigurations) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  const SweepStats stats = SolveRandomPoses(solver, data_.get(), 200, 7);
  Print("IK, small arm", stats);
  EXPECT_GE(stats.solved, 198);
  EXPECT_LE(stats.worst_position, 0.01);
  EXPECT_LE(stats.worst_orientation, 0.05);
}

TEST_F(SmallArmIk, SameGeneratorStateGivesTheSameSolutionBitForBit) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  Pose X_WTool;
  X_WTool.p = Eigen::Vector3d(0.5, -0.5, 1.0);
  X_WTool.q = Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitY()));
  std::mt19937_64 first(42);
  std::mt19937_64 second(42);
  const IkResult a = solver.SolveWorld(data_.get(), X_WTool, std::nullopt, first);
  const IkResult b = solver.SolveWorld(data_.get(), X_WTool, std::nullopt, second);
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.position_error, b.position_error);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(first(), second());
}

TEST_F(SmallArmIk, NeverTouchesTheLiveSimulation) {
  data_->qpos[robot_.base_joints[0].qpos] = 0.3;
  mj_forward(model_.get(), data_.get());
  const std::vector<mjtNum> qpos(data_->qpos, data_->qpos + model_->nq);
  const std::vector<mjtNum> site(data_->site_xpos, data_->site_xpos + 3 * model_->nsite);
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  std::mt19937_64 rng(1);
  Pose X_BaseTool;
  X_BaseTool.p = Eigen::Vector3d(0.6, -0.3, 0.9);
  solver.SolveInBase(data_.get(), X_BaseTool, std::nullopt, rng);
  EXPECT_EQ(qpos, std::vector<mjtNum>(data_->qpos, data_->qpos + model_->nq));
  EXPECT_EQ(site, std::vector<mjtNum>(data_->site_xpos, data_->site_xpos + 3 * model_->nsite));
}

// The solver keeps a scratch mjData and Jacobian buffers between solves;
// earlier solves (other references, other targets, a miss that ran every
// restart) must not show in the next: the same reference, target and
// generator state give the answer a fresh solver gives, bit for bit.
TEST_F(SmallArmIk, EarlierSolvesDoNotChangeTheNext) {
  Pose X_WTool;
  X_WTool.p = Eigen::Vector3d(0.5, -0.4, 0.9);
  X_WTool.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()));
  IkSolver fresh(model_.get(), robot_.arm(Arm::kRight));
  std::mt19937_64 fresh_rng(11);
  const IkResult expected = fresh.SolveWorld(data_.get(), X_WTool, std::nullopt, fresh_rng);
  ASSERT_TRUE(expected.success);

  IkSolver used(model_.get(), robot_.arm(Arm::kRight));
  core::DataPtr elsewhere = core::MakeData(model_.get());
  elsewhere->qpos[robot_.base_joints[0].qpos] = 0.4;
  mj_forward(model_.get(), elsewhere.get());
  std::mt19937_64 other_rng(3);
  Pose out_of_reach = X_WTool;
  out_of_reach.p = Eigen::Vector3d(3.0, 0.0, 0.9);
  EXPECT_FALSE(used.SolveWorld(elsewhere.get(), out_of_reach, std::nullopt, other_rng).success);
  used.SolveWorld(elsewhere.get(), X_WTool, ArmJoints{0.3, 0.2, -0.5, -1.0, 0.4, -0.6, 0.9}, other_rng);
  used.ForwardKinematics(elsewhere.get(), ArmJoints{0.1, 0.1, 0.1, -0.5, 0.1, -0.5, 0.1});

  std::mt19937_64 rng(11);
  const IkResult result = used.SolveWorld(data_.get(), X_WTool, std::nullopt, rng);
  EXPECT_EQ(result.joints, expected.joints);
  EXPECT_EQ(result.position_error, expected.position_error);
  EXPECT_EQ(result.orientation_error, expected.orientation_error);
  EXPECT_EQ(result.iterations, expected.iterations);
  EXPECT_EQ(result.attempts, expected.attempts);
  EXPECT_EQ(rng(), fresh_rng());
  EXPECT_EQ(used.BasePose(data_.get()).p, fresh.BasePose(data_.get()).p);
}

TEST_F(SmallArmIk, BaseFrameTargetsMoveWithTheBase) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  Pose X_BaseTool;
  X_BaseTool.p = Eigen::Vector3d(0.6, -0.3, 0.9);
  X_BaseTool.q = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
  std::mt19937_64 rng(5);
  const IkResult at_origin = solver.SolveInBase(data_.get(), X_BaseTool, std::nullopt, rng);
  ASSERT_TRUE(at_origin.success);
  // The base drives 2 m away and turns: the same base-frame target needs the
  // same arm joints.
  data_->qpos[robot_.base_joints[0].qpos] = 2.0;
  data_->qpos[robot_.base_joints[1].qpos] = -1.0;
  data_->qpos[robot_.base_joints[2].qpos] = 0.7;
  const IkResult moved = solver.SolveInBase(data_.get(), X_BaseTool, at_origin.joints, rng);
  ASSERT_TRUE(moved.success);
  for (size_t i = 0; i < kArmDofs; ++i) EXPECT_NEAR(moved.joints[i], at_origin.joints[i], 1e-3);
  const Pose X_WTool = solver.ForwardKinematics(data_.get(), moved.joints);
  const Pose X_WBase = solver.BasePose(data_.get());
  EXPECT_NEAR((X_WBase.p - Eigen::Vector3d(2.0, -1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_LT(((X_WBase.Inverse() * X_WTool).p - X_BaseTool.p).norm(), 0.01);
}

TEST_F(SmallArmIk, ContinuousJointsTakeTheTurnNearestTheSeed) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  ArmJoints seed = {-0.3, 0.4, -1.0, -1.2, 0.5, -0.8, 0.3};
  const Pose X_WTool = solver.ForwardKinematics(data_.get(), seed);
  // The same configuration with both rolls wound two turns further.
  seed[4] += 4.0 * std::numbers::pi;
  seed[6] -= 4.0 * std::numbers::pi;
  std::mt19937_64 rng(3);
  const IkResult result = solver.SolveWorld(data_.get(), X_WTool, seed, rng);
  ASSERT_TRUE(result.success);
  EXPECT_EQ(result.attempts, 1);
  EXPECT_NEAR(result.joints[4], seed[4], 0.05);
  EXPECT_NEAR(result.joints[6], seed[6], 0.05);
}

TEST_F(SmallArmIk, TargetOutOfReachIsUnreachableAndWithinLimits) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  Pose X_BaseTool;
  X_BaseTool.p = Eigen::Vector3d(2.5, -0.2, 0.8);  // 1.5 m beyond the arm's 1 m reach
  std::mt19937_64 rng(9);
  const IkResult result = solver.SolveInBase(data_.get(), X_BaseTool, std::nullopt, rng);
  EXPECT_FALSE(result.success);
  EXPECT_GT(result.position_error, 1.4);
  EXPECT_TRUE(result.within_limits);
  EXPECT_EQ(result.attempts, solver.options().max_attempts);
}

TEST_F(SmallArmIk, NotANumberTargetIsUnreachableWithoutNanJoints) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  std::mt19937_64 rng(2);
  Pose nan_target;
  nan_target.p = Eigen::Vector3d(0.5, std::numeric_limits<double>::quiet_NaN(), 1.0);
  Pose zero_quaternion;
  zero_quaternion.p = Eigen::Vector3d(0.5, -0.3, 1.0);
  zero_quaternion.q = Eigen::Quaterniond(0, 0, 0, 0);
  for (const Pose& target : {nan_target, zero_quaternion}) {
    const IkResult result = solver.SolveWorld(data_.get(), target, std::nullopt, rng);
    EXPECT_FALSE(result.success);
    EXPECT_TRUE(std::isinf(result.position_error));
    for (double q : result.joints) EXPECT_TRUE(std::isfinite(q));
  }
}

class Pr2Ik : public fixtures::Pr2Test {
 protected:
  void SetUp() override { SetUpScene("", 0.2); }
};

// The acceptance test of issue 4: 500 poses from forward kinematics of random
// in-range right-arm configurations, solved within 1 cm / 0.05 rad.
TEST_F(Pr2Ik, RightArmSolvesAtLeast99PercentOf500RandomReachablePoses) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  const SweepStats stats = SolveRandomPoses(solver, data_.get(), 500, 2015);
  Print("IK, PR2 right arm", stats);
  EXPECT_GE(stats.solved, 495) << stats.failures.size() << " unsolved";
  EXPECT_LE(stats.worst_position, 0.01);
  EXPECT_LE(stats.worst_orientation, 0.05);
}

TEST_F(Pr2Ik, LeftArmSolvesRandomReachablePoses) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kLeft));
  const SweepStats stats = SolveRandomPoses(solver, data_.get(), 100, 77);
  Print("IK, PR2 left arm", stats);
  EXPECT_GE(stats.solved, 99);
}

TEST_F(Pr2Ik, PosesBeyondReachAreUnreachableNeverSolvedOutsideTheLimits) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  std::mt19937_64 rng(4);
  // Shoulder pan axis at (-0.05, -0.188) in the base frame, reach 1.0 m: each
  // target lies 1.5 m beyond it in a different direction.
  const Eigen::Vector3d p_BaseShoulder(-0.05, -0.188, 0.79 + 0.2 + 0.051);
  for (double angle : {-1.5, -0.75, 0.0, 0.75, 1.5}) {
    Pose X_BaseTool;
    X_BaseTool.p = p_BaseShoulder + 2.5 * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.2);
    const IkResult result = solver.SolveInBase(data_.get(), X_BaseTool, std::nullopt, rng);
    EXPECT_FALSE(result.success) << angle;
    EXPECT_GT(result.position_error, 1.0) << angle;
    EXPECT_TRUE(result.within_limits) << angle;
    for (size_t i = 0; i < kArmDofs; ++i) {
      EXPECT_TRUE(robot_.arm(Arm::kRight).joints[i].Within(result.joints[i])) << angle;
    }
  }
}

TEST_F(Pr2Ik, ReachabilityIsAllOrNothingWithResidualsPerStep) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  const Eigen::Quaterniond down(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
  std::vector<ReachTarget> targets(3);
  targets[0].X_BaseTool = Pose{Eigen::Vector3d(0.65, -0.2, 0.95), down};
  targets[1].X_BaseTool = Pose{Eigen::Vector3d(0.65, -0.2, 0.80), down};
  targets[2].X_BaseTool = Pose{Eigen::Vector3d(0.55, -0.4, 1.00), Eigen::Quaterniond::Identity()};
  std::mt19937_64 rng(8);
  const ReachabilityReport reachable = CheckReachability(solver, data_.get(), targets, rng);
  EXPECT_TRUE(reachable.all_reachable);
  EXPECT_EQ(reachable.first_unreachable, -1);
  ASSERT_EQ(reachable.steps.size(), 3u);
  for (const IkResult& step : reachable.steps) {
    EXPECT_TRUE(step.success);
    EXPECT_LT(step.position_error, 1e-3);
  }
  // Consecutive steps stay on one IK branch: the second is seeded by the
  // first and needs a small joint move (0.15 m straight down).
  double largest_move = 0.0;
  for (size_t i = 0; i < kArmDofs; ++i) {
    largest_move =
        std::max(largest_move, std::abs(reachable.steps[1].joints[i] - reachable.steps[0].joints[i]));
  }
  EXPECT_LT(largest_move, 0.6);

  targets[1].X_BaseTool.p = Eigen::Vector3d(2.2, -0.2, 0.8);
  const ReachabilityReport unreachable = CheckReachability(solver, data_.get(), targets, rng);
  EXPECT_FALSE(unreachable.all_reachable);
  EXPECT_EQ(unreachable.first_unreachable, 1);
  ASSERT_EQ(unreachable.steps.size(), 3u);
  EXPECT_TRUE(unreachable.steps[0].success);
  EXPECT_FALSE(unreachable.steps[1].success);
  EXPECT_GT(unreachable.steps[1].position_error, 0.5);
  EXPECT_TRUE(unreachable.steps[2].success);
}

TEST_F(Pr2Ik, DemonstratedJointsSeedTheSolution) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  // Two arm configurations with the same tool pose are common (the elbow can
  // roll): the demonstrated one is the one returned.
  const ArmJoints demonstrated = {-0.5, 0.3, -1.4, -1.3, 0.8, -0.9, 1.0};
  const Pose X_WTool = solver.ForwardKinematics(data_.get(), demonstrated);
  const Pose X_BaseTool = solver.BasePose(data_.get()).Inverse() * X_WTool;
  ArmJoints near_seed = demonstrated;
  for (double& q : near_seed) q += 0.05;
  std::mt19937_64 rng(1);
  const IkResult result = solver.SolveInBase(data_.get(), X_BaseTool, near_seed, rng);
  ASSERT_TRUE(result.success);
  EXPECT_EQ(result.attempts, 1);
  for (size_t i = 0; i < kArmDofs; ++i) EXPECT_NEAR(result.joints[i], demonstrated[i], 0.05) << i;
}

}  // namespace
}  // namespace roboflow::control
