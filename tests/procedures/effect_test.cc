// manipulate's effect postcondition (verify: true) on the one-block scene
// with the head looking down: the check on rendered perception after the
// world put the block somewhere (MoveObject, no arm motion), each outcome
// confirmed against the ground truth of the scenario's goal `inside [b1,
// bin]`; and one replay of the demonstrated put with verify.

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/perception/matching.h"
#include "roboflow/procedures/goal.h"
#include "roboflow/procedures/manipulate.h"
#include "roboflow/world/changes.h"
#include "sim_scene.h"

namespace roboflow::procedures {
namespace {

using nlohmann::json;
using ::testing::MatchesRegex;
using ::testing::StartsWith;

// The box's centre on table_1 (one_block.scenario.yaml: at [0.0, -0.35]).
const std::array<double, 2> kBinAt = {0.0, -0.35};

class EffectTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_.Load(testing::kBlocksInBox / "one_block.scenario.yaml");
    robot_.emplace(*scene_.world);
    robot_->head().LookAt(robot_->data(), 0.0, 0.9);
    ASSERT_TRUE(robot_->Advance([&] { return robot_->head().Settled(robot_->data()); }, 3.0));
    // The landmarks as phase 1 finds them, before anything moved.
    json details = json::object();
    std::optional<LandmarkFrames> frames = FindLandmarks(*robot_, action_, action_.similarity, details);
    ASSERT_TRUE(frames) << details.dump(2);
    before_ = *frames;
    ASSERT_TRUE(action_.effect) << "block_to_box.action.yaml has the recorded effect";
  }

  // The world (not the robot) puts b1 at `at` on table_1, into the box when
  // the box stands there; then it settles.
  void PutBlock(std::array<double, 2> at, double yaw = 0.3) {
    const world::ChangeResult moved =
        world::MoveObject(*scene_.world, robot_->data(), "b1", scenario::OnSurface{"table_1", at, {}}, yaw);
    ASSERT_TRUE(moved.ok()) << moved.message;
    mj_forward(robot_->model(), robot_->data());
    const double until = robot_->time() + 0.5;
    robot_->Advance([&] { return robot_->time() >= until; }, 1.0);
  }

  // Where on table_1 the world must put b1 for it to rest where the
  // demonstration left it relative to the box (the box's frame as phase 1
  // perceived it), moved by offset_W in world x-y.
  std::array<double, 2> DemonstratedAt(std::array<double, 2> offset_W = {0.0, 0.0}) const {
    const Eigen::Vector3d p_LO(action_.effect->position[0], action_.effect->position[1],
                               action_.effect->position[2]);
    const Eigen::Vector3d p_W = robot_->BasePose().p + robot_->BasePose().q * (before_.at("bin") * p_LO);
    const auto bin = world::GetObjectPose(*scene_.world, robot_->data(), "bin");
    return {kBinAt[0] + (p_W.x() - bin->p_W[0]) + offset_W[0],
            kBinAt[1] + (p_W.y() - bin->p_W[1]) + offset_W[1]};
  }

  // Ground truth: the scenario's goal, inside [b1, bin].
  bool BlockInBox() const { return EvaluateGoal(*scene_.world, robot_->data(), scene_.scenario).pass; }
  // Ground truth: b1's centre in the box's frame (the box stands unturned).
  Eigen::Vector3d TrueBlockInBin() const {
    const auto b1 = world::GetObjectPose(*scene_.world, robot_->data(), "b1");
    const auto bin = world::GetObjectPose(*scene_.world, robot_->data(), "bin");
    return Eigen::Vector3d(b1->p_W[0] - bin->p_W[0], b1->p_W[1] - bin->p_W[1], b1->p_W[2] - bin->p_W[2]);
  }

  testing::Scene scene_;
  std::optional<SimRobot> robot_;
  actions::Action action_ = [] {
    actions::Action action = testing::BlockToBox();
    action.verify = true;
    return action;
  }();
  LandmarkFrames before_;
};

