// Ground-truth goal checks on a composed world without the robot (fast):
// objects are put where a check should pass or fail by setting their free
// joints, as a test may.

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Core>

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
  // Pushed shut, a drawer rests a fraction of a millimetre past its (soft)
  // stop: shut, and said so without a minus sign.
  data_->qpos[drawer->qpos_adr] = -0.0003;
  mj_forward(world_->model.get(), data_.get());
  EXPECT_TRUE(Passes()[5]);
  EXPECT_EQ(last_.checks[5].reason, "cabinet.drawer_1 is open by 0.000 m");
}

TEST_F(GoalTest, NoGoalIsNoVerdict) {
  scenario_.goal.clear();
  const GoalReport report = EvaluateGoal(*world_, data_.get(), scenario_);
  EXPECT_FALSE(report.has_goal);
  EXPECT_TRUE(report.checks.empty());
}

// Cups and blocks for the checks of issue "checks that pass for the wrong
// world": tipped cups, stacks in any order, objects on the floor, holding.
constexpr const char* kCupScenario = R"(roboflow_scenario: 1
name: cup_goals
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: cup, name: c1, surface: table_1, at: [-0.1, -0.3], radius: 0.04, height: 0.10, color: white}
    - {type: cup, name: c2, surface: table_1, at: [-0.1, 0.0], radius: 0.04, height: 0.10, color: orange}
    - {type: cup, name: c3, surface: table_1, at: [-0.1, 0.3], radius: 0.04, height: 0.10, color: red}
    - {type: block, name: b1, surface: table_1, at: [0.15, 0.4], size: [0.05, 0.05, 0.05], color: blue}
    - {type: block, name: b2, surface: table_1, at: [0.15, -0.4], size: [0.05, 0.05, 0.05], color: green}
goal:
  - {stacked: [c2, c3]}
  - {stacked: [c3, c2]}
  - {stack: [c1, c2, c3]}
  - {upright: c2}
  - {not_present: [b1, table_1]}
  - {not_present: [b1, table_1], allow_floor: true}
  - {on_floor: b1}
  - {held: b1}
)";

// A scenario's world composed for its goal checks, with or without the
// robot, at its initial state; Check(i) evaluates the goal now.
class ScenarioGoalTest : public ::testing::Test {
 protected:
  void Compose(const char* text, const char* file, bool include_robot) {
    scenario::ScenarioLoadResult loaded = scenario::ParseScenario(text, file);
    ASSERT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
    scenario_ = std::move(*loaded.scenario);
    world::ComposeOptions options;
    options.include_robot = include_robot;
    world::ComposeResult composed = world::ComposeWorld(scenario_, options);
    ASSERT_TRUE(composed.world) << composed.diagnostics.FormatAll();
    world_ = std::move(composed.world);
    data_ = core::MakeData(world_->model.get());
    world::ResetToInitialState(*world_, data_.get());
  }
  const GoalCheckResult& Check(size_t i) {
    last_ = EvaluateGoal(*world_, data_.get(), scenario_);
    return last_.checks.at(i);
  }

  scenario::Scenario scenario_;
  std::optional<world::ComposedWorld> world_;
  core::DataPtr data_;
  GoalReport last_;
};

class CupGoalTest : public ScenarioGoalTest {
 protected:
  void Compose(bool include_robot) {
    ScenarioGoalTest::Compose(kCupScenario, "cup_goals.scenario.yaml", include_robot);
  }
  void SetUp() override { Compose(false); }

  // Puts an object's bounding-box centre at p_W, turned by `tilt_rad` about
  // the world's x axis (a cup tipped over sideways at pi/2).
  void Put(const std::string& name, const Eigen::Vector3d& p_W, double tilt_rad = 0.0) {
    const world::ObjectEntry* entry = world_->index.FindObject(name);
    ASSERT_NE(entry, nullptr);
    double* q = data_->qpos + entry->qpos_adr;
    q[0] = p_W.x(), q[1] = p_W.y(), q[2] = p_W.z();
    q[3] = std::cos(tilt_rad / 2), q[4] = std::sin(tilt_rad / 2), q[5] = 0, q[6] = 0;
    mj_forward(world_->model.get(), data_.get());
  }
  Eigen::Vector3d Start(const std::string& name) {
    const world::ObjectEntry* entry = world_->index.FindObject(name);
    return {entry->p_W[0], entry->p_W[1], entry->p_W[2]};
  }
};

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kTableTop = 0.74;
constexpr double kCupRadius = 0.04;

