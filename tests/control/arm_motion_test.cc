#include "roboflow/control/arm_motion.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "pr2_fixture.h"
#include "roboflow/control/ik.h"

namespace roboflow::control {
namespace {

Pose At(double x, double y, double z, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  return Pose{Eigen::Vector3d(x, y, z), q};
}

TEST(MoveDuration, FollowsTheActionsTimingRule) {
  // d = |Δp| = 0.3 m -> 1.5 s.
  EXPECT_DOUBLE_EQ(MoveDuration(At(0, 0, 0), At(0.3, 0, 0)), 1.5);
  // Short moves last at least 0.5 s.
  EXPECT_DOUBLE_EQ(MoveDuration(At(0, 0, 0), At(0.05, 0, 0)), 0.5);
  EXPECT_DOUBLE_EQ(MoveDuration(At(0, 0, 0), At(0, 0, 0)), 0.5);
  // A half turn in place: |q0·q1| = 0, d = 0.2 -> 1 s.
  const Eigen::Quaterniond half_turn(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(MoveDuration(At(0, 0, 0), At(0, 0, 0, half_turn)), 1.0, 1e-12);
  // The sign of a quaternion does not matter.
  Eigen::Quaterniond negated = half_turn;
  negated.coeffs() = -negated.coeffs();
  EXPECT_NEAR(MoveDuration(At(0, 0, 0, half_turn), At(0, 0, 0, negated)), 0.5, 1e-12);
  // The larger of the two terms counts.
  EXPECT_NEAR(MoveDuration(At(0, 0, 0), At(0.25, 0, 0, half_turn)), 1.25, 1e-12);
}

TEST(JointTrajectory, StartsAndEndsAtRestOnItsEndpoints) {
  JointTrajectory trajectory;
  trajectory.start = {0, 0, 0, 0, 0, 0, 0};
  trajectory.goal = {1, -1, 0.5, 0, 2, 0, -2};
  trajectory.start_time = 3.0;
  trajectory.duration = 2.0;
  EXPECT_EQ(trajectory.At(2.0), trajectory.start);
  EXPECT_EQ(trajectory.At(3.0), trajectory.start);
  EXPECT_EQ(trajectory.At(5.0), trajectory.goal);
  EXPECT_EQ(trajectory.At(9.0), trajectory.goal);
  EXPECT_DOUBLE_EQ(trajectory.At(4.0)[0], 0.5);
  // Zero velocity at the ends.
  EXPECT_NEAR(trajectory.At(3.001)[0], 0.0, 1e-5);
  EXPECT_NEAR(trajectory.At(4.999)[0], 1.0, 1e-5);
}

class Pr2ArmMotion : public fixtures::Pr2Test {
 protected:
  void SetUpWith(std::string_view world_extra) {
    SetUpScene(world_extra, 0.1);
    arm_ = std::make_unique<ArmController>(model_.get(), robot_.arm(Arm::kRight));
    ik_ = std::make_unique<IkSolver>(model_.get(), robot_.arm(Arm::kRight));
    stepper_->AddController(arm_.get());
    arm_->Hold(data_.get());
  }

  Pose ToolInBase() {
    return ik_->BasePose(data_.get()).Inverse() *
           ik_->ForwardKinematics(data_.get(), ReadArmJoints(data_.get(), robot_.arm(Arm::kRight)));
  }

  // Solves IK for X_BaseTool and moves there with actions.md timing; returns
  // the planned duration.
  double MoveToPose(const Pose& X_BaseTool) {
    std::mt19937_64 rng(17);
    const IkResult ik = ik_->SolveInBase(data_.get(), X_BaseTool, std::nullopt, rng);
    EXPECT_TRUE(ik.success);
    return arm_->MoveTo(data_.get(), ik.joints, MoveDuration(ToolInBase(), X_BaseTool));
  }

  RunResult RunMove(double planned) {
    return stepper_->RunUntil([&] { return !arm_->moving(); }, planned + 2.0);
  }

  std::unique_ptr<ArmController> arm_;
  std::unique_ptr<IkSolver> ik_;
};

const Eigen::Quaterniond kPointingDown(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()));

TEST_F(Pr2ArmMotion, FreeMotionsReachTheirTargetsWithinTolerance) {
  SetUpWith("");
  for (const Pose& X_BaseTool :
       {At(0.65, -0.2, 0.85, kPointingDown), At(0.55, -0.45, 1.05), At(0.7, -0.1, 0.75, kPointingDown)}) {
    const double planned = MoveToPose(X_BaseTool);
    ASSERT_EQ(RunMove(planned).outcome, RunOutcome::kConditionMet);
    ASSERT_TRUE(arm_->report().has_value());
    const MotionReport& report = *arm_->report();
    EXPECT_EQ(report.outcome, MotionOutcome::kReached)
        << report.worst_joint_name << " " << report.worst_error;
    EXPECT_LE(report.worst_error, MotionOptions{}.joint_tolerance);
    EXPECT_GE(report.planned_duration, report.requested_duration);
    EXPECT_GE(report.time_taken, report.planned_duration);
    EXPECT_LE(report.time_taken, report.planned_duration + 0.2);
    // Where the tool really is (ground truth, from the model's kinematics).
    EXPECT_LT((ToolInBase().p - X_BaseTool.p).norm(), 0.01);
    EXPECT_LT(RotationAngle(ToolInBase().q, X_BaseTool.q), 0.05);
  }
}

TEST_F(Pr2ArmMotion, KeepsTheActionTimingWhenTheJointsCanFollowIt) {
  SetUpWith("");
  MoveToPose(At(0.65, -0.2, 0.85, kPointingDown));
  RunMove(10.0);
  // 10 cm straight down: the joints move little, the spec's 0.1 / 0.2 =
  // 0.5 s stands (plus the sub-millimetre the arm is off its last target).
  const double planned = MoveToPose(At(0.65, -0.2, 0.75, kPointingDown));
  EXPECT_NEAR(planned, 0.5, 0.005);
  RunMove(planned);
  EXPECT_EQ(arm_->report()->outcome, MotionOutcome::kReached);
  EXPECT_DOUBLE_EQ(arm_->report()->requested_duration, planned);
  EXPECT_DOUBLE_EQ(arm_->report()->planned_duration, planned);
}

TEST_F(Pr2ArmMotion, StretchesMovesTheServosCannotFollowInTheActionTime) {
  SetUpWith("");
  // 1.2 rad of shoulder lift in 0.5 s: more than the servo can drive
  // against the joint's damping (forcerange / damping = 0.75 rad/s).
  ArmJoints goal = ReadArmJoints(data_.get(), robot_.arm(Arm::kRight));
  goal[1] -= 1.2;
  const double planned = arm_->MoveTo(data_.get(), goal, 0.5);
  EXPECT_GT(planned, 0.5);
  EXPECT_DOUBLE_EQ(planned,
                   arm_->FeasibleDuration(ReadArmJoints(data_.get(), robot_.arm(Arm::kRight)), goal));
  RunMove(planned);
  EXPECT_EQ(arm_->report()->outcome, MotionOutcome::kReached);
}

TEST_F(Pr2ArmMotion, RefusesGoalsThatAreNotNumbers) {
  SetUpWith("");
  ArmJoints goal = ReadArmJoints(data_.get(), robot_.arm(Arm::kRight));
  goal[3] = std::numeric_limits<double>::quiet_NaN();
  try {
    arm_->MoveTo(data_.get(), goal, 1.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "arm goal for 'r_elbow_flex_joint' is not a number");
  }
  EXPECT_FALSE(arm_->moving());
}

// A table whose top (z = 0.74) is in the way of a move down to z = 0.5.
constexpr std::string_view kTable = R"(
    <body name="table" pos="0.8 0 0.37">
      <geom name="table_top" type="box" size="0.3 0.6 0.37"/>
    </body>)";

TEST_F(Pr2ArmMotion, AnArmDrivenIntoATableIsObstructedAndStopsPushing) {
  SetUpWith(kTable);
  const int table = mj_name2id(model_.get(), mjOBJ_GEOM, "table_top");
  auto table_force = [&] {
    double total = 0.0;
    for (int c = 0; c < data_->ncon; ++c) {
      if (data_->contact[c].geom1 != table && data_->contact[c].geom2 != table) continue;
      mjtNum force[6];
      mj_contactForce(model_.get(), data_.get(), c, force);
      total += force[0];
    }
    return total;
  };
  const double above = MoveToPose(At(0.65, -0.2, 0.95, kPointingDown));
  RunMove(above);
  ASSERT_EQ(arm_->report()->outcome, MotionOutcome::kReached);

  const double planned = MoveToPose(At(0.65, -0.2, 0.50, kPointingDown));
  const double start = data_->time;
  double first_contact = -1.0;
  double peak_force = 0.0;
  stepper_->RunUntil(
      [&] {
        const double force = table_force();
        if (force > 0.0 && first_contact < 0.0) first_contact = data_->time;
        peak_force = std::max(peak_force, force);
        return !arm_->moving();
      },
      planned + 2.0);
  ASSERT_TRUE(arm_->report().has_value());
  const MotionReport& report = *arm_->report();
  ASSERT_GT(first_contact, 0.0) << "the arm never touched the table";
  const double detected = start + report.time_taken;
  std::printf(
      "obstruction: contact %.3f s into the move, reported %.3f s after it (%s, error %.3f rad), peak %.1f "
      "N\n",
      first_contact - start, detected - first_contact, report.worst_joint_name.c_str(), report.worst_error,
      peak_force);
  EXPECT_EQ(report.outcome, MotionOutcome::kObstructed);
  EXPECT_LE(detected - first_contact, 1.5);
  EXPECT_GT(report.worst_error, MotionOptions{}.joint_tolerance);
  EXPECT_FALSE(report.worst_joint_name.empty());
  // It holds where it stopped instead of pressing on towards the goal.
  EXPECT_EQ(arm_->command(), report.final_joints);
  stepper_->RunFor(1.0);
  const double resting_force = table_force();
  EXPECT_LT(resting_force, 0.5 * peak_force) << resting_force << " N vs peak " << peak_force << " N";
  const ArmJoints now = ReadArmJoints(data_.get(), robot_.arm(Arm::kRight));
  for (size_t i = 0; i < kArmDofs; ++i) EXPECT_NEAR(now[i], report.final_joints[i], 0.05);
}

}  // namespace
}  // namespace roboflow::control