// Perception's accuracy for a block in the box, which the 3 cm tolerance
// is measured against: at the box's centre and near its four corners (where
// the walls hide part of the block from the head camera), the perceived
// centre relative to the perceived box is within 1.5 cm of the truth
// (measured: 3 mm at the centre and the far corners, 11 and 13 mm at the two
// corners nearest the robot, whose wall hides the block's near side).
TEST_F(EffectTest, PerceptionPutsABlockInTheBoxWithinOneAndAHalfCentimetres) {
  double worst = 0.0;
  for (const std::array<double, 2>& offset :
       {std::array<double, 2>{0.0, 0.0}, {0.06, 0.09}, {-0.06, -0.09}, {0.06, -0.09}, {-0.06, 0.09}}) {
    PutBlock({kBinAt[0] + offset[0], kBinAt[1] + offset[1]});
    ASSERT_TRUE(BlockInBox());
    const PerceptionResult seen = robot_->Perceive();
    const EffectSighting sighting =
        SightEffect(seen.perception, action_, *action_.effect, action_.similarity, before_.at("bin"));
    ASSERT_TRUE(sighting.target_found);
    ASSERT_TRUE(sighting.object) << seen.details.dump(2);
    // The truth in the perceived box's axes (x along its longer side, away
    // from the robot): the block's offset from the box's true centre.
    const Eigen::Vector3d p_LO_true = sighting.X_BL.linear().transpose() * TrueBlockInBin();
    const double error = (sighting.p_LO - p_LO_true).norm();
    EXPECT_LT(error, 0.015) << "at offset [" << offset[0] << ", " << offset[1] << "]: perceived "
                            << sighting.p_LO.transpose() << ", true " << p_LO_true.transpose();
    // The moved object is also alike in dims, well within the threshold.
    EXPECT_LT(
        perception::Dissimilarity(seen.perception.objects[*sighting.object].dims, *action_.landmarks[0].dims),
        0.04);
    worst = std::max(worst, error);
  }
  RecordProperty("worst_error_mm", static_cast<int>(std::lround(worst * 1000)));
}

TEST_F(EffectTest, ABlockWhereTheDemonstrationLeftItPasses) {
  PutBlock(DemonstratedAt());
  ASSERT_TRUE(BlockInBox());
  json details = json::object();
  EXPECT_EQ(CheckEffect(*robot_, action_, action_.similarity, before_, details), "success")
      << details.dump(2);
  EXPECT_FALSE(details.contains("failed_check"));
  EXPECT_LT(details["effect"]["distance"].get<double>(), 0.012);
  EXPECT_EQ(details["effect"]["object"], "b1");
  EXPECT_EQ(details["effect"]["relative_to"], "bin");
  EXPECT_EQ(robot_->last_perception_labels()[details["effect"]["moved_object"].get<size_t>()], "b1");
}

TEST_F(EffectTest, ANearMissInTheBoxWithinTheToleranceStillPasses) {
  // 2.5 cm off the demonstrated spot, towards the box's far wall: in the box.
  PutBlock(DemonstratedAt({0.025, 0.0}));
  ASSERT_TRUE(BlockInBox());
  json details = json::object();
  EXPECT_EQ(CheckEffect(*robot_, action_, action_.similarity, before_, details), "success")
      << details.dump(2);
  EXPECT_GT(details["effect"]["distance"].get<double>(), 0.015);
  EXPECT_LE(details["effect"]["distance"].get<double>(), actions::kEffectTolerance);
}

TEST_F(EffectTest, ABlockInTheBoxBeyondTheToleranceFails) {
  // In the box, but 4.5 cm off the demonstrated spot. Inside is the goal's
  // business; the effect is where the demonstration put it.
  PutBlock(DemonstratedAt({-0.045, 0.0}));
  ASSERT_TRUE(BlockInBox());
  json details = json::object();
  EXPECT_EQ(CheckEffect(*robot_, action_, action_.similarity, before_, details), "failure");
  EXPECT_EQ(details["failed_check"], "effect");
  EXPECT_GT(details["effect"]["distance"].get<double>(), actions::kEffectTolerance);
}

TEST_F(EffectTest, ABlockBesideTheBoxFailsTheEffectCheck) {
  // Fell beside the box, on the table: 23 cm from the box's centre.
  PutBlock({kBinAt[0], kBinAt[1] + 0.23});
  ASSERT_LT(TrueBlockInBin().head<2>().norm(), 0.25);
  ASSERT_FALSE(BlockInBox());
  json details = json::object();
  EXPECT_EQ(CheckEffect(*robot_, action_, action_.similarity, before_, details), "failure");
  EXPECT_EQ(details["failed_check"], "effect");
  EXPECT_THAT(details["reason"].get<std::string>(),
              MatchesRegex("effect: 'b1' is 0\\.2[0-9]+ m from where the demonstration left it relative to "
                           "'bin' \\(tolerance 0\\.03 m\\): perceived at \\[.*\\], demonstrated \\[.*\\] in "
                           "bin's frame"));
  EXPECT_GT(details["effect"]["distance"].get<double>(), 0.15);
}

