// The paper's Fig. 6 block out of a drawer (scenarios/drawer,
// block_out_of_drawer) on the real simulation, three runs: the block standing
// on the floor of the shut top drawer is taken out, once the drawer is pulled
// to the slide's end, and ends upright on the cabinet top with the drawer shut
// again; with no block the take-out is not found and the program shuts the
// drawer before it fails; with the drawer's marker hidden nothing is opened
// and the goal's `resting_on` fails (the near miss: the block is under the
// cabinet's top, inside its footprint, 0.22 m too low). Every outcome is
// checked against the goal's ground truth (where the block's bottom is, the
// slide joint's opening) and the trace, so a pass for the wrong world (a block
// left in the drawer, a drawer left open, a take-out that never grasped)
// would show.

#include <cmath>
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
Ran RunBlockOutOfDrawer(const std::string& scenario) {
  return testing::RunTaskJob(kTask / "block_out_of_drawer.flow.yaml", kTask / (scenario + ".scenario.yaml"),
                             1, "scratch_block_out_drawer", scenario);
}

// The height of the block's bottom at the end, from the `resting_on` check's
// reason ("b1's bottom is at z 0.750, cabinet's top at 0.750; ...").
double BlockBottom(const Ran& ran) {
  const std::string reason = GoalCheck(ran, "resting_on [b1, cabinet]")["reason"];
  const std::string marker = "b1's bottom is at z ";
  const std::size_t at = reason.find(marker);
  EXPECT_NE(at, std::string::npos) << reason;
  if (at == std::string::npos) return 0.0;
  return std::stod(reason.substr(at + marker.size()));
}

// How far the drawer was pulled out when the take-out began, from where that
// action's perception saw marker 7 on the drawer's front (base frame; the
// base stands at the origin turned 0.2 rad, the shut front is at x 0.80).
double PerceivedOpeningAtTakeOut(const Ran& ran) {
  const json& take_out = Transition(ran, "take_out");
  for (const json& marker : take_out["details"]["perception"]["markers"]) {
    if (marker["id"] != 7) continue;
    const double x_b = marker["position"][0], y_b = marker["position"][1];
    const double x_w = std::cos(0.2) * x_b - std::sin(0.2) * y_b;
    return 0.80 - x_w;
  }
  ADD_FAILURE() << "marker 7 not perceived by the take-out: " << take_out["details"]["perception"];
  return 0.0;
}

// As taught: pulled to the slide's end in one action, the block grasped on
// the drawer's floor with a real grasp, put on the cabinet top, the drawer
// pushed shut. The block's bottom is on the cabinet top (0.75 m), it stands
// upright, and the slide joint is back at 0.
TEST(BlockOutOfDrawer, TheBlockFromTheDrawerEndsOnTheCabinetTopAndTheDrawerShut) {
  const Ran ran = RunBlockOutOfDrawer("out_demo");
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "pass");
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_THAT(MainSteps(ran), ::testing::ElementsAre("open.success", "take_out.success", "close.success"));
  EXPECT_GT(PerceivedOpeningAtTakeOut(ran), 0.27)
      << "the pull should take the drawer (nearly) to the slide's end";
  const json& take_out = Transition(ran, "take_out");
  EXPECT_EQ(take_out["details"]["moves"][4]["gripper"], "closed");
  EXPECT_EQ(take_out["details"]["moves"][4]["grasp"]["outcome"], "object");
  EXPECT_EQ(GoalCheck(ran, "resting_on [b1, cabinet]")["pass"], true);
  EXPECT_NEAR(BlockBottom(ran), 0.75, 0.005) << "the block should stand on the cabinet top";
  EXPECT_EQ(GoalCheck(ran, "upright b1")["pass"], true);
  EXPECT_LT(DrawerOpening(ran), 0.005);
}

// No block: the drawer is pulled out, the take-out's landmark is not found,
// and the not_found branch runs close_drawer before the failure terminal:
// the program fails with the drawer shut (the goal, `closed`, passes).
TEST(BlockOutOfDrawer, WithNoBlockTheDrawerIsShutAgainBeforeTheProgramFails) {
  const Ran ran = RunBlockOutOfDrawer("out_no_block");
  EXPECT_EQ(ran.result["result"], "failure");
  EXPECT_EQ(ran.result["goal"], "pass");
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_THAT(MainSteps(ran),
              ::testing::ElementsAre("open.success", "take_out.not_found", "shut_and_fail.success"));
  EXPECT_THAT(Transition(ran, "take_out")["details"]["reason"].get<std::string>(),
              HasSubstr("'b1' not found"));
  EXPECT_GT(PerceivedOpeningAtTakeOut(ran), 0.27);
  EXPECT_LT(DrawerOpening(ran), 0.005);
}

// The near miss: a card hides marker 7, the pull finds no landmark, nothing
// moves. The block stays on the shut drawer's floor, under the cabinet's top
// and inside its footprint; the goal's `resting_on` must fail against the
// ground truth (its bottom at the drawer floor's 0.532 m, not 0.75 m) while
// the drawer is closed and the block upright.
TEST(BlockOutOfDrawer, AHiddenDrawerMarkerLeavesTheBlockInTheDrawerAndRestingOnFails) {
  const Ran ran = RunBlockOutOfDrawer("out_marker_hidden");
  EXPECT_EQ(ran.result["result"], "failure");
  EXPECT_EQ(ran.result["goal"], "fail");
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_THAT(MainSteps(ran), ::testing::ElementsAre("open.failure"));
  int manipulations = 0;
  for (const json& line : ran.trace) {
    if (line["kind"] != "manipulate") continue;
    EXPECT_EQ(line["node"], "open") << "only the pull may run";
    EXPECT_EQ(line["output"], "not_found");
    EXPECT_THAT(line["details"]["reason"].get<std::string>(), HasSubstr("no marker with id 7 perceived"));
    ++manipulations;
  }
  EXPECT_EQ(manipulations, 1);
  EXPECT_EQ(GoalCheck(ran, "resting_on [b1, cabinet]")["pass"], false);
  EXPECT_NEAR(BlockBottom(ran), 0.532, 0.005) << "the block should still stand on the drawer's floor";
  EXPECT_EQ(GoalCheck(ran, "upright b1")["pass"], true);
  EXPECT_LT(DrawerOpening(ran), 0.002);
}

}  // namespace
}  // namespace roboflow::run
