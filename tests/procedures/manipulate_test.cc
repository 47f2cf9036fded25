// manipulate's phases: the contents rules on perceived boxes (no
// simulation), then, on the one-block scene with the head looking down,
// finding the landmarks, solving the reach, and a grasp that closes on
// nothing.

#include "roboflow/procedures/manipulate.h"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim_scene.h"

namespace roboflow::procedures {
namespace {

using nlohmann::json;
using ::testing::StartsWith;

// An upright perceived box at p_B with yaw.
perception::PerceivedObject Box(std::array<double, 3> dims, Eigen::Vector3d p_B, double yaw = 0.0) {
  perception::PerceivedObject object;
  object.dims = dims;
  object.X_BL.translate(p_B);
  object.X_BL.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return object;
}

// The box `bin` of the scenarios (0.22 x 0.30 x 0.12) on a 0.74 m table,
// its long side along x.
const perception::PerceivedObject kBin = Box({0.22, 0.30, 0.12}, {0.75, -0.35, 0.80});

TEST(ContainerOf, ABlockInTheBoxIsItsContent) {
  const std::vector<perception::PerceivedObject> objects = {Box({0.05, 0.05, 0.05}, {0.80, -0.30, 0.77}),
                                                            kBin};
  EXPECT_EQ(ContainerOf(objects, 0), 1u);
  EXPECT_EQ(ContainerOf(objects, 1), std::nullopt);  // the larger one is in nothing
}

TEST(ContainerOf, ABlockOnTheTableOrOnTopOfTheBoxIsNot) {
  EXPECT_EQ(ContainerOf({Box({0.05, 0.05, 0.05}, {0.65, 0.05, 0.765}), kBin}, 0), std::nullopt);
  // Over the box, but its centre above the box's top (0.86): resting on it.
  EXPECT_EQ(ContainerOf({Box({0.05, 0.05, 0.05}, {0.75, -0.35, 0.885}), kBin}, 0), std::nullopt);
  // Within the long side's reach but outside the short one.
  EXPECT_EQ(ContainerOf({Box({0.05, 0.05, 0.05}, {0.75, -0.22, 0.77}), kBin}, 0), std::nullopt);
  EXPECT_EQ(ContainerOf({Box({0.05, 0.05, 0.05}, {0.89, -0.35, 0.77}), kBin}, 0), 1u);
}

TEST(ContainerOf, ASymmetricContainerOnlyHoldsItsInscribedSquare) {
  perception::PerceivedObject round = Box({0.20, 0.22, 0.12}, {0.75, 0.0, 0.80});
  round.symmetric = true;  // its frame has the base's yaw, not its sides'
  EXPECT_EQ(ContainerOf({Box({0.04, 0.04, 0.04}, {0.84, 0.0, 0.77}), round}, 0), 1u);
  EXPECT_EQ(ContainerOf({Box({0.04, 0.04, 0.04}, {0.855, 0.0, 0.77}), round}, 0), std::nullopt);
}

// A 6 x 6 frame: object 0 (a container, depth 1.0) fills it but for object
// 1 (its content, nearer at 0.9) in the middle; `intruder` pixels of a
// third, foreign object (nearer too) on the container's edge.
struct Frame {
  perception::Perception perception;
  render::DepthImage depth;
};
Frame ContainerFrame(int intruder) {
  Frame frame;
  frame.depth.width = frame.depth.height = 6;
  frame.depth.metres.assign(36, 1.0f);
  frame.perception.object_labels.assign(36, 0);
  for (int v = 2; v <= 3; ++v) {
    for (int u = 2; u <= 3; ++u) {
      frame.perception.object_labels[static_cast<size_t>(v * 6 + u)] = 1;
      frame.depth.metres[static_cast<size_t>(v * 6 + u)] = 0.9f;
    }
  }
  for (int k = 0; k < intruder; ++k) {
    frame.perception.object_labels[static_cast<size_t>(k)] = 2;
    frame.depth.metres[static_cast<size_t>(k)] = 0.5f;
  }
  frame.perception.objects = {Box({0.22, 0.30, 0.12}, {0.75, 0.0, 0.80}),
                              Box({0.05, 0.05, 0.05}, {0.75, 0.0, 0.77}),
                              Box({0.06, 0.06, 0.06}, {0.60, 0.3, 0.77})};
  return frame;
}

TEST(OccludedOnlyByContents, IgnoresTheContentsButNotOthers) {
  perception::ObjectParams params;  // 3 foreign pixels make an occlusion
  Frame only_contents = ContainerFrame(0);
  EXPECT_TRUE(OccludedOnlyByContents(only_contents.perception, only_contents.depth, 0, params));
  Frame one_more = ContainerFrame(1);  // one pixel of the intruder: borders 2 of the container's
  EXPECT_TRUE(OccludedOnlyByContents(one_more.perception, one_more.depth, 0, params));
  Frame occluded = ContainerFrame(3);
  EXPECT_FALSE(OccludedOnlyByContents(occluded.perception, occluded.depth, 0, params));
  // An object without contents is not "occluded only by its contents".
  EXPECT_FALSE(OccludedOnlyByContents(only_contents.perception, only_contents.depth, 2, params));
}

class ManipulateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_.Load(testing::kBlocksInBox / "one_block.scenario.yaml");
    robot_.emplace(*scene_.world);
    robot_->head().LookAt(robot_->data(), 0.0, 0.9);
    ASSERT_TRUE(robot_->Advance([&] { return robot_->head().Settled(robot_->data()); }, 3.0));
  }