TEST_F(EffectTest, AMissingMovedObjectFailsTheEffectCheck) {
  // Nothing like b1 anywhere: the action's b1 is 10 cm, the block 5 cm.
  actions::Action big = action_;
  big.landmarks[0].dims = std::array<double, 3>{0.1, 0.1, 0.1};
  PutBlock({kBinAt[0], kBinAt[1]});
  json details = json::object();
  EXPECT_EQ(CheckEffect(*robot_, big, big.similarity, before_, details), "failure");
  EXPECT_EQ(details["failed_check"], "effect");
  EXPECT_EQ(details["reason"],
            "effect: no perceived object is like 'b1' (dims within 0.075 m) after the steps");
}

// One replay of the demonstrated put (block_to_box with verify) on the
// one-block scene: the block lands in the box where the demonstration's
// did, and the truth agrees.
TEST_F(EffectTest, TheDemonstratedPutPassesVerify) {
  json details = json::object();
  EXPECT_EQ(Manipulate(*robot_, action_, action_.similarity, details), "success") << details.dump(2);
  EXPECT_TRUE(details["failed_check"].is_null());
  ASSERT_TRUE(details.contains("effect"));
  EXPECT_LE(details["effect"]["distance"].get<double>(), actions::kEffectTolerance);
  EXPECT_TRUE(BlockInBox());
  RecordProperty("replay_distance_mm",
                 static_cast<int>(std::lround(details["effect"]["distance"].get<double>() * 1000)));
}

// A tall block (4 x 4 x 12 cm) put upright into the box passes at the spot
// where it stood; tipped over at the same spot it fails: lying, its dims
// [0.04, 0.12, 0.04] are not alike [0.04, 0.04, 0.12] within the threshold
// (dissimilarity 0.11 m). The truth: its own z axis is horizontal.
TEST(EffectTipped, ATippedObjectIsNotAlikeAndFailsTheEffectCheck) {
  testing::Scene scene;
  scene.Parse(R"(roboflow_scenario: 1
name: tall_block
robot: {base: [0.0, 0.0, 0.0], torso: 0.2, arms: untucked}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: p1, surface: table_1, at: [-0.1, 0.05], size: [0.04, 0.04, 0.12], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
)");
  SimRobot robot(*scene.world);
  robot.head().LookAt(robot.data(), 0.0, 0.9);
  ASSERT_TRUE(robot.Advance([&] { return robot.head().Settled(robot.data()); }, 3.0));
  actions::Action action;
  action.name = "pillar_to_box";
  action.verify = true;
  action.landmarks = {{"p1", std::array<double, 3>{0.04, 0.04, 0.12}, std::nullopt, {}},
                      {"bin", std::array<double, 3>{0.22, 0.30, 0.12}, std::nullopt, {}}};
  json details = json::object();
  const std::optional<LandmarkFrames> before = FindLandmarks(robot, action, action.similarity, details);
  ASSERT_TRUE(before) << details.dump(2);
  auto settle = [&] {
    mj_forward(robot.model(), robot.data());
    const double until = robot.time() + 0.5;
    robot.Advance([&] { return robot.time() >= until; }, 1.0);
  };
  ASSERT_TRUE(
      world::MoveObject(*scene.world, robot.data(), "p1", scenario::OnSurface{"table_1", kBinAt, {}}, 0.0)
          .ok());
  settle();
  // Where it stands upright in the box is where "the demonstration" left it.
  actions::Effect effect;
  effect.object = "p1";
  effect.relative_to = "bin";
  const PerceptionResult upright = robot.Perceive();
  const EffectSighting seen = SightEffect(upright.perception, action, effect, action.similarity,
                                          before->at("bin"), before->at("bin").translation());
  ASSERT_TRUE(seen.object) << upright.details.dump(2);
  effect.position = {seen.p_LO.x(), seen.p_LO.y(), seen.p_LO.z()};
  action.effect = effect;
  json passed = json::object();
  EXPECT_EQ(CheckEffect(robot, action, action.similarity, *before, passed), "success") << passed.dump(2);

  // Tipped over about the world's x axis, lying on the box's floor.
  const world::ObjectEntry* p1 = scene.world->index.FindObject("p1");
  ASSERT_NE(p1, nullptr);
  double* qpos = robot.data()->qpos + p1->qpos_adr;
  qpos[2] -= 0.04 - 0.002;
  qpos[3] = std::sqrt(0.5);
  qpos[4] = std::sqrt(0.5);
  qpos[5] = qpos[6] = 0.0;
  settle();
  const auto truth = world::GetObjectPose(*scene.world, robot.data(), "p1");
  const Eigen::Quaterniond q_W(truth->q_W[0], truth->q_W[1], truth->q_W[2], truth->q_W[3]);
  ASSERT_LT(std::abs((q_W * Eigen::Vector3d::UnitZ()).z()), 0.2);  // lying
  json failed = json::object();
  EXPECT_EQ(CheckEffect(robot, action, action.similarity, *before, failed), "failure");
  EXPECT_EQ(failed["failed_check"], "effect");
  EXPECT_EQ(failed["reason"],
            "effect: no perceived object is like 'p1' (dims within 0.075 m) after the steps");
}

