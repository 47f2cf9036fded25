// The simulated PR2's skills on the one-block scene, short horizons: the
// stepping loop and its hooks and budgets, perception, arm moves and grips.

#include "roboflow/procedures/sim_robot.h"

#include <limits>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/test_support/mujoco_warnings.h"
#include "sim_scene.h"

namespace roboflow::procedures {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kStep = 0.002;  // s, the model's timestep

class SimRobotTest : public ::testing::Test {
 protected:
  void SetUp() override { scene_.Load(testing::kBlocksInBox / "one_block.scenario.yaml"); }

  // Head down to the table, as blocks_in_box's look_down.
  static void LookDown(SimRobot& robot) {
    robot.head().LookAt(robot.data(), 0.0, 0.9);
    ASSERT_TRUE(robot.Advance([&] { return robot.head().Settled(robot.data()); }, 3.0));
  }

  testing::Scene scene_;
};

TEST_F(SimRobotTest, AdvanceStepsUntilDoneOrUntilTheTimeoutPassed) {
  SimRobot robot(*scene_.world);
  EXPECT_EQ(robot.steps(), 0);
  EXPECT_TRUE(robot.Advance([&] { return robot.steps() >= 10; }, 1.0));
  EXPECT_EQ(robot.steps(), 10);
  EXPECT_NEAR(robot.time(), 10 * kStep, 1e-12);
  EXPECT_FALSE(robot.Advance([] { return false; }, 0.1));
  EXPECT_NEAR(robot.time(), 0.12, kStep + 1e-12);
  const std::int64_t steps = robot.steps();
  EXPECT_TRUE(robot.Advance([] { return true; }, 0.0));  // done before the first step
  EXPECT_EQ(robot.steps(), steps);
}

TEST_F(SimRobotTest, ASpentTimeBudgetEndsTheRunAsATimeout) {
  RobotOptions options;
  options.sim_time_limit = 0.05;
  SimRobot robot(*scene_.world, options);
  try {
    robot.Advance([] { return false; }, 10.0);
    FAIL() << "stepped past the budget";
  } catch (const RunEndedError& ended) {
    EXPECT_EQ(ended.end().status, interpreter::RunStatus::kTimeout);
    EXPECT_EQ(ended.end().message, "simulated-time budget of 0.05 s spent");
  }
  EXPECT_NEAR(robot.time(), 0.05, kStep + 1e-12);
}

TEST_F(SimRobotTest, UnstablePhysicsEndsTheRunAsASimError) {
  SimRobot robot(*scene_.world);
  const int block = mj_name2id(robot.model(), mjOBJ_JOINT, "b1");
  ASSERT_GE(block, 0);
  robot.data()->qvel[robot.model()->jnt_dofadr[block]] = std::numeric_limits<double>::quiet_NaN();
  const test_support::AllowMujocoWarnings expected_warning;
  try {
    robot.Advance([] { return false; }, 1.0);
    FAIL() << "stepped on with a NaN velocity";
  } catch (const RunEndedError& ended) {
    EXPECT_EQ(ended.end().status, interpreter::RunStatus::kSimError);
    EXPECT_THAT(ended.end().message, StartsWith("simulation unstable at t="));
  }
  EXPECT_EQ(robot.steps(), 1);  // it stops at the step that went unstable
}

TEST_F(SimRobotTest, TheBeforeStepHookRunsBeforeEachStepAndTheFrameHookAtItsInterval) {
  SimRobot robot(*scene_.world);
  int before = 0;
  std::vector<double> frames;
  robot.SetBeforeStepHook([&] {
    EXPECT_EQ(robot.steps(), before);
    ++before;
  });
  robot.SetFrameHook(0.01, [&] { frames.push_back(robot.time()); });
  ASSERT_TRUE(robot.Advance([&] { return robot.steps() >= 24; }, 1.0));
  EXPECT_EQ(before, 24);
  ASSERT_EQ(frames.size(), 4u);
  for (size_t k = 0; k < frames.size(); ++k) {
    EXPECT_GE(frames[k], 0.01 * static_cast<double>(k + 1) - 1e-12);
    EXPECT_LE(frames[k], 0.01 * static_cast<double>(k + 1) + kStep + 1e-12);
  }
  robot.SetFrameHook(0.0, {});
  robot.SetBeforeStepHook({});
  ASSERT_TRUE(robot.Advance([&] { return robot.steps() >= 48; }, 1.0));
  EXPECT_EQ(frames.size(), 4u);
  EXPECT_EQ(before, 24);
}

TEST_F(SimRobotTest, PerceivesTheBlockAndTheBoxWhereTheyAre) {
  SimRobot robot(*scene_.world);
  LookDown(robot);
  const PerceptionResult seen = robot.Perceive();
  EXPECT_EQ(seen.details["status"], "ok") << seen.details.dump(2);
  ASSERT_EQ(seen.perception.objects.size(), 2u) << seen.details.dump(2);
  EXPECT_EQ(seen.details["objects"].size(), 2u);
  // Nearest first: the block, then the box; dims [short side, long side, height].
  EXPECT_NEAR(seen.perception.objects[0].dims[1], 0.05, 0.005);
  EXPECT_NEAR(seen.perception.objects[1].dims[1], 0.30, 0.005);
  // Against ground truth: the perceived block centre is the block's.
  const Eigen::Vector3d p_W = seen.X_WB * Eigen::Vector3d(seen.perception.objects[0].X_BL.translation());
  const std::optional<world::ObjectPose> truth = world::GetObjectPose(*scene_.world, robot.data(), "b1");
  ASSERT_TRUE(truth);
  EXPECT_LT((p_W - Eigen::Vector3d(truth->p_W[0], truth->p_W[1], truth->p_W[2])).norm(), 0.01);

  EXPECT_EQ(robot.perception_count(), 1);
  ASSERT_TRUE(robot.last_perception());
  EXPECT_EQ(robot.last_perception_labels(), (std::vector<std::string>{"", ""}));
  robot.LabelPerceivedObject(1, "bin");
  robot.LabelPerceivedObject(5, "nothing there");
  EXPECT_EQ(robot.last_perception_labels(), (std::vector<std::string>{"", "bin"}));
}

TEST_F(SimRobotTest, MoveArmReachesThePoseOrSaysWhyNot) {
  SimRobot robot(*scene_.world);
  control::Pose X_BT = robot.ToolPoseInBase(actions::Arm::kRight);
  X_BT.p.z() += 0.05;
  const SkillResult moved = robot.MoveArm(actions::Arm::kRight, X_BT, std::nullopt);
  ASSERT_TRUE(moved.ok) << moved.message << moved.details.dump(2);
  EXPECT_EQ(moved.details["ik"]["reachable"], true);
  EXPECT_EQ(moved.details["move"]["outcome"], "reached");
  EXPECT_LT((robot.ToolPoseInBase(actions::Arm::kRight).p - X_BT.p).norm(), 0.01);
  EXPECT_GT(robot.time(), 0.5);  // a move lasts at least 0.5 s

  const double before = robot.time();
  control::Pose far = X_BT;
  far.p = Eigen::Vector3d(2.0, 0.0, 1.0);
  const SkillResult missed = robot.MoveArm(actions::Arm::kRight, far, std::nullopt);
  EXPECT_FALSE(missed.ok);
  EXPECT_THAT(missed.message, StartsWith("no IK solution for the right arm: "));
  EXPECT_EQ(missed.details["ik"]["reachable"], false);
  EXPECT_FALSE(missed.details.contains("move"));
  EXPECT_EQ(robot.time(), before);  // no motion
}

TEST_F(SimRobotTest, AGripperClosingOnNothingReportsAnEmptyGrasp) {
  SimRobot robot(*scene_.world);
  EXPECT_EQ(robot.gripper_state(actions::Arm::kRight), actions::Gripper::kOpen);  // untucked: open hands
  const SkillResult closed = robot.SetGripper(actions::Arm::kRight, actions::Gripper::kClosed);
  EXPECT_TRUE(closed.ok);
  EXPECT_EQ(closed.details["grasp"]["outcome"], "empty") << closed.details.dump(2);
  EXPECT_EQ(robot.gripper_state(actions::Arm::kRight), actions::Gripper::kClosed);
  const SkillResult opened = robot.SetGripper(actions::Arm::kRight, actions::Gripper::kOpen);
  EXPECT_FALSE(opened.details.contains("grasp"));
  EXPECT_EQ(robot.gripper_state(actions::Arm::kRight), actions::Gripper::kOpen);
  EXPECT_GT(robot.GripperOf(actions::Arm::kRight).Gap(robot.data()), 0.05);
}

TEST(SimRobot, NeedsTheRobotInTheModel) {
  testing::Scene scene;
  scene.Compose(scenario::LoadScenario(testing::kBlocksInBox / "one_block.scenario.yaml"),
                /*with_robot=*/false);
  try {
    SimRobot robot(*scene.world);
    FAIL() << "a robot without a robot";
  } catch (const std::runtime_error& error) {
    EXPECT_THAT(error.what(), HasSubstr("the robot model has no head"));
  }
}

}  // namespace
}  // namespace roboflow::procedures