  testing::Scene scene_;
  std::optional<SimRobot> robot_;
  const actions::Action action_ = testing::BlockToBox();
};

TEST_F(ManipulateTest, FindsTheBlockAndTheBoxWhereTheyAre) {
  json details = json::object();
  const std::optional<LandmarkFrames> frames = FindLandmarks(*robot_, action_, 0.075, details);
  ASSERT_TRUE(frames) << details.dump(2);
  ASSERT_EQ(frames->size(), 2u);
  // The base stands at the world's origin: base frame = world frame here.
  for (const char* name : {"b1", "bin"}) {
    const std::optional<world::ObjectPose> truth = world::GetObjectPose(*scene_.world, robot_->data(), name);
    ASSERT_TRUE(truth);
    const Eigen::Vector3d p_B = frames->at(name).translation();
    EXPECT_LT((p_B.head<2>() - Eigen::Vector2d(truth->p_W[0], truth->p_W[1])).norm(), 0.01) << name;
  }
  ASSERT_EQ(details["assignment"].size(), 2u);
  for (const json& match : details["assignment"]) EXPECT_TRUE(match["matched"].get<bool>()) << match;
  EXPECT_EQ(details["contained"], json::array());
  EXPECT_FALSE(details.contains("failed_check"));
  EXPECT_EQ(robot_->last_perception_labels(), (std::vector<std::string>{"b1", "bin"}));
}

TEST_F(ManipulateTest, ALandmarkNothingMatchesIsNotFound) {
  json details = json::object();
  // Perceived blocks are within a millimetre of their dims: 1 um is closer.
  EXPECT_FALSE(FindLandmarks(*robot_, action_, 1e-6, details));
  EXPECT_EQ(details["failed_check"], "landmarks_present");
  bool unmatched = false;
  for (const json& match : details["assignment"]) unmatched = unmatched || !match["matched"].get<bool>();
  EXPECT_TRUE(unmatched) << details["assignment"].dump(2);
}

TEST_F(ManipulateTest, EveryStepIsSolvedBeforeAnyMotion) {
  json details = json::object();
  const std::optional<LandmarkFrames> frames = FindLandmarks(*robot_, action_, 0.075, details);
  ASSERT_TRUE(frames);
  const double before = robot_->time();
  const ReachPlan plan = SolveReach(*robot_, action_, *frames, details);
  EXPECT_TRUE(plan.all_reachable) << details["ik"].dump(2);
  EXPECT_EQ(plan.first_unreachable, std::nullopt);
  ASSERT_EQ(details["ik"].size(), 6u);
  EXPECT_EQ(details["ik"][3]["frame"], "bin");
  EXPECT_EQ(robot_->time(), before);

  // The same steps relative to landmarks 3 m away: out of reach from the first.
  LandmarkFrames far = *frames;
  for (auto& [name, X_BL] : far) X_BL.translation() = Eigen::Vector3d(3.0, 0.0, 0.8);
  json far_details = json::object();
  const ReachPlan missed = SolveReach(*robot_, action_, far, far_details);
  EXPECT_FALSE(missed.all_reachable);
  EXPECT_EQ(missed.first_unreachable, 0u);
  EXPECT_EQ(far_details["failed_check"], "reachable");
  EXPECT_EQ(far_details["first_unreachable_step"], 1);
  EXPECT_THAT(far_details["reason"].get<std::string>(),
              StartsWith("step 1 (relative to b1) is out of the right arm's reach: the target at ["));
  EXPECT_GT(missed.X_BT[0].p.x(), 2.8);
  EXPECT_EQ(robot_->time(), before);
}

