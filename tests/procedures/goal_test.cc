// Ground-truth goal checks on a composed world without the robot (fast):
// objects are put where a check should pass or fail by setting their free
// joints, as a test may.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/procedures/goal.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

namespace roboflow::procedures {
namespace {

using ::testing::HasSubstr;

constexpr const char* kScenario = R"(roboflow_scenario: 1
name: goals
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
    - {type: cabinet, name: cabinet, pos: [0.0, 1.5], yaw: -1.5708, size: [0.5, 0.45, 0.75], drawers: 1}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.1], size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b2, surface: table_1, at: [0.1, 0.2], size: [0.05, 0.05, 0.05], color: green}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
goal:
  - {inside: [b1, bin]}
  - {resting_on: [b1, table_1]}
  - {not_present: [b1, table_1]}
  - {stacked: [b2, b1]}
  - {resting_on: [b1, bin]}
  - {drawer: cabinet.drawer_1, state: closed}
  - {drawer: cabinet.drawer_1, state: open}
)";

class GoalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario::ScenarioLoadResult loaded = scenario::ParseScenario(kScenario, "goals.scenario.yaml");
    ASSERT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
    scenario_ = std::move(*loaded.scenario);
    world::ComposeOptions options;
    options.include_robot = false;
    world::ComposeResult composed = world::ComposeWorld(scenario_, options);
    ASSERT_TRUE(composed.world) << composed.diagnostics.FormatAll();
    world_ = std::move(composed.world);
    data_ = core::MakeData(world_->model.get());
    world::ResetToInitialState(*world_, data_.get());
  }

  // Puts an object's bounding-box centre at p_W, upright.
  void Put(const std::string& name, double x, double y, double z) {
    const world::ObjectEntry* entry = world_->index.FindObject(name);
    ASSERT_NE(entry, nullptr);
    double* q = data_->qpos + entry->qpos_adr;
    q[0] = x, q[1] = y, q[2] = z, q[3] = 1, q[4] = 0, q[5] = 0, q[6] = 0;
    mj_forward(world_->model.get(), data_.get());
  }

  std::vector<bool> Passes() {
    const GoalReport report = EvaluateGoal(*world_, data_.get(), scenario_);
    std::vector<bool> passes;
    for (const GoalCheckResult& check : report.checks) passes.push_back(check.pass);
    last_ = report;
    return passes;
  }

  scenario::Scenario scenario_;
  std::optional<world::ComposedWorld> world_;
  core::DataPtr data_;
  GoalReport last_;
};

TEST_F(GoalTest, BlocksWhereTheScenarioPutThem) {
  // inside, resting_on table, not_present, stacked, resting_on bin, closed, open
  EXPECT_EQ(Passes(), (std::vector<bool>{false, true, false, false, false, true, false}));
  EXPECT_TRUE(last_.has_goal);
  EXPECT_FALSE(last_.pass);
  EXPECT_EQ(last_.checks[0].check, "inside [b1, bin]");
  EXPECT_THAT(last_.checks[0].reason, HasSubstr("b1's centre is at"));
  EXPECT_EQ(last_.checks[5].check, "drawer cabinet.drawer_1 closed");
  EXPECT_EQ(last_.checks[5].reason, "cabinet.drawer_1 is open by 0.000 m");
}

TEST_F(GoalTest, ABlockInTheBoxIsInsideAndNoLongerOnTheTable) {
  const world::ObjectEntry* bin = world_->index.FindObject("bin");
  const double floor = bin->p_W[2] - 0.06 + bin->geometry.inner_floor;
  Put("b1", bin->p_W[0] + 0.03, bin->p_W[1] - 0.05, floor + 0.025);
  EXPECT_EQ(Passes(), (std::vector<bool>{true, false, true, false, true, true, false}));
  EXPECT_EQ(last_.checks[1].reason, "b1 is inside bin");
  // Outside the interior by a centimetre along y: not inside any more.
  Put("b1", bin->p_W[0], bin->p_W[1] + bin->geometry.interior[1] / 2 + 0.01, floor + 0.025);
  EXPECT_FALSE(Passes()[0]);
}

TEST_F(GoalTest, StackedNeedsTheTopRestingOnTheBottom) {
  const world::ObjectEntry* b1 = world_->index.FindObject("b1");
  Put("b2", b1->p_W[0] + 0.01, b1->p_W[1], b1->p_W[2] + 0.05);
  EXPECT_TRUE(Passes()[3]);
  Put("b2", b1->p_W[0] + 0.01, b1->p_W[1], b1->p_W[2] + 0.05 + 0.03);  // 3 cm above: floating, not stacked
  EXPECT_FALSE(Passes()[3]);
  Put("b2", b1->p_W[0] + 0.04, b1->p_W[1], b1->p_W[2] + 0.05);  // beside it
  EXPECT_FALSE(Passes()[3]);
}

TEST_F(GoalTest, DrawerOpensBeyondTwoCentimetres) {
  const world::DrawerEntry* drawer = world_->index.FindDrawer("cabinet.drawer_1");
  ASSERT_NE(drawer, nullptr);
  data_->qpos[drawer->qpos_adr] = 0.019;
  mj_forward(world_->model.get(), data_.get());
  EXPECT_TRUE(Passes()[5]);
  data_->qpos[drawer->qpos_adr] = 0.021;
  mj_forward(world_->model.get(), data_.get());
  EXPECT_EQ(Passes()[6], true);
  EXPECT_EQ(last_.checks[6].reason, "cabinet.drawer_1 is open by 0.021 m");
}

TEST_F(GoalTest, NoGoalIsNoVerdict) {
  scenario_.goal.clear();
  const GoalReport report = EvaluateGoal(*world_, data_.get(), scenario_);
  EXPECT_FALSE(report.has_goal);
  EXPECT_TRUE(report.checks.empty());
}

}  // namespace
}  // namespace roboflow::procedures
