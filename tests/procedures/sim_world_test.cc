// The interpreter::World adapter on the one-block scene: each node goes to
// its procedure, a node that cannot run ends the run with a located
// message, a world that cannot go on ends it keeping the details, and the
// scenario's events show up where they fired.

#include "roboflow/procedures/sim_world.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/core/files.h"
#include "roboflow/lang/parser.h"
#include "sim_scene.h"

namespace roboflow::procedures {
namespace {

using interpreter::OperationResult;
using interpreter::RunStatus;
using nlohmann::json;

constexpr const char* kProgram = R"(roboflow: 1
name: p
main: main
graphs:
  main:
    start: look
    nodes:
      look:
        look_at: {pan: 0.0, tilt: 0.9}
        next: go
      go:
        navigate: {to: kitchen}
        outputs: {success: grab, failure: failed}
      grab:
        manipulate: {action: block_to_box, similarity: 0.0004}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
)";

// The one-block scenario with a second block, b2 (for a move onto its spot),
// and extra lines (events) at its end.
std::string OneBlockWith(const std::string& extra) {
  std::string scenario = core::ReadExistingFile(testing::kBlocksInBox / "one_block.scenario.yaml") + extra;
  const std::string objects = "  objects:\n";
  scenario.insert(
      scenario.find(objects) + objects.size(),
      "    - {type: block, name: b2, surface: table_1, at: [0.1, 0.3], size: [0.05, 0.05, 0.05], color: "
      "green}\n");
  return scenario;
}

class SimWorldTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Named as if it lay beside the scenarios: its action resolves to
    // scenarios/blocks_in_box/actions/block_to_box.action.yaml.
    lang::LoadResult loaded =
        lang::ParseProgram(kProgram, testing::kBlocksInBox / "sim_world_test.flow.yaml");
    ASSERT_TRUE(loaded.program) << loaded.diagnostics.FormatAll();
    program_ = std::move(*loaded.program);
  }

  const lang::Graph& Main() const { return *program_.FindGraph("main"); }
  const lang::Node& Node(const char* name) const { return *Main().FindNode(name); }
  ActionLibrary Actions() const {
    const auto& params = std::get<lang::ManipulateParams>(Node("grab").params);
    return {{params.action_file, testing::BlockToBox()}};
  }
  static interpreter::TraceRecord Entered(const std::string& node) {
    interpreter::TraceRecord record;
    record.graph = "main";
    record.node = node;
    return record;
  }

  lang::Program program_;
  testing::Scene scene_;
  const SimOptions defaults_;
};

TEST_F(SimWorldTest, EachOperationGoesToItsProcedure) {
  ASSERT_NO_FATAL_FAILURE(scene_.Load(testing::kBlocksInBox / "one_block.scenario.yaml"));
  SimWorld sim(*scene_.world, scene_.scenario, Actions(), defaults_);
  std::pair<std::string, std::string> during;
  sim.robot().SetFrameHook(0.1, [&] { during = sim.current_operation(); });
  const OperationResult look = sim.Execute(Main(), Node("look"));
  ASSERT_FALSE(look.ends_run()) << look.message;
  EXPECT_EQ(look.output, "done");
  EXPECT_EQ(look.details["commanded"], json({0.0, 0.9}));
  EXPECT_FALSE(look.details.contains("events"));
  EXPECT_EQ(during, (std::pair<std::string, std::string>{"main", "look"}));
  EXPECT_EQ(sim.current_operation(), (std::pair<std::string, std::string>{}));
  EXPECT_GT(*sim.SimTime(), 0.0);
  EXPECT_EQ(sim.steps(), sim.robot().steps());
}

TEST_F(SimWorldTest, TheSimilarityOverrideBeatsTheNodesThreshold) {
  ASSERT_NO_FATAL_FAILURE(scene_.Load(testing::kBlocksInBox / "one_block.scenario.yaml"));
  {
    SimWorld sim(*scene_.world, scene_.scenario, Actions(), defaults_);
    const OperationResult grab = sim.Execute(Main(), Node("grab"));
    EXPECT_EQ(grab.output, "not_found") << grab.message;
    EXPECT_EQ(grab.details["threshold"], 0.0004);
  }
  SimOptions options;
  options.similarity_override = 0.0005;
  SimWorld sim(*scene_.world, scene_.scenario, Actions(), options);
  const OperationResult grab = sim.Execute(Main(), Node("grab"));
  EXPECT_EQ(grab.output, "not_found") << grab.message;
  EXPECT_EQ(grab.details["threshold"], 0.0005);
}