TEST_F(ManipulateTest, AGraspOnNothingFailsTheGraspCheck) {
  // One step: stay where the hand is and close, over nothing.
  actions::Action close_here;
  close_here.name = "close_here";
  actions::Step step;
  step.frame = std::string(actions::kBaseFrame);
  const control::Pose X_BT = robot_->ToolPoseInBase(actions::Arm::kRight);
  step.position = {X_BT.p.x(), X_BT.p.y(), X_BT.p.z()};
  step.orientation = {X_BT.q.w(), X_BT.q.x(), X_BT.q.y(), X_BT.q.z()};
  step.gripper = actions::Gripper::kClosed;
  close_here.steps.push_back(step);
  json details = json::object();
  const ReachPlan plan = SolveReach(*robot_, close_here, {}, details);
  ASSERT_TRUE(plan.all_reachable) << details.dump(2);
  EXPECT_EQ(RunSteps(*robot_, close_here, plan, details), "failure");
  EXPECT_EQ(details["failed_check"], "grasp");
  EXPECT_THAT(details["reason"].get<std::string>(),
              StartsWith("step 1: the gripper closed on nothing (gap "));
  ASSERT_EQ(details["moves"].size(), 1u);
  EXPECT_EQ(details["moves"][0]["outcome"], "reached");
  EXPECT_EQ(details["moves"][0]["grasp"]["outcome"], "empty");
}

TEST_F(ManipulateTest, AnEmptyCloseDemonstratedAsEmptyIsNoGrasp) {
  // The same close over nothing, demonstrated as closing on nothing (a
  // closed hand to push with): fine.
  actions::Action close_here;
  close_here.name = "close_here";
  actions::Step step;
  step.frame = std::string(actions::kBaseFrame);
  const control::Pose X_BT = robot_->ToolPoseInBase(actions::Arm::kRight);
  step.position = {X_BT.p.x(), X_BT.p.y(), X_BT.p.z()};
  step.orientation = {X_BT.q.w(), X_BT.q.x(), X_BT.q.y(), X_BT.q.z()};
  step.gripper = actions::Gripper::kClosed;
  step.grasp = actions::Grasp::kNone;
  close_here.steps.push_back(step);
  json details = json::object();
  const ReachPlan plan = SolveReach(*robot_, close_here, {}, details);
  ASSERT_TRUE(plan.all_reachable) << details.dump(2);
  EXPECT_EQ(RunSteps(*robot_, close_here, plan, details), "success") << details.dump(2);
  ASSERT_EQ(details["moves"].size(), 1u);
  EXPECT_EQ(details["moves"][0]["grasp"]["outcome"], "empty");
  EXPECT_EQ(details["moves"][0]["demonstrated_grasp"], "none");
}

TEST_F(ManipulateTest, AnEmptyDemonstratedCloseThatClosesOnTheBlockFails) {
  // The demonstrated approach and close on b1, but recorded as a close on
  // nothing: this close grasps the block, which the demonstration did not.
  actions::Action pinch = action_;
  pinch.steps.resize(2);
  pinch.steps[1].grasp = actions::Grasp::kNone;
  json details = json::object();
  EXPECT_EQ(Manipulate(*robot_, pinch, 0.075, details), "failure") << details.dump(2);
  EXPECT_EQ(details["failed_check"], "grasp");
  EXPECT_THAT(
      details["reason"].get<std::string>(),
      ::testing::MatchesRegex("step 2: the gripper closed on an object \\(gap 0\\.0[0-9]+ m\\), but the "
                              "demonstration closed on nothing \\(grasp: none\\)"));
  ASSERT_EQ(details["moves"].size(), 2u);
  EXPECT_EQ(details["moves"][0]["outcome"], "reached");
  EXPECT_EQ(details["moves"][1]["grasp"]["outcome"], "object");
  // The ground truth: the block is between the fingers.
  const std::optional<world::ObjectPose> b1 = world::GetObjectPose(*scene_.world, robot_->data(), "b1");
  ASSERT_TRUE(b1);
  const control::Pose X_WT = robot_->BasePose() * robot_->ToolPoseInBase(actions::Arm::kRight);
  EXPECT_LT((Eigen::Vector3d(b1->p_W[0], b1->p_W[1], b1->p_W[2]) - X_WT.p).norm(), 0.04);
}

TEST_F(ManipulateTest, ManipulateStopsAtTheFirstPhaseThatFails) {
  actions::Action big = action_;
  big.landmarks[0].dims = std::array<double, 3>{0.4, 0.5, 0.3};  // nothing that big on the table
  json details = json::object();
  EXPECT_EQ(Manipulate(*robot_, big, 0.075, details), "not_found");
  EXPECT_EQ(details["action"], "block_to_box");
  EXPECT_EQ(details["threshold"], 0.075);
  EXPECT_EQ(details["failed_check"], "landmarks_present");
  // The reason names the missing landmark and why, like any failed check.
  ASSERT_TRUE(details["reason"].is_string());
  EXPECT_THAT(details["reason"].get<std::string>(),
              ::testing::MatchesRegex("'b1' not found: no perceived object within 0.075 m of dims "
                                      "\\[0.400, 0.500, 0.300\\]: the closest, object [0-9]+ \\[.*\\], is "
                                      "0\\.[0-9]{3} m off"));
  EXPECT_EQ(details["assignment"][0]["reason"].get<std::string>(),
            details["reason"].get<std::string>().substr(std::string("'b1' not found: ").size()));
  EXPECT_FALSE(details.contains("ik"));
  EXPECT_FALSE(details.contains("moves"));
}

