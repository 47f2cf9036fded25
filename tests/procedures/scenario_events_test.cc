// The scenario's events on a composed world, mostly without the robot (fast): when
// they fire, what they change, how they are logged and collected, and what a
// failed event does.

#include "roboflow/procedures/scenario_events.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "sim_scene.h"

namespace roboflow::procedures {
namespace {

using nlohmann::json;

constexpr const char* kScenario = R"(roboflow_scenario: 1
name: events
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.1], size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b2, surface: table_1, at: [0.1, 0.2], size: [0.05, 0.05, 0.05], color: green}
events:
  - {at_time: 2.0, move: {object: b1, surface: table_1, at: [0.0, -0.3]}}
  - {at_time: 1.0, move: {object: b2, surface: table_1, at: [0.1, -0.2]}}
  - {after_node: {node: put, count: 2}, move: {object: b1, surface: table_1, at: [0.2, 0.3]}}
  - {after_node: {node: sub/grab}, move: {object: b2, surface: table_1, at: [-0.2, -0.4]}}
)";

// Moves b1 onto b2's spot: the world refuses (occupied).
constexpr const char* kBlockedMove = R"(roboflow_scenario: 1
name: blocked
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.1], size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b2, surface: table_1, at: [0.1, 0.2], size: [0.05, 0.05, 0.05], color: green}
events:
  - {at_time: 1.0, move: {object: b1, surface: table_1, at: [0.1, 0.2]}}
  - {after_node: {node: look}, move: {object: b1, surface: table_1, at: [0.1, 0.2]}}
  - {after_node: {node: look}, move: {object: b2, surface: table_1, at: [0.0, -0.3]}}
)";

class ScenarioEventsTest : public ::testing::Test {
 protected:
  void SetUpScene(const char* text) {
    scene_.Parse(text, /*with_robot=*/false);
    data_ = core::MakeData(scene_.world->model.get());
    world::ResetToInitialState(*scene_.world, data_.get());
  }

  // The block's bounding-box centre in the world, x and y.
  std::array<double, 2> Where(const std::string& name) const {
    const std::optional<world::ObjectPose> pose = world::GetObjectPose(*scene_.world, data_.get(), name);
    EXPECT_TRUE(pose) << name;
    return pose ? std::array<double, 2>{pose->p_W[0], pose->p_W[1]} : std::array<double, 2>{};
  }

  std::string EventAt(size_t i) const {
    const core::SourceLocation& location = scene_.scenario.events[i].location;
    return fmt::format("{}:{}:{}", location.file, location.line, location.column);
  }

  static interpreter::TraceRecord Entered(const std::string& graph, const std::string& node) {
    interpreter::TraceRecord record;
    record.graph = graph;
    record.node = node;
    return record;
  }

  testing::Scene scene_;
  core::DataPtr data_;
};

TEST_F(ScenarioEventsTest, AtTimeEventsFireOnceEachInTimeOrder) {
  SetUpScene(kScenario);
  ScenarioEvents events(scene_.scenario, "main", *scene_.world, data_.get());
  events.FireDue(0.5);
  EXPECT_TRUE(events.log().empty());
  events.FireDue(1.0);
  ASSERT_EQ(events.log().size(), 1u);
  EXPECT_EQ(events.log()[0], json({{"event", EventAt(1)},
                                   {"trigger", "at_time 1"},
                                   {"action", "move b2"},
                                   {"time", 1.0},
                                   {"ok", true}}));
  // The table's centre is at x 0.75: b2 now rests at [0.85, -0.2].
  EXPECT_NEAR(Where("b2")[0], 0.85, 1e-9);
  EXPECT_NEAR(Where("b2")[1], -0.2, 1e-9);
  EXPECT_NEAR(Where("b1")[0], 0.65, 1e-9);  // not yet
  events.FireDue(7.5);
  ASSERT_EQ(events.log().size(), 2u);
  EXPECT_EQ(events.log()[1]["action"], "move b1");
  EXPECT_EQ(events.log()[1]["time"], 7.5);
  EXPECT_NEAR(Where("b1")[1], -0.3, 1e-9);
  events.FireDue(9.0);
  EXPECT_EQ(events.log().size(), 2u);
}

