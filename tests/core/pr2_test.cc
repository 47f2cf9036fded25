#include "roboflow/core/pr2.h"

#include <gtest/gtest.h>

#include <string>

#include "roboflow/core/mujoco.h"
#include "roboflow/core/paths.h"

namespace roboflow::core::pr2 {
namespace {

// The table is what every file reader checks user input against, the model
// is what the simulated robot obeys: they must state the same ranges.
class Pr2TableTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = LoadModelFromFile(ModelPath("pr2/pr2.xml").string()).release(); }
  static void TearDownTestSuite() {
    mj_deleteModel(model_);
    model_ = nullptr;
  }

  // Checks one joint's range and its position actuator's ctrlrange.
  static void ExpectMatchesModel(const std::string& joint_name, const JointRange& range) {
    SCOPED_TRACE(joint_name);
    const int joint = mj_name2id(model_, mjOBJ_JOINT, joint_name.c_str());
    ASSERT_GE(joint, 0) << "no such joint in pr2.xml";
    EXPECT_EQ(model_->jnt_limited[joint] != 0, range.limited);
    if (range.limited) {
      EXPECT_DOUBLE_EQ(model_->jnt_range[2 * joint], range.lower);
      EXPECT_DOUBLE_EQ(model_->jnt_range[2 * joint + 1], range.upper);
    }
    const int actuator = mj_name2id(model_, mjOBJ_ACTUATOR, joint_name.c_str());
    ASSERT_GE(actuator, 0) << "no actuator of that name";
    EXPECT_EQ(model_->actuator_ctrllimited[actuator] != 0, range.limited);
    if (range.limited) {
      EXPECT_DOUBLE_EQ(model_->actuator_ctrlrange[2 * actuator], range.lower);
      EXPECT_DOUBLE_EQ(model_->actuator_ctrlrange[2 * actuator + 1], range.upper);
    }
  }

  static mjModel* model_;
};
mjModel* Pr2TableTest::model_ = nullptr;

TEST_F(Pr2TableTest, TorsoAndHeadRangesAreTheModels) {
  ExpectMatchesModel(std::string(kTorsoLift.joint), kTorsoLift);
  ExpectMatchesModel(std::string(kHeadPan.joint), kHeadPan);
  ExpectMatchesModel(std::string(kHeadTilt.joint), kHeadTilt);
}

TEST_F(Pr2TableTest, ArmRangesAreTheModelsInArmJointsOrder) {
  for (const Arm arm : kArms) {
    for (int i = 0; i < kArmDofs; ++i) {
      const JointRange& range = ArmRanges(arm)[i];
      EXPECT_EQ(range.joint, kArmJointSuffixes[i]);
      ExpectMatchesModel(std::string(ArmPrefix(arm)) + std::string(range.joint), range);
    }
  }
}

TEST(Pr2VocabularyTest, NamesRoundTrip) {
  for (const Arm arm : kArms) EXPECT_EQ(ArmFromName(ArmName(arm)), arm);
  for (const Gripper gripper : {Gripper::kOpen, Gripper::kClosed}) {
    EXPECT_EQ(GripperFromName(GripperName(gripper)), gripper);
  }
  EXPECT_EQ(ArmName(Arm::kRight), "right");
  EXPECT_EQ(ArmPrefix(Arm::kLeft), "l_");
  EXPECT_EQ(ArmFromName("Right"), std::nullopt);
  EXPECT_EQ(GripperFromName("shut"), std::nullopt);
}

TEST(Pr2VocabularyTest, ContainsIsInclusiveAndContinuousJointsTakeAnyAngle) {
  EXPECT_TRUE(kHeadTilt.Contains(-0.471238));
  EXPECT_TRUE(kHeadTilt.Contains(-0.4711));  // a four-digit tilt inside the range
  EXPECT_FALSE(kHeadTilt.Contains(-0.4713));
  EXPECT_TRUE(kRightArmRanges[4].Contains(100.0));  // forearm roll
}

}  // namespace
}  // namespace roboflow::core::pr2