TEST_F(ManipulateTest, AGoalInsideTheTableHasNoCollisionFreePath) {
  // One step: the tool 3 cm into the table top under the block, pointing
  // down. IK solves it (it knows no furniture); no configuration that holds
  // the tool there keeps the hand out of the table.
  const std::optional<world::ObjectPose> b1 = world::GetObjectPose(*scene_.world, robot_->data(), "b1");
  ASSERT_TRUE(b1);
  actions::Action into_table;
  into_table.name = "into_table";
  actions::Step step;
  step.frame = std::string(actions::kBaseFrame);
  // The block is 5 cm tall: its centre is 2.5 cm above the table top.
  step.position = {b1->p_W[0] - 0.08, b1->p_W[1], b1->p_W[2] - 0.025 - 0.03};
  const Eigen::Quaterniond down(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
  step.orientation = {down.w(), down.x(), down.y(), down.z()};
  step.gripper = actions::Gripper::kOpen;
  into_table.steps.push_back(step);
  json details = json::object();
  const ReachPlan plan = SolveReach(*robot_, into_table, {}, details);
  ASSERT_TRUE(plan.all_reachable) << details["ik"].dump(2);
  const control::ArmJoints before = robot_->ArmJoints(actions::Arm::kRight);
  EXPECT_EQ(RunSteps(*robot_, into_table, plan, details), "unreachable") << details.dump(2);
  EXPECT_EQ(details["failed_check"], "collision_free");
  EXPECT_THAT(
      details["reason"].get<std::string>(),
      ::testing::MatchesRegex("step 1: no collision-free path for the right arm: the goal collides: "
                              "r_gripper_[a-z_]+ penetrates table_1 by 0\\.0[0-9]+ m, and none of 8 other "
                              "IK solutions is free"));
  ASSERT_EQ(details["moves"].size(), 1u);
  EXPECT_EQ(details["moves"][0]["path"]["status"], "goal_in_collision");
  EXPECT_EQ(details["moves"][0]["path"]["goal_alternative"], 0);
  // Nothing moved.
  EXPECT_EQ(robot_->ArmJoints(actions::Arm::kRight), before);
}

// The default suite's three_blocks: the straight approach to the first block
// pressed the right elbow onto table_1's near edge (docs/batch.md); planned
// around it, the block is grasped and put into the box.
TEST(ManipulatePlanned, TheFirstBlockOfThreeBlocksIsGraspedAroundTheTablesEdge) {
  testing::Scene scene;
  scene.Load(testing::kBlocksInBox / "three_blocks.scenario.yaml");
  SimRobot robot(*scene.world);
  robot.head().LookAt(robot.data(), 0.0, 0.9);
  ASSERT_TRUE(robot.Advance([&] { return robot.head().Settled(robot.data()); }, 3.0));
  json details = json::object();
  EXPECT_EQ(Manipulate(robot, testing::BlockToBox(), 0.075, details), "success") << details.dump(2);
  ASSERT_TRUE(details.contains("moves")) << details.dump(2);
  const json& moves = details["moves"];
  ASSERT_GE(moves.size(), 2u);
  // The approach collided with the table's edge on the straight path and
  // was planned around it.
  ASSERT_TRUE(moves[0].contains("path")) << moves[0].dump(2);
  EXPECT_EQ(moves[0]["path"]["status"], "planned");
  EXPECT_EQ(moves[0]["path"]["collision"]["other"], "table_1");
  EXPECT_EQ(moves[0]["outcome"], "reached");
  EXPECT_EQ(moves[1]["grasp"]["outcome"], "object");
  // Ground truth: one block ended inside the box (between its walls, below
  // their top), none on the floor.
  const std::optional<world::ObjectPose> bin = world::GetObjectPose(*scene.world, robot.data(), "bin");
  ASSERT_TRUE(bin);
  int inside = 0;
  for (const char* name : {"b1", "b2", "b3"}) {
    const std::optional<world::ObjectPose> block = world::GetObjectPose(*scene.world, robot.data(), name);
    ASSERT_TRUE(block);
    EXPECT_GT(block->p_W[2], 0.5) << name << " fell";
    const double dx = std::abs(block->p_W[0] - bin->p_W[0]), dy = std::abs(block->p_W[1] - bin->p_W[1]);
    if (dx < 0.11 && dy < 0.15 && block->p_W[2] < bin->p_W[2] + 0.06) ++inside;
  }
  EXPECT_EQ(inside, 1);
}

}  // namespace
}  // namespace roboflow::procedures
