// The paper's Fig. 8(c) (scenarios/supported_grasp) on the real simulation:
// the right pick if it can reach the bottle, else a push with the left arm
// towards the right and another look, in a loop. Four runs: no push, one
// push, two pushes, and out of both arms' reach. Each is checked against the
// goal's ground truth (held by the RIGHT gripper, upright) and against what
// the trace says each pick and push did, so that a pass for the wrong world
// (a pick that held the bottle without the pushes, a push that toppled it, the
// left hand still holding it) would show.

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
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const fs::path kTask = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "supported_grasp";

using Ran = testing::TaskRun;
using testing::GoalCheck;
using testing::Transition;

// Seed 0, one of the two seeds the default suite runs these scenarios with.
Ran RunSupportedGrasp(const std::string& scenario) {
  return testing::RunTaskJob(kTask / "supported_grasp.flow.yaml", kTask / (scenario + ".scenario.yaml"), 0,
                             "scratch_supported_grasp", scenario);
}

// The manipulate nodes the run went through, with their outputs, in order.
std::vector<std::string> Manipulations(const Ran& ran) {
  std::vector<std::string> done;
  for (const json& line : ran.trace) {
    if (line["kind"] == "manipulate") {
      done.push_back(line["node"].get<std::string>() + "." + line["output"].get<std::string>());
    }
  }
  return done;
}

// The trace lines of every transition through `node`, in order.
std::vector<json> TransitionsThrough(const Ran& ran, const std::string& node) {
  std::vector<json> lines;
  for (const json& line : ran.trace) {
    if (line["node"] == node) lines.push_back(line);
  }
  return lines;
}

// Where a manipulate perceived the bottle it matched (base frame, m): what
// the robot saw, to show that each push moved the bottle to the right.
double PerceivedBottleY(const json& manipulate) {
  const json& details = manipulate["details"];
  const int index = details["assignment"][0]["object"].get<int>();
  return details["perception"]["objects"][index]["position"][1].get<double>();
}

// The ground truth: held between the right gripper's fingers, touching
// nothing else, and standing upright.
void ExpectHeldUprightByTheRightGripper(const Ran& ran) {
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "pass");
  EXPECT_EQ(ran.result["expected"], true);
  const json& held = GoalCheck(ran, "held bottle");
  EXPECT_EQ(held["pass"], true);
  EXPECT_THAT(held["reason"].get<std::string>(), HasSubstr("between the right gripper's fingers"));
  EXPECT_THAT(held["reason"].get<std::string>(), HasSubstr("touches nothing else"));
  EXPECT_EQ(GoalCheck(ran, "upright bottle")["pass"], true);
}

TEST(SupportedGrasp, WithinTheRightArmsReachThePickHoldsTheBottleWithoutAPush) {
  const Ran ran = RunSupportedGrasp("no_push");
  ExpectHeldUprightByTheRightGripper(ran);
  EXPECT_THAT(Manipulations(ran), ElementsAre("clear_left.success", "pick_right.success"));
}

// 50 cm left: the pick is refused before any motion (IK), one push moves the
// bottle about 10 cm to the right, and the next pick holds it.
TEST(SupportedGrasp, OnePushBringsTheBottleIntoTheRightArmsReach) {
  const Ran ran = RunSupportedGrasp("one_push");
  ExpectHeldUprightByTheRightGripper(ran);
  EXPECT_THAT(Manipulations(ran), ElementsAre("clear_left.success", "pick_right.unreachable",
                                              "push_left.success", "pick_right.success"));
  const std::vector<json> picks = TransitionsThrough(ran, "pick_right");
  ASSERT_EQ(picks.size(), 2u);
  EXPECT_EQ(picks[0]["details"]["failed_check"], "reachable");
  EXPECT_THAT(picks[0]["details"]["reason"].get<std::string>(), HasSubstr("out of the right arm's reach"));
  const double pushed_by = PerceivedBottleY(picks[0]) - PerceivedBottleY(picks[1]);
  EXPECT_GT(pushed_by, 0.07);
  EXPECT_LT(pushed_by, 0.14);
}

// 59 cm left: after the first push the pick is still unreachable, after the
// second it holds the bottle, which stayed upright through both pushes.
TEST(SupportedGrasp, TwoPushesBringTheBottleIntoTheRightArmsReach) {
  const Ran ran = RunSupportedGrasp("two_pushes");
  ExpectHeldUprightByTheRightGripper(ran);
  EXPECT_THAT(Manipulations(ran),
              ElementsAre("clear_left.success", "pick_right.unreachable", "push_left.success",
                          "pick_right.unreachable", "push_left.success", "pick_right.success"));
  EXPECT_EQ(ran.result["edges"]["main/push_left.success"], 2);
  const std::vector<json> picks = TransitionsThrough(ran, "pick_right");
  ASSERT_EQ(picks.size(), 3u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(picks[i]["details"]["failed_check"], "reachable") << i;
    EXPECT_GT(PerceivedBottleY(picks[i]) - PerceivedBottleY(picks[i + 1]), 0.07) << i;
  }
  // Every step of both pushes reached its pose: the bottle slid, it did
  // not stop the hand. And each push passed its effect check (verify): the
  // bottle, upright (alike in dims), ended within 3 cm of where the
  // demonstration's push left it relative to where it stood.
  for (const json& push : TransitionsThrough(ran, "push_left")) {
    for (const json& move : push["details"]["moves"]) EXPECT_EQ(move["outcome"], "reached") << move;
    ASSERT_TRUE(push["details"].contains("effect")) << push["details"].dump();
    EXPECT_EQ(push["details"]["effect"]["relative_to"], "bottle");
    EXPECT_LE(push["details"]["effect"]["distance"].get<double>(), 0.03);
  }
}

// The near miss: out of both arms' reach pick and push are unreachable and
// the bottle, untouched and upright, is not held (`upright` alone would pass).
TEST(SupportedGrasp, OutOfBothArmsReachTheProgramFailsAndTheBottleIsNotHeld) {
  const Ran far = RunSupportedGrasp("out_of_reach");
  EXPECT_EQ(far.result["result"], "failure");
  EXPECT_EQ(far.result["goal"], "fail");
  EXPECT_EQ(far.result["expected"], true);
  EXPECT_THAT(Manipulations(far),
              ElementsAre("clear_left.success", "pick_right.unreachable", "push_left.unreachable"));
  EXPECT_THAT(Transition(far, "pick_right")["details"]["reason"].get<std::string>(),
              HasSubstr("out of the right arm's reach"));
  EXPECT_THAT(Transition(far, "push_left")["details"]["reason"].get<std::string>(),
              HasSubstr("out of the left arm's reach"));
  EXPECT_EQ(GoalCheck(far, "upright bottle")["pass"], true);
  const json& held = GoalCheck(far, "held bottle");
  EXPECT_EQ(held["pass"], false);
  EXPECT_THAT(held["reason"].get<std::string>(), HasSubstr("touches table_1"));
}

}  // namespace
}  // namespace roboflow::run
