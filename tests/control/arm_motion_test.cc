#include "roboflow/control/arm_motion.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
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

// The hand's error when every joint is up to `slack` rad off `goal`, the
// signs chosen so that the errors add up at the tool (what a forearm resting
// on something, pressing each joint a little, can do).
ArmJoints OffInTheWorstDirection(IkSolver& ik, const mjData* data, const ArmJoints& goal, double slack) {
  const Eigen::Vector3d p_goal = ik.ForwardKinematics(data, goal).p;
  std::array<Eigen::Vector3d, kArmDofs> moved;
  size_t largest = 0;
  for (size_t i = 0; i < kArmDofs; ++i) {
    ArmJoints q = goal;
    q[i] += slack;
    moved[i] = ik.ForwardKinematics(data, q).p - p_goal;
    if (moved[i].norm() > moved[largest].norm()) largest = i;
  }
  const Eigen::Vector3d direction = moved[largest].normalized();
  ArmJoints off = goal;
  for (size_t i = 0; i < kArmDofs; ++i) off[i] += moved[i].dot(direction) >= 0.0 ? slack : -slack;
  return off;
}

TEST_F(Pr2ArmMotion, JointsWithinToleranceWithTheHandFiveCentimetresShortAreNotReached) {
  SetUpWith("");
  std::mt19937_64 rng(17);
  // Far out in front, the hand level: long lever arms, as for the far block.
  const Pose X_BaseTool = At(0.85, -0.2, 0.85);
  const IkResult ik = ik_->SolveInBase(data_.get(), X_BaseTool, std::nullopt, rng);
  ASSERT_TRUE(ik.success);
  const Pose X_WTool_target = ik_->ForwardKinematics(data_.get(), ik.joints);
  // The arm is sent to joints each 0.029 rad off the IK solution: it ends
  // there, every joint within the old 0.03 rad of the solution, the hand
  // centimetres from the target.
  const ArmJoints off = OffInTheWorstDirection(*ik_, data_.get(), ik.joints, 0.029);
  const double hand_short = (ik_->ForwardKinematics(data_.get(), off).p - X_WTool_target.p).norm();
  std::printf("hand %.4f m from the target with every joint 0.029 rad off\n", hand_short);
  ASSERT_GT(hand_short, 0.05);
  const double planned = arm_->MoveTo(data_.get(), off, 1.0, X_WTool_target);
  ASSERT_EQ(RunMove(planned).outcome, RunOutcome::kConditionMet);
  const MotionReport& report = *arm_->report();
  for (size_t i = 0; i < kArmDofs; ++i) EXPECT_LE(std::abs(report.final_joints[i] - ik.joints[i]), 0.03) << i;
  EXPECT_EQ(report.outcome, MotionOutcome::kObstructed);
  EXPECT_EQ(report.cause, ObstructionCause::kMissedTarget);
  EXPECT_NEAR(report.tool_position_error, hand_short, 0.01);
  EXPECT_TRUE(report.contacts.empty());
  EXPECT_THAT(DescribeObstruction(report), ::testing::StartsWith("the tool stopped 0.0"));
  // Ground truth agrees: the tool site in the simulation is as far off.
  mj_forward(model_.get(), data_.get());
  EXPECT_GT((SitePose(data_.get(), robot_.arm(Arm::kRight).tool_site).p - X_WTool_target.p).norm(), 0.05);

  // The same joints with their own pose as the target: reached.
  const double again = arm_->MoveTo(data_.get(), off, 0.5);
  RunMove(again);
  EXPECT_EQ(arm_->report()->outcome, MotionOutcome::kReached);
  EXPECT_LT(arm_->report()->tool_position_error, 0.01);
}

