// The paper's Fig. 6 block into a drawer (scenarios/drawer, block_in_drawer)
// on the real simulation, three runs: the block taken from the cabinet top
// ends on the floor of the top drawer and the drawer is shut again; with no
// block the put is not found and the program shuts the drawer before it
// fails; with the drawer's marker hidden nothing is opened and the goal's
// `inside` fails (the near miss: the block is still on the cabinet top).
// Every outcome is checked against the goal's ground truth (where the block's
// centre is, the slide joint's opening) and the trace, so a pass for the
// wrong world (a block left on the top, a drawer left open, a put that never
// grasped) would show.

#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "task_run.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

const fs::path kTask = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "drawer";

using Ran = testing::TaskRun;
using testing::DrawerOpening;
using testing::GoalCheck;
using testing::MainSteps;
using testing::Transition;

// Seed 1, as the default suite runs these scenarios.
Ran RunBlockInDrawer(const std::string& scenario) {
  return testing::RunTaskJob(kTask / "block_in_drawer.flow.yaml", kTask / (scenario + ".scenario.yaml"), 1,
                             "scratch_block_drawer", scenario);
}

// The block's centre in the world at the end, from the `inside` check's
// reason ("b1's centre is at [x, y, z] in the world; ...").
std::vector<double> BlockCentre(const Ran& ran) {
  const std::string reason = GoalCheck(ran, "inside [b1, cabinet.drawer_1]")["reason"];
  const std::string marker = "b1's centre is at [";
  const std::size_t at = reason.find(marker);
  EXPECT_NE(at, std::string::npos) << reason;
  if (at == std::string::npos) return {0, 0, 0};
  std::vector<double> centre;
  std::size_t next = at + marker.size();
  for (int i = 0; i < 3; ++i) {
    std::size_t used = 0;
    centre.push_back(std::stod(reason.substr(next), &used));
    next += used + 2;  // ", "
  }
  return centre;
}

// As taught: pulled open twice, the block taken from the cabinet top with a
// real grasp, let go over the open drawer and the drawer pushed shut. The
// block's centre is on the top drawer's floor (0.532 m, the block 5 cm high)
// and under the cabinet's top, and the slide joint is back at 0.
TEST(BlockInDrawer, TheBlockFromTheCabinetTopEndsInTheShutDrawer) {
  const Ran ran = RunBlockInDrawer("in_demo");
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "pass");
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_THAT(MainSteps(ran), ::testing::ElementsAre("open.success", "put_in.success", "close.success"));
  const json& put = Transition(ran, "put_in");
  EXPECT_EQ(put["details"]["moves"][1]["grasp"]["outcome"], "object");
  EXPECT_EQ(GoalCheck(ran, "inside [b1, cabinet.drawer_1]")["pass"], true);
  const std::vector<double> centre = BlockCentre(ran);
  EXPECT_NEAR(centre[2], 0.532 + 0.025, 0.01) << "the block should lie on the drawer's floor";
  EXPECT_GT(centre[0], 0.80) << "the shut drawer is behind the cabinet's front (x 0.80)";
  EXPECT_LT(DrawerOpening(ran), 0.005);
}

// No block: the drawer is pulled open, the put's landmark is not found, and
// the not_found branch runs close_drawer before the failure terminal: the
// program fails with the drawer shut (the goal, `closed`, passes).
TEST(BlockInDrawer, WithNoBlockTheDrawerIsShutAgainBeforeTheProgramFails) {
  const Ran ran = RunBlockInDrawer("in_no_block");
  EXPECT_EQ(ran.result["result"], "failure");
  EXPECT_EQ(ran.result["goal"], "pass");
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_THAT(MainSteps(ran),
              ::testing::ElementsAre("open.success", "put_in.not_found", "shut_and_fail.success"));
  EXPECT_THAT(Transition(ran, "put_in")["details"]["reason"].get<std::string>(), HasSubstr("'b1' not found"));
  EXPECT_LT(DrawerOpening(ran), 0.005);
}

// The near miss: a card hides marker 7, the first pull finds no landmark,
// nothing moves. The goal's `inside` must fail against the ground truth (the
// block still stands on the cabinet top, 0.775 m up) while the drawer is
// closed and the block untouched.
TEST(BlockInDrawer, AHiddenDrawerMarkerLeavesTheBlockOnTheTopAndInsideFails) {
  const Ran ran = RunBlockInDrawer("in_marker_hidden");
  EXPECT_EQ(ran.result["result"], "failure");
  EXPECT_EQ(ran.result["goal"], "fail");
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_THAT(MainSteps(ran), ::testing::ElementsAre("open.failure"));
  const json& pull = Transition(ran, "open");  // the main graph's call; the pull is inside it
  EXPECT_EQ(pull["kind"], "call");
  bool pulled = false;
  for (const json& line : ran.trace) {
    if (line["kind"] != "manipulate") continue;
    EXPECT_EQ(line["node"], "open") << "only the first pull may run";
    EXPECT_EQ(line["output"], "not_found");
    EXPECT_THAT(line["details"]["reason"].get<std::string>(), HasSubstr("no marker with id 7 perceived"));
    pulled = true;
  }
  EXPECT_TRUE(pulled);
  const json& inside = GoalCheck(ran, "inside [b1, cabinet.drawer_1]");
  EXPECT_EQ(inside["pass"], false);
  const std::vector<double> centre = BlockCentre(ran);
  EXPECT_NEAR(centre[2], 0.75 + 0.025, 0.01) << "the block should still stand on the cabinet top";
  EXPECT_EQ(GoalCheck(ran, "not_moved b1")["pass"], true);
  EXPECT_LT(DrawerOpening(ran), 0.002);
}

}  // namespace
}  // namespace roboflow::run