// A push's effect (docs/procedures.md "manipulate", step 5): the drawer's
// marker 7, no landmark of the action, relative to the marker card m3 on
// the cabinet's top, where "the demonstration" left it: shut. The world
// (a set_drawer change, no arm) leaves the drawer at several openings; the
// check's verdict is confirmed against the goal `drawer: closed` (ground
// truth, 2 cm): shut and 5 mm open pass both; 2.5 cm open (the issue's
// unfinished push) and fully open fail both.
TEST(EffectOfAPush, TheDrawersMarkerMustEndWhereThePushLeftIt) {
  testing::Scene scene;
  scene.Parse(R"(roboflow_scenario: 1
name: push_effect
robot: {base: [0.0, 0.0, 0.0], torso: 0.1, arms: untucked}
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [1.05, 0.0], yaw: 3.14159265, size: [0.5, 0.45, 0.75], drawers: 2}
  objects:
    - {type: marker, name: m7, id: 7, size: 0.06, attach: cabinet.drawer_1}
    - {type: marker, name: m3, id: 3, size: 0.06, surface: cabinet, at: [0.1, -0.1]}
goal:
  - {drawer: cabinet.drawer_1, state: closed}
)");
  SimRobot robot(*scene.world);
  robot.head().LookAt(robot.data(), 0.0, 0.75);
  ASSERT_TRUE(robot.Advance([&] { return robot.head().Settled(robot.data()); }, 3.0));
  actions::Action action;
  action.name = "push_drawer";
  action.verify = true;
  action.landmarks = {{"m3", std::nullopt, 3, {}}};
  json details = json::object();
  const std::optional<LandmarkFrames> before = FindLandmarks(robot, action, action.similarity, details);
  ASSERT_TRUE(before) << details.dump(2);
  auto open_to = [&](double opening) {
    ASSERT_TRUE(world::SetDrawerOpening(*scene.world, robot.data(), "cabinet.drawer_1", opening).ok());
    mj_forward(robot.model(), robot.data());
  };
  open_to(0.0);
  actions::Effect effect;
  effect.object_marker = 7;
  effect.relative_to = "m3";
  const PerceptionResult shut = robot.Perceive();
  const EffectSighting seen = SightEffect(shut.perception, action, effect, action.similarity,
                                          before->at("m3"), Eigen::Vector3d(0.8, 0, 0.6));
  ASSERT_TRUE(seen.object) << shut.details.dump(2);
  EXPECT_TRUE(seen.object_is_marker);
  effect.position = {seen.p_LO.x(), seen.p_LO.y(), seen.p_LO.z()};
  action.effect = effect;
  EXPECT_EQ(EffectTolerance(action, effect), actions::kMarkerEffectTolerance);
  auto closed = [&] { return EvaluateGoal(*scene.world, robot.data(), scene.scenario).pass; };

  for (const double opening : {0.0, 0.005}) {
    open_to(opening);
    json d = json::object();
    EXPECT_EQ(CheckEffect(robot, action, action.similarity, *before, d), "success") << opening << d.dump(2);
    EXPECT_TRUE(closed()) << opening;
    EXPECT_LT(std::abs(d["effect"]["distance"].get<double>() - opening), 0.003) << opening;
    EXPECT_EQ(d["effect"]["object"], json({{"marker", 7}}));
    EXPECT_TRUE(d["effect"].contains("moved_marker"));
  }
  open_to(0.025);
  json short_push = json::object();
  EXPECT_EQ(CheckEffect(robot, action, action.similarity, *before, short_push), "failure");
  EXPECT_FALSE(closed());
  EXPECT_EQ(short_push["failed_check"], "effect");
  EXPECT_THAT(
      short_push["reason"].get<std::string>(),
      MatchesRegex("effect: marker 7 is 0\\.02[0-9] m from where the demonstration left it relative to "
                   "'m3' \\(tolerance 0\\.01 m\\): .* in m3's frame"));
  open_to(0.3);
  json wide_open = json::object();
  EXPECT_EQ(CheckEffect(robot, action, action.similarity, *before, wide_open), "failure");
  EXPECT_FALSE(closed());
  EXPECT_EQ(wide_open["failed_check"], "effect");
}