TEST_F(ScenarioEventsTest, FiredEventsGoToWhateverCollectsThem) {
  SetUpScene(kScenario);
  ScenarioEvents events(scene_.scenario, "main", *scene_.world, data_.get());
  json during = json::array();
  EXPECT_EQ(events.CollectInto(&during), nullptr);
  events.FireDue(1.5);
  EXPECT_EQ(events.CollectInto(nullptr), &during);
  events.FireDue(2.5);
  ASSERT_EQ(during.size(), 1u);
  EXPECT_EQ(during[0]["action"], "move b2");
  EXPECT_EQ(events.log().size(), 2u);
}

TEST_F(ScenarioEventsTest, AfterNodeEventsFireWhenTheirNodeIsEnteredCountTimes) {
  SetUpScene(kScenario);
  ScenarioEvents events(scene_.scenario, "main", *scene_.world, data_.get());
  EXPECT_TRUE(events.AfterTransition(Entered("main", "put"), 3.0).empty());
  EXPECT_TRUE(events.AfterTransition(Entered("main", "look"), 4.0).empty());
  const json fired = events.AfterTransition(Entered("main", "put"), 5.0);
  ASSERT_EQ(fired.size(), 1u);
  EXPECT_EQ(fired[0], json({{"event", EventAt(2)},
                            {"trigger", "after_node put x2"},
                            {"action", "move b1"},
                            {"time", 5.0},
                            {"ok", true}}));
  EXPECT_NEAR(Where("b1")[0], 0.95, 1e-9);
  EXPECT_TRUE(events.AfterTransition(Entered("main", "put"), 6.0).empty());  // once
  // A node named with its graph: only that graph's node.
  EXPECT_TRUE(events.AfterTransition(Entered("main", "grab"), 7.0).empty());
  EXPECT_EQ(events.AfterTransition(Entered("sub", "grab"), 8.0).size(), 1u);
  EXPECT_EQ(events.log().size(), 2u);
  EXPECT_FALSE(events.pending());
}

TEST_F(ScenarioEventsTest, ANodeOfTheMainGraphIsNamedWithoutItsGraph) {
  SetUpScene(kScenario);
  ScenarioEvents events(scene_.scenario, "blocks", *scene_.world, data_.get());
  events.AfterTransition(Entered("main", "put"), 1.0);
  EXPECT_TRUE(events.AfterTransition(Entered("main", "put"), 2.0).empty());
  events.AfterTransition(Entered("blocks", "put"), 3.0);
  EXPECT_EQ(events.AfterTransition(Entered("blocks", "put"), 4.0).size(), 1u);
}

TEST_F(ScenarioEventsTest, AnAtTimeEventThatCannotBeAppliedEndsTheRunWithAnError) {
  SetUpScene(kBlockedMove);
  ScenarioEvents events(scene_.scenario, "main", *scene_.world, data_.get());
  try {
    events.FireDue(1.0);
    FAIL() << "the move onto b2 was applied";
  } catch (const RunEndedError& error) {
    EXPECT_EQ(error.end().status, interpreter::RunStatus::kError);
    EXPECT_EQ(error.end().message,
              "the scenario's event at " + EventAt(0) +
                  " (at_time 1: move b1) could not be applied: the spot for 'b1' is taken by 'b2'");
  }
  ASSERT_EQ(events.log().size(), 1u);
  EXPECT_EQ(events.log()[0]["ok"], false);
  EXPECT_EQ(events.log()[0]["error"], "the spot for 'b1' is taken by 'b2'");
  EXPECT_NEAR(Where("b1")[0], 0.65, 1e-9);  // where it was
}

