#include "roboflow/control/head.h"

#include <cmath>

#include <gtest/gtest.h>

#include "pr2_fixture.h"

namespace roboflow::control {
namespace {

class Pr2Head : public fixtures::Pr2Test {
 protected:
  void SetUp() override {
    SetUpScene("", 0.1);
    head_ = std::make_unique<HeadController>(model_.get(), *robot_.head);
    stepper_->AddController(head_.get());
  }

  RunResult Settle(const HeadCommand& command) {
    return stepper_->RunUntil([&] { return head_->Settled(data_.get()); }, command.duration + 2.0);
  }

  double Pan() const { return data_->qpos[robot_.head->pan.qpos]; }
  double Tilt() const { return data_->qpos[robot_.head->tilt.qpos]; }

  std::unique_ptr<HeadController> head_;
};

TEST_F(Pr2Head, ReachesPanAndTiltAndSettles) {
  const HeadCommand command = head_->LookAt(data_.get(), 0.4, 0.9);
  EXPECT_FALSE(command.clamped);
  EXPECT_DOUBLE_EQ(command.pan, 0.4);
  EXPECT_DOUBLE_EQ(command.tilt, 0.9);
  EXPECT_FALSE(head_->Settled(data_.get()));
  ASSERT_EQ(Settle(command).outcome, RunOutcome::kConditionMet);
  EXPECT_NEAR(Pan(), 0.4, 0.01);
  EXPECT_NEAR(Tilt(), 0.9, 0.01);
  // And it stays there.
  stepper_->RunFor(1.0);
  EXPECT_NEAR(Pan(), 0.4, 0.01);
  EXPECT_NEAR(Tilt(), 0.9, 0.01);
}

TEST_F(Pr2Head, ClampsTargetsOutsideThePr2LimitsAndSaysSo) {
  const HeadCommand command = head_->LookAt(data_.get(), -4.0, -1.0);
  EXPECT_TRUE(command.clamped);
  EXPECT_DOUBLE_EQ(command.pan, -3.007);
  EXPECT_DOUBLE_EQ(command.tilt, -0.471238);
  ASSERT_EQ(Settle(command).outcome, RunOutcome::kConditionMet);
  EXPECT_NEAR(Pan(), -3.007, 0.01);
  EXPECT_NEAR(Tilt(), -0.471238, 0.01);
}

TEST_F(Pr2Head, CameraPoseFollowsTheHead) {
  stepper_->Step();
  const Pose X_WC_level = HeadCameraPose(data_.get(), *robot_.head);
  // Looking forward (+x in world), along the camera's -z.
  const Eigen::Vector3d forward_level = X_WC_level.q * Eigen::Vector3d(0, 0, -1);
  EXPECT_GT(forward_level.x(), 0.99);
  // The Kinect sits 1.46 m above the floor at torso 0 (fact table), + 0.1 lift.
  EXPECT_NEAR(X_WC_level.p.z(), 1.464078 + 0.1, 0.01);

  Settle(head_->LookAt(data_.get(), 0.5, 0.8));
  const Pose X_WC = HeadCameraPose(data_.get(), *robot_.head);
  const Eigen::Vector3d forward = X_WC.q * Eigen::Vector3d(0, 0, -1);
  // Pitched down by the tilt and turned left by the pan.
  EXPECT_NEAR(std::asin(-forward.z()), 0.8, 0.02);
  EXPECT_NEAR(std::atan2(forward.y(), forward.x()), 0.5, 0.02);
  // It is the camera the renderer uses: the pose of the model's camera.
  const int camera = mj_name2id(model_.get(), mjOBJ_CAMERA, "head_camera");
  EXPECT_EQ(X_WC.p, Eigen::Vector3d(data_->cam_xpos[3 * camera], data_->cam_xpos[3 * camera + 1],
                                    data_->cam_xpos[3 * camera + 2]));
}

}  // namespace
}  // namespace roboflow::control