TEST_F(CupGoalTest, TippedCupsSideBySideAreNotStackedEitherWay) {
  // Both lying on the table, touching: before the fix both orders passed.
  const Eigen::Vector3d lying(0.65, 0.0, kTableTop + kCupRadius);
  Put("c3", lying, kHalfPi);
  Put("c2", lying + Eigen::Vector3d(2 * kCupRadius, 0.0, 0.0), kHalfPi);
  EXPECT_FALSE(Check(0).pass) << Check(0).reason;
  EXPECT_FALSE(Check(1).pass) << Check(1).reason;
  // Nested while lying (c2 pushed 2 cm into c3 along their axis): still not
  // stacked, their centres are level.
  Put("c2", lying + Eigen::Vector3d(0.0, -0.02, 0.0), kHalfPi);
  EXPECT_FALSE(Check(0).pass) << Check(0).reason;
  EXPECT_FALSE(Check(1).pass) << Check(1).reason;
  EXPECT_THAT(Check(0).reason, HasSubstr("but not higher than z"));
  EXPECT_FALSE(Check(3).pass);
  EXPECT_EQ(Check(3).reason, "c2 is tilted 90.0 degrees from upright (at most 15)");
}

TEST_F(CupGoalTest, NestedUprightCupsAreOneStackInAnyOrder) {
  const Eigen::Vector3d c3 = Start("c3");
  // c2 nested in c3 (1.5 cm higher), c1 nested in c2.
  Put("c2", c3 + Eigen::Vector3d(0.002, 0.0, 0.015));
  Put("c1", c3 + Eigen::Vector3d(0.0, 0.002, 0.030));
  EXPECT_TRUE(Check(0).pass) << Check(0).reason;   // stacked [c2, c3]
  EXPECT_FALSE(Check(1).pass) << Check(1).reason;  // stacked [c3, c2]: c3 is below
  EXPECT_TRUE(Check(2).pass) << Check(2).reason;
  EXPECT_EQ(Check(2).reason, "one upright stack: c1 on c2 on c3");
  EXPECT_TRUE(Check(3).pass);
  // The top cup tipped by 20 degrees in its place: no longer an upright stack.
  Put("c1", c3 + Eigen::Vector3d(0.0, 0.002, 0.030), 20.0 * kHalfPi / 90.0);
  EXPECT_FALSE(Check(2).pass);
  EXPECT_EQ(Check(2).reason, "c1 is tilted 20.0 degrees from upright (at most 15)");
  // Upright again, but c1 taken off and set beside the other two.
  Put("c1", c3 + Eigen::Vector3d(0.0, -0.1, 0.0));
  EXPECT_FALSE(Check(2).pass);
  EXPECT_THAT(Check(2).reason, HasSubstr("does not rest on c1"));
}

TEST_F(CupGoalTest, UprightHasASharpEdge) {
  const Eigen::Vector3d c2 = Start("c2");
  Put("c2", c2, 14.9 * kHalfPi / 90.0);
  EXPECT_TRUE(Check(3).pass) << Check(3).reason;
  Put("c2", c2, 15.1 * kHalfPi / 90.0);
  EXPECT_FALSE(Check(3).pass) << Check(3).reason;
}

TEST_F(CupGoalTest, AnObjectOnTheFloorIsNotClearedAway) {
  // On the table: present, not on the floor.
  EXPECT_FALSE(Check(4).pass);
  EXPECT_FALSE(Check(6).pass);
  EXPECT_EQ(Check(6).reason, "b1's bottom is at z 0.740, the floor at 0.000");
  // Knocked onto the floor beside the table.
  Put("b1", Eigen::Vector3d(0.75, 0.9, 0.025));
  EXPECT_FALSE(Check(4).pass);
  EXPECT_EQ(Check(4).reason,
            "b1 is on the floor (its bottom at z 0.000); allow_floor: true would accept that");
  EXPECT_TRUE(Check(5).pass) << Check(5).reason;
  EXPECT_TRUE(Check(6).pass) << Check(6).reason;
  // Lifted 3 cm off the floor (in a hand, say): gone from the table and not on the floor.
  Put("b1", Eigen::Vector3d(0.75, 0.9, 0.055));
  EXPECT_TRUE(Check(4).pass) << Check(4).reason;
  EXPECT_FALSE(Check(6).pass);
}

