#include "roboflow/interpreter/trace.h"

#include <gtest/gtest.h>

#include "program_builder.h"
#include "roboflow/interpreter/interpreter.h"
#include "roboflow/interpreter/scripted_world.h"

namespace roboflow::interpreter {
namespace {

TEST(TraceTest, NamesOfStatusesAndResults) {
  EXPECT_EQ(RunStatusName(RunStatus::kOk), "ok");
  EXPECT_EQ(RunStatusName(RunStatus::kTimeout), "timeout");
  EXPECT_EQ(RunStatusName(RunStatus::kError), "error");
  EXPECT_EQ(RunStatusName(RunStatus::kSimError), "sim_error");
  EXPECT_EQ(RunResultName(RunResult::kNone), "none");
  EXPECT_EQ(RunResultName(RunResult::kSuccess), "success");
  EXPECT_EQ(RunResultName(RunResult::kFailure), "failure");
  EXPECT_EQ(EdgeKey("drawer.main", "open", "not_found"), "drawer.main/open.not_found");
}

TEST(TraceTest, ParamsOfEveryKind) {
  lang::Node navigate_pose = testing::Navigate("go", "x", "a", "b");
  navigate_pose.params =
      lang::NavigateParams{std::nullopt, std::array<double, 3>{1.5, -0.25, 3.0}, std::nullopt};
  EXPECT_EQ(ParamsToJson(navigate_pose).dump(), R"({"pose":[1.5,-0.25,3.0]})");
  EXPECT_EQ(ParamsToJson(testing::Navigate("go", "trash", "a", "b")).dump(), R"({"to":"trash"})");
  lang::Node manipulate = testing::Manipulate("m", "pick", "a", "b", "c", "d");
  EXPECT_EQ(ParamsToJson(manipulate).dump(), R"({"action":"pick"})");
  std::get<lang::ManipulateParams>(manipulate.params).similarity = 0.05;
  EXPECT_EQ(ParamsToJson(manipulate).dump(), R"({"action":"pick","similarity":0.05})");
  lang::Node call = testing::Call("c", "drawer", "a", "b");
  std::get<lang::CallParams>(call.params).graph = "drawer.main";
  EXPECT_EQ(ParamsToJson(call).dump(), R"({"call":"drawer","graph":"drawer.main"})");
  EXPECT_EQ(ParamsToJson(testing::LookAt("l", -0.5, 1.25, "x")).dump(), R"({"pan":-0.5,"tilt":1.25})");
  EXPECT_EQ(ParamsToJson(testing::FailureNode("f")).dump(), "{}");
}

TEST(TraceTest, RecordIsOneJsonLine) {
  TraceRecord record;
  record.step = 4;
  record.graph = "main";
  record.node = "put_block";
  record.kind = lang::NodeKind::kManipulate;
  record.params = {{"action", "block_to_box"}};
  record.output = "not_found";
  record.edge = "main/put_block.not_found";
  record.next_graph = "main";
  record.next_node = "done";
  record.depth = 1;
  record.next_depth = 1;
  record.sim_start = 12.5;
  record.sim_end = 14.0;
  record.details = {{"perceived", nlohmann::json::array()}};
  EXPECT_EQ(
      ToJsonLine(record),
      R"({"depth":1,"details":{"perceived":[]},"edge":"main/put_block.not_found","graph":"main",)"
      R"("kind":"manipulate","next":"done","next_depth":1,"next_graph":"main","node":"put_block",)"
      R"("output":"not_found","params":{"action":"block_to_box"},"sim_end":14.0,"sim_start":12.5,"step":4})");

  TraceRecord end;
  end.step = 5;
  end.graph = "main";
  end.node = "done";
  end.kind = lang::NodeKind::kSuccess;
  end.params = nlohmann::json::object();
  end.output = "success";
  end.depth = 1;
  EXPECT_EQ(
      ToJsonLine(end),
      R"({"depth":1,"details":{},"edge":null,"graph":"main","kind":"success","next":null,"next_depth":0,)"
      R"("next_graph":null,"node":"done","output":"success","params":{},"sim_end":null,"sim_start":null,)"
      R"("step":5})");
}

TEST(TraceTest, OutcomeJsonMatchesTheResultRecordFields) {
  const lang::Program program = testing::PaperLoop();
  ScriptedWorld world;
  world.AddOutputs("main/look_down", {"done", "done"});
  world.AddOutputs("main/put_block", {"success", "not_found"});
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(ToJson(outcome).dump(),
            R"({"edges":{"main/look_down.done":2,"main/put_block.not_found":1,"main/put_block.success":1},)"
            R"("error":null,"outcomes":{"look_at.done":2,"manipulate.not_found":1,"manipulate.success":1},)"
            R"("result":"success","status":"ok","transitions":5})");

  RunOutcome timeout;
  timeout.status = RunStatus::kTimeout;
  timeout.error = "transition budget of 3 spent before main/x";
  timeout.transitions = 3;
  EXPECT_EQ(ToJson(timeout).dump(),
            R"({"edges":{},"error":"transition budget of 3 spent before main/x","outcomes":{},"result":null,)"
            R"("status":"timeout","transitions":3})");
}

}  // namespace
}  // namespace roboflow::interpreter