TEST_F(Pr2ArmMotion, ABaseShovedDuringTheMoveLeavesTheToolOffItsTarget) {
  SetUpWith("");
  std::mt19937_64 rng(17);
  const IkResult ik = ik_->SolveInBase(data_.get(), At(0.65, -0.2, 0.85, kPointingDown), std::nullopt, rng);
  ASSERT_TRUE(ik.success);
  const Pose X_WTool_target = ik_->ForwardKinematics(data_.get(), ik.joints);
  const double planned = arm_->MoveTo(data_.get(), ik.joints, 1.0, X_WTool_target);
  // 15 mm back, as the table's edge pushed the base in blocks_in_box:
  // odometry (the base joints) sees it; the arm's joints do not.
  stepper_->RunFor(0.3);
  data_->qpos[robot_.base_joints[0].qpos] -= 0.015;
  ASSERT_EQ(RunMove(planned).outcome, RunOutcome::kConditionMet);
  const MotionReport& report = *arm_->report();
  EXPECT_LE(report.worst_error, MotionOptions{}.joint_tolerance);
  EXPECT_EQ(report.outcome, MotionOutcome::kObstructed);
  EXPECT_EQ(report.cause, ObstructionCause::kMissedTarget);
  EXPECT_NEAR(report.tool_position_error, 0.015, 0.005);
}

// The forearm-on-the-table case of blocks_in_box seeds 1 and 2: the arm
// reaches out low with its forearm rising from the elbow, over a table whose
// near edge is under the forearm, 3 cm above the forearm's axis there.
TEST_F(Pr2ArmMotion, AForearmOnTheTablesEdgeIsObstructedAndTheContactNamed) {
  // Elbow low, forearm rising 0.8 rad, the gripper level.
  const ArmJoints goal = {0.0, 1.0, 0.0, -1.8, 0.0, -0.8, 0.0};
  SetUpWith("");
  const ArmLayout& right = robot_.arm(Arm::kRight);
  for (size_t i = 0; i < kArmDofs; ++i) data_->qpos[right.joints[i].qpos] = goal[i];
  mj_kinematics(model_.get(), data_.get());
  const int forearm_body = mj_name2id(model_.get(), mjOBJ_BODY, "r_forearm_link");
  const int wrist_body = mj_name2id(model_.get(), mjOBJ_BODY, "r_wrist_flex_link");
  const Eigen::Map<const Eigen::Vector3d> p_elbow(data_->xpos + 3 * forearm_body);
  const Eigen::Map<const Eigen::Vector3d> p_wrist(data_->xpos + 3 * wrist_body);
  const Eigen::Vector3d p_edge = 0.5 * (p_elbow + p_wrist);
  const Pose X_WTool_free = SitePose(data_.get(), right.tool_site);
  const double top = p_edge.z() + 0.03;
  ASSERT_GT(X_WTool_free.p.z(), top + 0.04) << "the hand must be above the table";
  const double far_end = p_edge.x() + 0.6;
  const std::string table = "<body name=\"table\" pos=\"" + std::to_string(0.5 * (p_edge.x() + far_end)) +
                            " " + std::to_string(p_edge.y()) + " " + std::to_string(0.5 * top) +
                            "\"><geom name=\"table_top\" type=\"box\" size=\"" +
                            std::to_string(0.5 * (far_end - p_edge.x())) + " 0.4 " +
                            std::to_string(0.5 * top) + "\"/></body>";

  SetUpWith(table);
  const double planned = arm_->MoveTo(data_.get(), goal, 1.0);
  ASSERT_EQ(RunMove(planned).outcome, RunOutcome::kConditionMet);
  const MotionReport& report = *arm_->report();
  for (const ArmContact& contact : report.contacts)
    std::printf("contact: %s - %s %.1f N\n", contact.link.c_str(), contact.other.c_str(), contact.force);
  std::printf("%s\n", DescribeObstruction(report).c_str());
  EXPECT_EQ(report.outcome, MotionOutcome::kObstructed);
  EXPECT_EQ(report.cause, ObstructionCause::kContact);
  ASSERT_FALSE(report.contacts.empty());
  EXPECT_EQ(report.contacts[0].link, "r_forearm_link");
  EXPECT_EQ(report.contacts[0].other, "table");
  EXPECT_GE(report.contacts[0].force, MotionOptions{}.contact_force);
  EXPECT_THAT(DescribeObstruction(report), ::testing::StartsWith("r_forearm_link touches table ("));
}
}  // namespace
}  // namespace roboflow::control