TEST_F(CupGoalTest, HeldNeedsARobot) {
  EXPECT_FALSE(Check(7).pass);
  EXPECT_EQ(Check(7).reason, "the world has no robot grippers");
}

TEST_F(CupGoalTest, HeldMeansBetweenOneGrippersFingersAndTouchingNothingElse) {
  Compose(true);
  const mjModel* m = world_->model.get();
  // Close the right gripper to 4.8 cm and put the 5 cm block between its
  // pads, turned with the gripper: both pads press 1 mm into it.
  for (const char* joint : {"r_gripper_l_finger_joint", "r_gripper_r_finger_joint"}) {
    const int id = mj_name2id(m, mjOBJ_JOINT, joint);
    ASSERT_GE(id, 0);
    data_->qpos[m->jnt_qposadr[id]] = 0.024;
  }
  mj_forward(m, data_.get());
  const int left_pad = mj_name2id(m, mjOBJ_SITE, "r_gripper_l_pad");
  const int right_pad = mj_name2id(m, mjOBJ_SITE, "r_gripper_r_pad");
  ASSERT_GE(left_pad, 0);
  ASSERT_GE(right_pad, 0);
  const Eigen::Map<const Eigen::Vector3d> p_left(data_->site_xpos + 3 * left_pad);
  const Eigen::Map<const Eigen::Vector3d> p_right(data_->site_xpos + 3 * right_pad);
  const Eigen::Vector3d between = 0.5 * (p_left + p_right);
  const world::ObjectEntry* b1 = world_->index.FindObject("b1");
  double* q = data_->qpos + b1->qpos_adr;
  q[0] = between.x(), q[1] = between.y(), q[2] = between.z();
  mju_mat2Quat(q + 3, data_->site_xmat + 9 * left_pad);
  mj_forward(m, data_.get());
  EXPECT_TRUE(Check(7).pass) << Check(7).reason;
  EXPECT_EQ(Check(7).reason, "b1 is between the right gripper's fingers and touches nothing else");
  // Another block pressed against it from below: it carries some weight.
  const world::ObjectEntry* b2 = world_->index.FindObject("b2");
  double* q2 = data_->qpos + b2->qpos_adr;
  const Eigen::Vector3d below = between - Eigen::Vector3d(0, 0, 0.08);
  q2[0] = below.x(), q2[1] = below.y(), q2[2] = below.z();
  q2[3] = 1, q2[4] = 0, q2[5] = 0, q2[6] = 0;
  mj_forward(m, data_.get());
  // Only a near miss if b2 touches b1; whatever the hand's turn, b2 is
  // lifted until it does.
  for (int lift = 0; lift < 60 && Check(7).pass; ++lift) {
    q2[2] += 0.001;
    mj_forward(m, data_.get());
  }
  EXPECT_FALSE(Check(7).pass);
  EXPECT_EQ(Check(7).reason, "b1 is between the right gripper's fingers but also touches b2");
  // Fingers opened wide: not held.
  q2[0] += 1.0;
  for (const char* joint : {"r_gripper_l_finger_joint", "r_gripper_r_finger_joint"})
    data_->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, joint)]] = 0.045;
  mj_forward(m, data_.get());
  EXPECT_FALSE(Check(7).pass);
  EXPECT_EQ(Check(7).reason, "b1 is not between the fingers of either gripper");
}

// not_moved and robot_at: a bottle that must stay, and where the base ends.
constexpr const char* kStayScenario = R"(roboflow_scenario: 1
name: stay
robot: {base: [0.0, 0.0, 0.0]}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: bottle, name: bottle, surface: table_1, at: [0.1, 0.3], radius: 0.035, height: 0.22}
locations:
  table_1: [0.1, -0.2, 0.5]
goal:
  - {not_moved: bottle}
  - {robot_at: table_1}
  - {robot_at: table_1, within: 0.05, yaw_within: 0.05}
)";

