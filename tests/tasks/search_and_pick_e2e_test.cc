// The user study's creation task (scenarios/search_and_pick) on the real
// simulation, three runs: the block far to the left is found by the second
// look and held by the left gripper; found only at the second place after a
// drive; found nowhere, where the program fails after six looks that each
// end in not_found and the robot stands at the last place with nothing
// moved. Outcomes are checked against the goal's ground truth and against
// what the trace says each look perceived, so a pass for the wrong world
// (the wrong block, the wrong arm, a search that never drove) would show.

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

const fs::path kTask = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "search_and_pick";

using Ran = testing::TaskRun;
using testing::GoalCheck;
using testing::Transition;

// Seed 1, as the default suite runs these scenarios.
Ran RunSearch(const std::string& scenario) {
  return testing::RunTaskJob(kTask / "search_and_pick.flow.yaml", kTask / (scenario + ".scenario.yaml"), 1,
                             "scratch_search_and_pick", scenario);
}

// The manipulate nodes the run went through, with their outputs, in order.
std::vector<std::string> Picks(const Ran& ran) {
  std::vector<std::string> picks;
  for (const json& line : ran.trace) {
    if (line["kind"] == "manipulate") {
      picks.push_back(line["node"].get<std::string>() + "." + line["output"].get<std::string>());
    }
  }
  return picks;
}

// The perceived box a successful pick matched its landmark to, in the base
// frame (what the robot saw, not ground truth).
std::vector<double> MatchedPosition(const json& pick) {
  const json& details = pick["details"];
  const int index = details["assignment"][0]["object"].get<int>();
  for (const json& object : details["perception"]["objects"]) {
    if (object["index"] == index) return object["position"].get<std::vector<double>>();
  }
  ADD_FAILURE() << "matched object " << index << " not among the perceived ones: " << details.dump(2);
  return {0, 0, 0};
}

// The block 0.7 m to the left: the look ahead sees only the bottle (the
// closest perceived object is the bottle, far off the block's dims), the
// look left finds the block there and the left hand holds it; the bottle
// was not touched.
TEST(SearchAndPick, TheLookLeftFindsTheBlockAndTheLeftHandHoldsIt) {
  const Ran ran = RunSearch("found_left");
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "pass");
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_EQ(Picks(ran), (std::vector<std::string>{"pick_ahead.not_found", "pick_left.success"}));
  const json& ahead = Transition(ran, "pick_ahead")["details"];
  EXPECT_EQ(ahead["failed_check"], "landmarks_present");
  EXPECT_THAT(ahead["reason"].get<std::string>(), HasSubstr("'b1' not found"));
  const std::vector<double> seen = MatchedPosition(Transition(ran, "pick_left"));
  EXPECT_GT(seen[1], 0.6) << "the left look matched something that is not far to the left";
  const json& held = GoalCheck(ran, "held b1");
  EXPECT_EQ(held["pass"], true);
  EXPECT_THAT(held["reason"].get<std::string>(), HasSubstr("left gripper"));
  EXPECT_EQ(GoalCheck(ran, "not_moved bottle")["pass"], true);
  EXPECT_EQ(GoalCheck(ran, "upright bottle")["pass"], true);
  EXPECT_EQ(ran.result["edges"].count("main/go_on.success"), 0u) << ran.result["edges"];
}

// Nothing but the bottle at the first place: three not_found, the drive to
// place_2, and its first look finds the block; the base truly stands at
// place_2 and the right hand holds the block.
TEST(SearchAndPick, AtTheSecondPlaceAfterThreeLooksAndADrive) {
  const Ran ran = RunSearch("second_place");
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "pass");
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_EQ(Picks(ran), (std::vector<std::string>{"pick_ahead.not_found", "pick_left.not_found",
                                                  "pick_right.not_found", "pick_ahead_2.success"}));
  EXPECT_EQ(Transition(ran, "go_on")["output"], "success");
  EXPECT_EQ(GoalCheck(ran, "robot_at place_2")["pass"], true);
  const json& held = GoalCheck(ran, "held b1");
  EXPECT_EQ(held["pass"], true);
  EXPECT_THAT(held["reason"].get<std::string>(), HasSubstr("right gripper"));
}

// The block on a table no look points at: six not_found, the program ends
// at its `nowhere` failure terminal (not `stuck`), the robot searched (it
// stands at place_2) and picked nothing (the block was not moved).
TEST(SearchAndPick, NowhereFailsAfterSixLooksWithNothingPicked) {
  const Ran ran = RunSearch("nowhere");
  EXPECT_EQ(ran.result["result"], "failure");
  EXPECT_EQ(ran.result["goal"], "pass");
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_EQ(Picks(ran), (std::vector<std::string>{"pick_ahead.not_found", "pick_left.not_found",
                                                  "pick_right.not_found", "pick_ahead_2.not_found",
                                                  "pick_left_2.not_found", "pick_right_2.not_found"}));
  for (const json& line : ran.trace) {
    if (line["kind"] != "manipulate") continue;
    EXPECT_EQ(line["details"]["failed_check"], "landmarks_present") << line["node"];
    EXPECT_THAT(line["details"]["reason"].get<std::string>(), HasSubstr("not found")) << line["node"];
  }
  EXPECT_EQ(ran.result["edges"]["main/pick_right_2.not_found"], 1);
  ASSERT_FALSE(ran.trace.empty());
  EXPECT_EQ(ran.trace.back()["node"], "nowhere");
  EXPECT_EQ(GoalCheck(ran, "robot_at place_2")["pass"], true);
  EXPECT_EQ(GoalCheck(ran, "not_moved b1")["pass"], true);
}

}  // namespace
}  // namespace roboflow::run
