#include "roboflow/control/gripper.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "pr2_fixture.h"
#include "roboflow/control/arm_motion.h"
#include "roboflow/control/ik.h"

namespace roboflow::control {
namespace {

// A table (top at z = 0.70) and, optionally, a 5 cm, 100 g block on it in
// front of the right gripper.
std::string TableScene(bool with_block) {
  std::string xml = R"(
    <body name="table" pos="0.8 0 0.35">
      <geom name="table_top" type="box" size="0.3 0.6 0.35"/>
    </body>)";
  if (with_block) {
    xml += R"(
    <body name="block" pos="0.65 -0.2 0.725">
      <freejoint/>
      <geom name="block" type="box" size="0.025 0.025 0.025" mass="0.1"/>
    </body>)";
  }
  return xml;
}

const Eigen::Quaterniond kPointingDown(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()));

class Pr2Gripper : public fixtures::Pr2Test {
 protected:
  void SetUpWith(bool with_block) {
    SetUpScene(TableScene(with_block), 0.1);
    arm_ = std::make_unique<ArmController>(model_.get(), robot_.arm(Arm::kRight));
    gripper_ = std::make_unique<GripperController>(model_.get(), robot_.gripper(Arm::kRight));
    ik_ = std::make_unique<IkSolver>(model_.get(), robot_.arm(Arm::kRight));
    stepper_->AddController(arm_.get());
    stepper_->AddController(gripper_.get());
    arm_->Hold(data_.get());
    block_ = mj_name2id(model_.get(), mjOBJ_BODY, "block");
  }

  // Moves the tool (pointing down) to p_WTool and waits for the move to end.
  void MoveTool(const Eigen::Vector3d& p_WTool) {
    const Pose X_WTool{p_WTool, kPointingDown};
    std::mt19937_64 rng(5);
    const IkResult ik = ik_->SolveWorld(data_.get(), X_WTool, std::nullopt, rng);
    ASSERT_TRUE(ik.success);
    const Pose X_WNow =
        ik_->ForwardKinematics(data_.get(), ReadArmJoints(data_.get(), robot_.arm(Arm::kRight)));
    const double planned = arm_->MoveTo(data_.get(), ik.joints, MoveDuration(X_WNow, X_WTool));
    stepper_->RunUntil([&] { return !arm_->moving(); }, planned + 2.0);
    ASSERT_TRUE(arm_->report().has_value());
    ASSERT_EQ(arm_->report()->outcome, MotionOutcome::kReached);
  }

  void CloseAndSettle(double force = 0.0) {
    gripper_->Close(data_.get(), force);
    EXPECT_TRUE(gripper_->busy());
    ASSERT_EQ(stepper_->RunUntil([&] { return !gripper_->busy(); }, 3.0).outcome, RunOutcome::kConditionMet);
    ASSERT_TRUE(gripper_->grasp().has_value());
  }

  double BlockZ() const { return data_->xpos[3 * block_ + 2]; }

  std::unique_ptr<ArmController> arm_;
  std::unique_ptr<GripperController> gripper_;
  std::unique_ptr<IkSolver> ik_;
  int block_ = -1;
};