class StayGoalTest : public ScenarioGoalTest {
 protected:
  void Compose(bool include_robot) {
    ScenarioGoalTest::Compose(kStayScenario, "stay.scenario.yaml", include_robot);
  }
  void SetUp() override { Compose(false); }
  double* Qpos(const char* joint) {
    const int id = mj_name2id(world_->model.get(), mjOBJ_JOINT, joint);
    EXPECT_GE(id, 0) << joint;
    return data_->qpos + world_->model->jnt_qposadr[id];
  }
};

TEST_F(StayGoalTest, NotMovedMeansWithinTwoCentimetresOfItsStart) {
  const world::ObjectEntry* bottle = world_->index.FindObject("bottle");
  ASSERT_NE(bottle, nullptr);
  EXPECT_TRUE(Check(0).pass) << Check(0).reason;
  EXPECT_THAT(Check(0).reason, HasSubstr("bottle is 0.000 m from where it started"));
  double* q = data_->qpos + bottle->qpos_adr;
  const double x0 = q[0], z0 = q[2];
  q[0] = x0 + 0.019;  // nudged, still there
  EXPECT_TRUE(Check(0).pass) << Check(0).reason;
  q[0] = x0 + 0.021;  // pushed just too far
  EXPECT_FALSE(Check(0).pass);
  EXPECT_THAT(Check(0).reason, HasSubstr("bottle is 0.021 m from where it started"));
  EXPECT_THAT(Check(0).reason, HasSubstr("(at most 0.02)"));
  // Knocked over where it stood: lying on the table, its centre 7.5 cm lower.
  q[0] = x0;
  q[2] = z0 - 0.11 + 0.035;
  q[3] = std::cos(kHalfPi / 2), q[4] = std::sin(kHalfPi / 2), q[5] = 0, q[6] = 0;
  EXPECT_FALSE(Check(0).pass) << Check(0).reason;
  // On the floor: far away.
  q[2] = 0.035;
  EXPECT_FALSE(Check(0).pass) << Check(0).reason;
}

TEST_F(StayGoalTest, RobotAtNeedsTheBaseWithinItsTolerances) {
  EXPECT_FALSE(Check(1).pass);
  EXPECT_EQ(Check(1).reason, "the world has no robot base");
  Compose(true);
  // Where the scenario starts it: 0.22 m and 0.5 rad from the location.
  EXPECT_FALSE(Check(1).pass);
  EXPECT_EQ(Check(1).reason,
            "the base is at [0.000, 0.000, 0.000], 0.224 m and 0.500 rad from table_1 [0.100, -0.200, "
            "0.500] (at most 0.1 m, 0.1 rad)");
  *Qpos("base_x") = 0.1, *Qpos("base_y") = -0.2, *Qpos("base_yaw") = 0.5;
  EXPECT_TRUE(Check(1).pass) << Check(1).reason;
  EXPECT_TRUE(Check(2).pass) << Check(2).reason;
  // 6 cm short: at the location by the default 10 cm, not by 5 cm.
  *Qpos("base_x") = 0.04;
  EXPECT_TRUE(Check(1).pass) << Check(1).reason;
  EXPECT_FALSE(Check(2).pass) << Check(2).reason;
  // In place but turned away by 0.2 rad, or a full turn further (the same).
  *Qpos("base_x") = 0.1, *Qpos("base_yaw") = 0.7;
  EXPECT_FALSE(Check(1).pass) << Check(1).reason;
  *Qpos("base_yaw") = 0.58 + 2 * std::numbers::pi;
  EXPECT_TRUE(Check(1).pass) << Check(1).reason;
  EXPECT_FALSE(Check(2).pass) << Check(2).reason;
}

// Drawers as places: a block put into a drawer that is open at the start,
// then taken out onto the table.
constexpr const char* kDrawerScenario = R"(roboflow_scenario: 1
name: drawer_places
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
    - {type: cabinet, name: cabinet, pos: [0.0, 1.5], yaw: -1.5708, size: [0.5, 0.45, 0.75], drawers: {drawer_1: 0.15, drawer_2: 0}}
  objects:
    - {type: block, name: b1, surface: cabinet.drawer_1, at: [0.0, 0.0], size: [0.05, 0.05, 0.05], color: red}
