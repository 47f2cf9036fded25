// The arms' position servos hold poses under the gravity-compensated step,
// and the standard poses are free of self-contact.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <Eigen/Core>

#include "pr2_test_util.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/core/paths.h"

namespace roboflow::model_test {
namespace {

class Pr2ArmHoldTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = core::LoadModelFromFile(core::ModelPath("pr2/pr2_scene.xml").string());
    data_ = core::MakeData(model_.get());
    right_ = FindArm(model_.get(), "r_");
    left_ = FindArm(model_.get(), "l_");
  }

  void ResetTo(const char* key, double torso_lift) {
    const int id = mj_name2id(model_.get(), mjOBJ_KEY, key);
    ASSERT_GE(id, 0) << key;
    mj_resetDataKeyframe(model_.get(), data_.get(), id);
    data_->qpos[model_->jnt_qposadr[mj_name2id(model_.get(), mjOBJ_JOINT, "torso_lift_joint")]] = torso_lift;
    data_->ctrl[mj_name2id(model_.get(), mjOBJ_ACTUATOR, "torso_lift_joint")] = torso_lift;
    mj_forward(model_.get(), data_.get());
  }

  // Largest displacement of either tool frame over `seconds`.
  double MaxToolDrift(double seconds, bool compensate) {
    const std::vector<int> dofs = compensate ? GravityCompensatedDofs(model_.get()) : std::vector<int>{};
    const Eigen::Vector3d right0 = SitePosition(data_.get(), right_.tool_site);
    const Eigen::Vector3d left0 = SitePosition(data_.get(), left_.tool_site);
    double drift = 0.0;
    const int steps = static_cast<int>(std::lround(seconds / model_->opt.timestep));
    for (int i = 0; i < steps; ++i) {
      StepCompensated(model_.get(), data_.get(), dofs);
      drift = std::max({drift, (SitePosition(data_.get(), right_.tool_site) - right0).norm(),
                        (SitePosition(data_.get(), left_.tool_site) - left0).norm()});
    }
    return drift;
  }

  core::ModelPtr model_;
  core::DataPtr data_;
  ArmIndex right_, left_;
};

TEST_F(Pr2ArmHoldTest, OutstretchedArmsHoldUnderGravityCompensation) {
  // Both arms straight out forward: the largest gravity torques the arms see.
  ResetTo("zero", 0.2);
  const double drift_mm = 1000.0 * MaxToolDrift(10.0, /*compensate=*/true);
  EXPECT_LT(drift_mm, 1.0);
  EXPECT_FALSE(core::DescribeDataWarnings(data_.get()).has_value());
  RecordProperty("outstretched_drift_10s_mm", fmt::format("{:.6f}", drift_mm));
  std::printf("[ measured ] outstretched arms, 10 s: max tool drift %.6f mm\n", drift_mm);
}

TEST_F(Pr2ArmHoldTest, WithoutCompensationTheOutstretchedArmsSag) {
  // The shoulder needs ~48 N m to hold an outstretched arm, its servo gives
  // 30: the real PR2 carries the arm on a spring counterbalance, the model
  // on the stepping loop's qfrc_bias. This is why the loop must apply it.
  ResetTo("zero", 0.2);
  EXPECT_GT(MaxToolDrift(0.5, /*compensate=*/false), 0.05);
}

TEST_F(Pr2ArmHoldTest, StandardPosesHaveNoContactsAndHold) {
  for (const char* key : {"zero", "tucked", "untucked"}) {
    SCOPED_TRACE(key);
    ResetTo(key, 0.0);
    EXPECT_EQ(data_->ncon, 0) << "self-contact or floor contact in the standard pose";
    EXPECT_LT(MaxToolDrift(1.0, /*compensate=*/true), 1e-3);
    EXPECT_EQ(data_->ncon, 0);
  }
}

}  // namespace
}  // namespace roboflow::model_test