TEST_F(Pr2Gripper, ClosesOnABlockAndReportsAnObject) {
  SetUpWith(true);
  MoveTool({0.65, -0.2, 0.85});
  MoveTool({0.65, -0.2, 0.73});
  CloseAndSettle();
  const GraspReport& grasp = *gripper_->grasp();
  EXPECT_EQ(grasp.outcome, GraspOutcome::kObject);
  EXPECT_TRUE(grasp.stopped_early);
  EXPECT_NEAR(grasp.gap, 0.05, 0.003);  // the block's width
  EXPECT_TRUE(grasp.contacts.both());
  const int block_geom = mj_name2id(model_.get(), mjOBJ_GEOM, "block");
  EXPECT_EQ(grasp.contacts.touched_geoms[0], std::vector<int>{block_geom});
  EXPECT_EQ(grasp.contacts.touched_geoms[1], std::vector<int>{block_geom});
  EXPECT_FALSE(grasp.timed_out);
  EXPECT_LT(grasp.time_taken, 1.0);
  EXPECT_TRUE(gripper_->holding());

  // Friction alone carries it: lift 20 cm and hold for 2 s.
  const double z_grasped = BlockZ();
  MoveTool({0.65, -0.2, 0.95});
  stepper_->RunFor(2.0);
  EXPECT_NEAR(BlockZ() - z_grasped, 0.22, 0.01);
  EXPECT_TRUE(gripper_->holding());
  EXPECT_FALSE(gripper_->slip().has_value());
}

TEST_F(Pr2Gripper, ClosingOnNothingReportsEmpty) {
  SetUpWith(false);
  MoveTool({0.65, -0.2, 0.80});
  CloseAndSettle();
  const GraspReport& grasp = *gripper_->grasp();
  EXPECT_EQ(grasp.outcome, GraspOutcome::kEmpty);
  EXPECT_FALSE(grasp.stopped_early);
  EXPECT_LT(grasp.gap, 0.004);
  EXPECT_FALSE(grasp.contacts.touching[0]);
  EXPECT_FALSE(grasp.contacts.touching[1]);
  EXPECT_FALSE(gripper_->holding());
}

TEST_F(Pr2Gripper, DetectsSlipWhenTheBlockIsPulledOut) {
  SetUpWith(true);
  MoveTool({0.65, -0.2, 0.85});
  MoveTool({0.65, -0.2, 0.73});
  CloseAndSettle(20.0);
  ASSERT_EQ(gripper_->grasp()->outcome, GraspOutcome::kObject);
  MoveTool({0.65, -0.2, 0.95});
  ASSERT_TRUE(gripper_->holding());
  // Pull it down out of the fingers, harder than 2 pads x 20 N x friction 1.
  const double pulled_at = data_->time;
  data_->xfrc_applied[6 * block_ + 2] = -100.0;
  stepper_->RunUntil([&] { return gripper_->slip().has_value(); }, 1.0);
  data_->xfrc_applied[6 * block_ + 2] = 0.0;
  ASSERT_TRUE(gripper_->slip().has_value());
  EXPECT_FALSE(gripper_->holding());
  EXPECT_LT(gripper_->slip()->time - pulled_at, 0.3);
  std::printf("slip: %s after %.3f s (value %.4f)\n",
              std::string(SlipReasonName(gripper_->slip()->reason)).c_str(),
              gripper_->slip()->time - pulled_at, gripper_->slip()->value);
}

TEST_F(Pr2Gripper, SqueezesNoHarderThanTheForceLimit) {
  SetUpWith(true);
  MoveTool({0.65, -0.2, 0.85});
  MoveTool({0.65, -0.2, 0.73});
  CloseAndSettle(8.0);
  ASSERT_EQ(gripper_->grasp()->outcome, GraspOutcome::kObject);
  stepper_->RunFor(0.2);
  const int actuator = robot_.gripper(Arm::kRight).actuator;
  EXPECT_LE(std::abs(data_->actuator_force[actuator]), 8.0 + 1e-6);
  EXPECT_GT(std::abs(data_->actuator_force[actuator]), 6.0);
}

TEST_F(Pr2Gripper, OpensAgainAndForgetsTheGrasp) {
  SetUpWith(false);
  CloseAndSettle();
  gripper_->Open(data_.get());
  EXPECT_FALSE(gripper_->grasp().has_value());
  stepper_->RunUntil([&] { return !gripper_->busy(); }, 3.0);
  EXPECT_NEAR(gripper_->Gap(data_.get()), robot_.gripper(Arm::kRight).max_gap, 0.002);
}

}  // namespace
}  // namespace roboflow::control