TEST_F(ScenarioEventsTest, AnAfterNodeEventThatCannotBeAppliedIsPendingAndStopsTheRest) {
  SetUpScene(kBlockedMove);
  ScenarioEvents events(scene_.scenario, "main", *scene_.world, data_.get());
  const json fired = events.AfterTransition(Entered("main", "look"), 2.0);
  ASSERT_EQ(fired.size(), 1u);  // the second event of the node does not fire
  EXPECT_EQ(fired[0]["ok"], false);
  ASSERT_TRUE(events.pending());
  EXPECT_EQ(events.pending()->status, interpreter::RunStatus::kError);
  EXPECT_EQ(events.pending()->message,
            "the scenario's event at " + EventAt(1) +
                " (after_node look x1: move b1) could not be applied: the spot for "
                "'b1' is taken by 'b2'");
  EXPECT_TRUE(events.AfterTransition(Entered("main", "look"), 3.0).empty());
  EXPECT_NEAR(Where("b2")[1], 0.2, 1e-9);
}

// Events that would put an item inside the robot's body (issue 13: a cart
// placed where the robot stands): refused like an occupied spot, the item
// left where it was; beside the robot it is put down.
constexpr const char* kIntoTheRobot = R"(roboflow_scenario: 1
name: into_the_robot
robot: {base: [0.0, 0.0, 0.0], arms: tucked}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: crate, pos: [-2.0, 0.0, 0.0], size: [0.3, 0.3, 0.4]}
events:
  - {at_time: 1.0, move: {object: crate, pos: [0.0, 0.0, 0.0]}}
  - {at_time: 2.0, place: {type: obstacle, name: cart, pos: [-0.1, 0.1], size: [0.4, 0.4, 0.9]}}
  - {at_time: 3.0, move: {object: crate, pos: [-0.6, 0.0, 0.0]}}
)";

TEST_F(ScenarioEventsTest, NothingIsPutInsideTheRobot) {
  scene_.Parse(kIntoTheRobot, /*with_robot=*/true);
  data_ = core::MakeData(scene_.world->model.get());
  world::ResetToInitialState(*scene_.world, data_.get());
  ScenarioEvents events(scene_.scenario, "main", *scene_.world, data_.get());
  for (int i = 0; i < 3; ++i) {
    try {
      events.FireDue(1.0 + i);
      if (i < 2) ADD_FAILURE() << "event " << i << " put its item inside the robot";
    } catch (const RunEndedError& error) {
      ASSERT_LT(i, 2) << error.end().message;
      EXPECT_EQ(error.end().status, interpreter::RunStatus::kError);
      const std::string item = i == 0 ? "crate" : "cart";
      EXPECT_THAT(error.end().message,
                  ::testing::MatchesRegex(".* could not be applied: the spot for '" + item +
                                          "' is taken by the robot: its [a-z_]+ \\(0\\.[0-9]{3} m deep\\) "
                                          "is inside it"));
    }
    if (i == 0) {
      EXPECT_NEAR(Where("crate")[0], -2.0, 1e-9);  // left where it was
    }
  }
  ASSERT_EQ(events.log().size(), 3u);
  EXPECT_EQ(events.log()[0]["ok"], false);
  EXPECT_EQ(events.log()[1]["ok"], false);
  EXPECT_EQ(events.log()[2]["ok"], true);
  // The third: 0.6 m behind the base's centre, clear of its 0.334 m half-size.
  EXPECT_NEAR(Where("crate")[0], -0.6, 1e-9);
  const world::FurnitureEntry* cart = scene_.world->index.FindFurniture("cart");
  ASSERT_NE(cart, nullptr);
  EXPECT_GT(data_->mocap_pos[3 * cart->mocap_id], 10.0);  // still parked off stage
}

}  // namespace
}  // namespace roboflow::procedures
