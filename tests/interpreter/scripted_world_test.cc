#include "roboflow/interpreter/scripted_world.h"

#include <gtest/gtest.h>

#include "program_builder.h"

namespace roboflow::interpreter {
namespace {

TEST(ScriptedWorldTest, ReplaysEachNodesQueueInOrder) {
  const lang::Program program = testing::PaperLoop();
  const lang::Graph& main = program.main();
  ScriptedWorld world;
  world.AddOutputs("main/put_block", {"success", "unreachable"});
  world.Add("main/look_down", OperationResult::Output("done", {{"frame", 1}}));
  EXPECT_EQ(world.Remaining("main/put_block"), 2u);
  EXPECT_EQ(world.Remaining("main/nothing"), 0u);

  EXPECT_EQ(world.Execute(main, *main.FindNode("put_block")).output, "success");
  const OperationResult look = world.Execute(main, *main.FindNode("look_down"));
  EXPECT_FALSE(look.ends_run());
  EXPECT_EQ(look.output, "done");
  EXPECT_EQ(look.details, (nlohmann::json{{"frame", 1}}));
  EXPECT_EQ(world.Execute(main, *main.FindNode("put_block")).output, "unreachable");
  EXPECT_EQ(world.Remaining("main/put_block"), 0u);

  const OperationResult empty = world.Execute(main, *main.FindNode("put_block"));
  EXPECT_TRUE(empty.ends_run());
  EXPECT_EQ(empty.end_status, RunStatus::kError);
  EXPECT_EQ(empty.message, "the script has no outcome left for main/put_block");
  EXPECT_FALSE(world.SimTime().has_value());
}

}  // namespace
}  // namespace roboflow::interpreter