// A push relative to the pushed object itself: the effect is where the block
// ended in its own frame at the start (`relative_to` = `object`). Pushed
// as far as "the demonstration" did: success; not moved at all (a push that
// missed): failure. Ground truth: the block's true displacement.
TEST(EffectOfAPush, AnObjectPushedRelativeToItselfMustHaveMovedWithTheHand) {
  testing::Scene scene;
  scene.Parse(R"(roboflow_scenario: 1
name: push_block
robot: {base: [0.0, 0.0, 0.0], torso: 0.2, arms: untucked}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.15], size: [0.05, 0.05, 0.05], color: red}
)");
  SimRobot robot(*scene.world);
  robot.head().LookAt(robot.data(), 0.0, 0.9);
  ASSERT_TRUE(robot.Advance([&] { return robot.head().Settled(robot.data()); }, 3.0));
  actions::Action action;
  action.name = "push_block";
  action.verify = true;
  action.landmarks = {{"b1", std::array<double, 3>{0.05, 0.05, 0.05}, std::nullopt, {}}};
  json details = json::object();
  const std::optional<LandmarkFrames> before = FindLandmarks(robot, action, action.similarity, details);
  ASSERT_TRUE(before) << details.dump(2);
  const auto start = *world::GetObjectPose(*scene.world, robot.data(), "b1");
  // "The demonstration" pushed it 14 cm towards the robot's right (-y).
  actions::Effect effect;
  effect.object = "b1";
  effect.relative_to = "b1";
  const Eigen::Vector3d pushed_B(0.0, -0.14, 0.0);
  const Eigen::Vector3d p_LO = before->at("b1").inverse() * (before->at("b1").translation() + pushed_B);
  effect.position = {p_LO.x(), p_LO.y(), p_LO.z()};
  action.effect = effect;
  ASSERT_TRUE(effect.relative_to_start());

  json missed = json::object();
  EXPECT_EQ(CheckEffect(robot, action, action.similarity, *before, missed), "failure");
  EXPECT_EQ(missed["failed_check"], "effect");
  EXPECT_THAT(
      missed["reason"].get<std::string>(),
      MatchesRegex("effect: 'b1' is 0\\.1[0-9][0-9] m from where the demonstration left it relative to "
                   "where 'b1' stood when the action began \\(tolerance 0\\.03 m\\): .* in b1's frame "
                   "at the start"));
  EXPECT_FALSE(missed["effect"].contains("target_object"));

  ASSERT_TRUE(world::MoveObject(*scene.world, robot.data(), "b1",
                                scenario::OnSurface{"table_1", {-0.1, 0.15 - 0.14}, {}}, 0.0)
                  .ok());
  mj_forward(robot.model(), robot.data());
  const double until = robot.time() + 0.5;
  robot.Advance([&] { return robot.time() >= until; }, 1.0);
  const auto end = *world::GetObjectPose(*scene.world, robot.data(), "b1");
  ASSERT_NEAR(start.p_W[1] - end.p_W[1], 0.14, 0.002);  // ground truth: pushed 14 cm
  json pushed = json::object();
  EXPECT_EQ(CheckEffect(robot, action, action.similarity, *before, pushed), "success") << pushed.dump(2);
  EXPECT_LE(pushed["effect"]["distance"].get<double>(), 0.01);
}

}  // namespace
}  // namespace roboflow::procedures