goal:
  - {inside: [b1, cabinet.drawer_1]}
  - {resting_on: [b1, cabinet.drawer_1]}
  - {not_present: [b1, cabinet.drawer_1]}
  - {drawer: cabinet.drawer_1, state: open}
  - {inside: [b1, cabinet.drawer_2]}
)";

TEST(DrawerGoalTest, ABlockInAnOpenDrawerIsInsideItAndOutOfItOnTheTable) {
  scenario::ScenarioLoadResult loaded = scenario::ParseScenario(kDrawerScenario, "drawer.scenario.yaml");
  ASSERT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
  world::ComposeOptions options;
  options.include_robot = false;
  world::ComposeResult composed = world::ComposeWorld(*loaded.scenario, options);
  ASSERT_TRUE(composed.world) << composed.diagnostics.FormatAll();
  const world::ComposedWorld& world = *composed.world;
  core::DataPtr data = core::MakeData(world.model.get());
  world::ResetToInitialState(world, data.get());
  // The drawer starts 15 cm open, and the block is in it (ground truth: the
  // cabinet faces -y, so the open drawer reaches towards the table).
  const world::DrawerEntry* drawer = world.index.FindDrawer("cabinet.drawer_1");
  ASSERT_NE(drawer, nullptr);
  EXPECT_DOUBLE_EQ(data->qpos[drawer->qpos_adr], 0.15);
  EXPECT_DOUBLE_EQ(data->qpos[world.index.FindDrawer("cabinet.drawer_2")->qpos_adr], 0.0);
  const world::ObjectEntry* b1 = world.index.FindObject("b1");
  EXPECT_EQ(b1->support, "cabinet.drawer_1");
  // Let it settle on the drawer's floor for half a second.
  for (int i = 0; i < 250; ++i) mj_step(world.model.get(), data.get());
  // 15 cm further out (towards -y) than in the same drawer closed.
  std::string closed_text = kDrawerScenario;
  closed_text.replace(closed_text.find("drawer_1: 0.15"), 14, "drawer_1: 0");
  const scenario::ScenarioLoadResult closed = scenario::ParseScenario(closed_text, "closed.scenario.yaml");
  ASSERT_TRUE(closed.scenario) << closed.diagnostics.FormatAll();
  const world::ComposeResult closed_world = world::ComposeWorld(*closed.scenario, options);
  ASSERT_TRUE(closed_world.world) << closed_world.diagnostics.FormatAll();
  EXPECT_NEAR(b1->p_W[1] - closed_world.world->index.FindObject("b1")->p_W[1], -0.15, 1e-6);
  EXPECT_NEAR(data->qpos[b1->qpos_adr + 1], b1->p_W[1], 0.005);  // and it stayed there
  auto passes = [&] {
    std::vector<bool> result;
    for (const GoalCheckResult& check : EvaluateGoal(world, data.get(), *loaded.scenario).checks)
      result.push_back(check.pass);
    return result;
  };
  EXPECT_EQ(passes(), (std::vector<bool>{true, true, false, true, false}));
  // Taken out and put on the table: in neither drawer, and not_present.
  double* q = data->qpos + b1->qpos_adr;
  q[0] = 0.65, q[1] = 0.0, q[2] = 0.74 + 0.025;
  mj_forward(world.model.get(), data.get());
  EXPECT_EQ(passes(), (std::vector<bool>{false, false, true, true, false}));
}

TEST(DrawerGoalTest, AnOpeningPastTheSlideIsALocatedError) {
  std::string text = kDrawerScenario;
  text.replace(text.find("drawer_1: 0.15"), 14, "drawer_1: 0.9");
  scenario::ScenarioLoadResult loaded = scenario::ParseScenario(text, "drawer.scenario.yaml");
  ASSERT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
  world::ComposeOptions options;
  options.include_robot = false;
  world::ComposeResult composed = world::ComposeWorld(*loaded.scenario, options);
  EXPECT_FALSE(composed.world);
  EXPECT_THAT(
      composed.diagnostics.FormatAll(),
      ::testing::MatchesRegex("drawer\\.scenario\\.yaml:6:7: error\\[[a-z]+\\]: cabinet\\.drawer_1 opens at "
                              "most 0\\.[0-9]{3} m, not 0\\.9\n(.|\n)*"));
}

}  // namespace
}  // namespace roboflow::procedures