TEST_F(SimWorldTest, ANodeThatCannotRunEndsTheRunSayingWhichAndWhy) {
  ASSERT_NO_FATAL_FAILURE(scene_.Load(testing::kBlocksInBox / "one_block.scenario.yaml"));
  SimWorld sim(*scene_.world, scene_.scenario, ActionLibrary{}, defaults_);
  OperationResult result = sim.Execute(Main(), Node("go"));
  EXPECT_EQ(result.end_status, RunStatus::kError);
  EXPECT_EQ(result.message, "main/go: the scenario has no location 'kitchen'");
  result = sim.Execute(Main(), Node("grab"));
  EXPECT_EQ(result.end_status, RunStatus::kError);
  EXPECT_EQ(result.message, "main/grab: action 'block_to_box' (" +
                                (testing::kBlocksInBox / "actions" / "block_to_box.action.yaml").string() +
                                ") was not loaded");
  result = sim.Execute(Main(), Node("done"));
  EXPECT_EQ(result.end_status, RunStatus::kError);
  EXPECT_EQ(result.message, "main/done is not an operation");
  EXPECT_EQ(sim.steps(), 0);
}

TEST_F(SimWorldTest, AWorldThatCannotGoOnEndsTheRunKeepingTheDetails) {
  ASSERT_NO_FATAL_FAILURE(scene_.Load(testing::kBlocksInBox / "one_block.scenario.yaml"));
  SimOptions options;
  options.robot.sim_time_limit = 0.1;
  SimWorld sim(*scene_.world, scene_.scenario, ActionLibrary{}, options);
  const OperationResult look = sim.Execute(Main(), Node("look"));
  EXPECT_EQ(look.end_status, RunStatus::kTimeout);
  EXPECT_EQ(look.message, "simulated-time budget of 0.1 s spent (during main/look)");
  EXPECT_EQ(look.details["commanded"], json({0.0, 0.9}));
  EXPECT_FALSE(look.details.contains("settled"));
}

TEST_F(SimWorldTest, EventsAreInTheDetailsOfTheOperationTheyFiredDuring) {
  ASSERT_NO_FATAL_FAILURE(scene_.Parse(
      OneBlockWith("events:\n  - {at_time: 0.1, move: {object: b1, surface: table_1, at: [0.1, -0.05]}}\n")));
  SimWorld sim(*scene_.world, scene_.scenario, ActionLibrary{}, defaults_);
  const OperationResult look = sim.Execute(Main(), Node("look"));
  ASSERT_FALSE(look.ends_run()) << look.message;
  ASSERT_EQ(look.details["events"].size(), 1u) << look.details.dump(2);
  EXPECT_EQ(look.details["events"][0]["action"], "move b1");
  EXPECT_EQ(sim.event_log(), look.details["events"]);
  const std::optional<world::ObjectPose> b1 = world::GetObjectPose(*scene_.world, sim.data(), "b1");
  ASSERT_TRUE(b1);
  EXPECT_NEAR(b1->p_W[1], -0.05, 0.01);
}

TEST_F(SimWorldTest, AnAfterNodeEventThatFailsEndsTheNextOperation) {
  // Onto b2's spot: taken.
  ASSERT_NO_FATAL_FAILURE(scene_.Parse(OneBlockWith(
      "events:\n  - {after_node: {node: look}, move: {object: b1, surface: table_1, at: [0.1, 0.3]}}\n")));
  SimWorld sim(*scene_.world, scene_.scenario, ActionLibrary{}, defaults_);
  const json fired = sim.AfterTransition(Entered("look"));
  ASSERT_EQ(fired.size(), 1u);
  EXPECT_EQ(fired[0]["ok"], false);
  ASSERT_TRUE(sim.pending_error());
  const OperationResult next = sim.Execute(Main(), Node("look"));
  EXPECT_EQ(next.end_status, RunStatus::kError);
  EXPECT_EQ(next.message, sim.pending_error()->message);
  EXPECT_THAT(next.message,
              ::testing::HasSubstr("(after_node look x1: move b1) could not be applied: the spot for 'b1' is "
                                   "taken by 'b2'"));
  EXPECT_EQ(sim.steps(), 0);
}

}  // namespace
}  // namespace roboflow::procedures
