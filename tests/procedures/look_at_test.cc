// look_at on the PR2: the head goes where it is told (within its limits)
// and the details say what was commanded and whether it settled.

#include "roboflow/procedures/look_at.h"

#include <gtest/gtest.h>

#include "sim_scene.h"

namespace roboflow::procedures {
namespace {

class LookAtTest : public ::testing::Test {
 protected:
  void SetUp() override { scene_.Load(testing::kBlocksInBox / "one_block.scenario.yaml"); }

  // Ground truth: a head joint's angle and range in the simulation.
  static double Angle(const SimRobot& robot, const char* joint) {
    const int id = mj_name2id(robot.model(), mjOBJ_JOINT, joint);
    EXPECT_GE(id, 0) << joint;
    return robot.data()->qpos[robot.model()->jnt_qposadr[id]];
  }
  static double Upper(const SimRobot& robot, const char* joint) {
    const int id = mj_name2id(robot.model(), mjOBJ_JOINT, joint);
    return robot.model()->jnt_range[2 * id + 1];
  }

  testing::Scene scene_;
};

TEST_F(LookAtTest, TurnsTheHeadThereAndIsDone) {
  SimRobot robot(*scene_.world);
  nlohmann::json details = nlohmann::json::object();
  EXPECT_EQ(LookAt(robot, 0.3, 0.9, details), "done");
  EXPECT_EQ(details["commanded"], nlohmann::json({0.3, 0.9}));
  EXPECT_EQ(details["clamped"], false);
  EXPECT_EQ(details["settled"], true) << details.dump();
  EXPECT_GT(details["duration"].get<double>(), 0.0);
  EXPECT_NEAR(Angle(robot, "head_pan_joint"), 0.3, 0.01);
  EXPECT_NEAR(Angle(robot, "head_tilt_joint"), 0.9, 0.01);
  EXPECT_GE(robot.time(), details["duration"].get<double>());
}

TEST_F(LookAtTest, ATiltPastTheLimitIsClampedToIt) {
  SimRobot robot(*scene_.world);
  nlohmann::json details = nlohmann::json::object();
  EXPECT_EQ(LookAt(robot, 0.0, 3.0, details), "done");
  const double limit = Upper(robot, "head_tilt_joint");
  EXPECT_EQ(details["clamped"], true);
  EXPECT_NEAR(details["commanded"][1].get<double>(), limit, 1e-6);
  EXPECT_NEAR(Angle(robot, "head_tilt_joint"), limit, 0.01);
}

}  // namespace
}  // namespace roboflow::procedures
