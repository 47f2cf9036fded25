// The paper's tabletop and drawer tasks on the real simulation, few and purposeful (each
// run costs seconds): the adaptive grasp takes the side when it can and the
// top when the side is blocked by a fixed object, and fails (the cup not
// held) when the cup is out of reach; three cups end as one upright stack;
// other objects go into the box (object_types). The supported grasp
// (Fig. 8(c)) has its own file, supported_grasp_e2e_test.cc.
// Every outcome is checked against the goal's ground truth and the trace's
// reason, so that a pass for the wrong world would show.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "roboflow/actions/action.h"
#include "roboflow/run/demo_recorder.h"
#include "task_run.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

const fs::path kScenarios = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios";

using Ran = testing::TaskRun;
using testing::GoalCheck;
using testing::Transition;

Ran RunTask(const std::string& task, const std::string& program, const std::string& scenario,
            std::uint64_t seed) {
  return testing::RunTaskJob(kScenarios / task / program, kScenarios / task / (scenario + ".scenario.yaml"),
                             seed, "scratch_tasks", scenario);
}

// Side works: one pick, from the side, and the cup is between the fingers off
// the table (the ground truth of `held`).
TEST(AdaptiveGrasp, TheSidePickHoldsACupWhereItWasTaught) {
  const Ran ran = RunTask("adaptive_grasp", "adaptive_grasp.flow.yaml", "side_works", 0);
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "pass");
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_EQ(Transition(ran, "pick_side")["output"], "success");
  EXPECT_EQ(ran.result["edges"].count("main/pick_top.success"), 0u) << ran.result["edges"];
  const json& held = GoalCheck(ran, "held c1");
  EXPECT_EQ(held["pass"], true);
  EXPECT_THAT(held["reason"].get<std::string>(), HasSubstr("touches nothing else"));
  const json& grasp = Transition(ran, "pick_side")["details"]["moves"][1]["grasp"];
  EXPECT_EQ(grasp["outcome"], "object");
  // A 7 cm cup, squeezed by its 10 cm-tall wall 2 cm above its middle.
  EXPECT_GT(grasp["gap"].get<double>(), 0.055);
  EXPECT_LT(grasp["gap"].get<double>(), 0.075);
}

// A fixed board where the side grasp's finger would go: the side pick is
// unreachable (the planner's collision check against the perceived board),
// the top pick holds the cup.
TEST(AdaptiveGrasp, AFixedBoardBlocksTheSideAndTheTopPickHoldsTheCup) {
  const Ran ran = RunTask("adaptive_grasp", "adaptive_grasp.flow.yaml", "side_blocked", 0);
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "pass");
  const json& side = Transition(ran, "pick_side");
  EXPECT_EQ(side["output"], "unreachable");
  EXPECT_EQ(side["details"]["failed_check"], "collision_free");
  EXPECT_THAT(side["details"]["reason"].get<std::string>(), HasSubstr("no collision-free path"));
  EXPECT_THAT(side["details"]["reason"].get<std::string>(), HasSubstr("r_gripper_l_finger_link"));
  EXPECT_EQ(Transition(ran, "pick_top")["output"], "success");
  EXPECT_EQ(GoalCheck(ran, "held c1")["pass"], true);
}

// The near miss: out of both picks' reach the program fails and the cup is
// not held (it still stands on the table), whatever the picks would claim.
TEST(AdaptiveGrasp, OutOfReachFailsAndTheCupIsNotHeld) {
  const Ran ran = RunTask("adaptive_grasp", "adaptive_grasp.flow.yaml", "out_of_reach", 0);
  EXPECT_EQ(ran.result["result"], "failure");
  EXPECT_EQ(ran.result["goal"], "fail");
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_EQ(Transition(ran, "pick_side")["output"], "unreachable");
  EXPECT_EQ(Transition(ran, "pick_top")["output"], "unreachable");
  const json& held = GoalCheck(ran, "held c1");
  EXPECT_EQ(held["pass"], false);
  EXPECT_THAT(held["reason"].get<std::string>(), HasSubstr("touches table_1"));
}

// Three cups: two puts, then the two cup landmarks no longer match (one
// stack is left), not_found, success; the ground truth has one upright stack.
TEST(StackCups, ThreeCupsEndAsOneUprightStack) {
  const Ran ran = RunTask("stack_cups", "stack_cups.flow.yaml", "three_cups", 0);
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "pass");
  EXPECT_EQ(ran.result["edges"]["main/stack_cup.success"], 2);
  EXPECT_EQ(ran.result["edges"]["main/stack_cup.not_found"], 1);
  EXPECT_EQ(GoalCheck(ran, "stack [c1, c2, c3]")["pass"], true);
}

// The paper's Sec. IV-B.2 (scenarios/object_types): the blocks-in-box program
// with its threshold raised to 0.12 m puts a sponge (a mesh) into the box; a
// 14 cm-tall block matches only thanks to the raised threshold, is lifted,
// slips out while the taught carry drags it over the rim, and stays propped
// on the rim: the near miss, where the ground truth says it is not inside.
TEST(ObjectTypes, ASpongeMeshEndsInTheBoxAndATallBlockSlipsOutOnTheRim) {
  const Ran sponge = RunTask("object_types", "object_types.flow.yaml", "sponge", 0);
  EXPECT_EQ(sponge.result["result"], "success");
  EXPECT_EQ(sponge.result["goal"], "pass");
  EXPECT_EQ(sponge.result["edges"]["main/put_block.success"], 1);
  EXPECT_EQ(sponge.result["edges"]["main/put_block.not_found"], 1);
  EXPECT_EQ(GoalCheck(sponge, "inside [sponge, bin]")["pass"], true);

  const Ran tall = RunTask("object_types", "object_types.flow.yaml", "tall_block", 0);
  EXPECT_EQ(tall.result["result"], "failure");
  EXPECT_EQ(tall.result["goal"], "fail");
  EXPECT_EQ(tall.result["expected"], true);
  const json& put = Transition(tall, "put_block");
  EXPECT_EQ(put["output"], "failure");
  EXPECT_EQ(put["details"]["failed_check"], "slip");
  // Beyond the action's own 0.075 m, within the program's 0.12 m.
  const double dissimilarity = put["details"]["assignment"][0]["dissimilarity"].get<double>();
  EXPECT_GT(dissimilarity, 0.075);
  EXPECT_LT(dissimilarity, 0.12);
  EXPECT_EQ(put["details"]["moves"][1]["grasp"]["outcome"], "object");
  const json& inside = GoalCheck(tall, "inside [tall, bin]");
  EXPECT_EQ(inside["pass"], false);
  EXPECT_THAT(inside["reason"].get<std::string>(), HasSubstr("in bin's frame"));
}

// How far the drawer is open at the end, as the goal check measured it
// (ground truth: the slide joint).
double DrawerOpening(const Ran& ran, const std::string& state) {
  const std::string reason = GoalCheck(ran, "drawer cabinet.drawer_1 " + state)["reason"];
  EXPECT_THAT(reason, HasSubstr("cabinet.drawer_1 is open by "));
  return std::stod(reason.substr(reason.find(" by ") + 4));
}

// The pull taught on a closed drawer, from 10 cm open: the handle is taken
// where the perceived marker says the drawer is, and the drawer ends
// further open (the goal's "open" held at the start already: the opening
// is what shows the pull).
TEST(Drawer, TheTaughtPullOpensAHalfOpenDrawerFurther) {
  const Ran ran = RunTask("drawer", "open_drawer.flow.yaml", "half_open", 0);
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["expected"], true);
  const json& pull = Transition(ran, "open");
  EXPECT_EQ(pull["output"], "success");
  EXPECT_EQ(pull["details"]["moves"][2]["grasp"]["outcome"], "object");
  EXPECT_GT(DrawerOpening(ran, "open"), 0.18);
  EXPECT_EQ(GoalCheck(ran, "not_moved b1")["pass"], true);
}

// Marker 7 behind a card: the pull's landmark is not found, the arm does
// not move, the drawer stays shut.
TEST(Drawer, AHiddenMarkerIsNotFoundAndNothingIsPulled) {
  const Ran ran = RunTask("drawer", "open_drawer.flow.yaml", "marker_hidden", 0);
  EXPECT_EQ(ran.result["result"], "failure");
  EXPECT_EQ(ran.result["expected"], true);
  const json& pull = Transition(ran, "open");
  EXPECT_EQ(pull["output"], "not_found");
  EXPECT_THAT(pull["details"]["reason"].get<std::string>(), HasSubstr("no marker with id 7 perceived"));
  EXPECT_FALSE(pull["details"].contains("moves"));
  EXPECT_LT(DrawerOpening(ran, "closed"), 0.002);
}

// The push taught from 20 cm open, relative to the cabinet (its marker
// card): as taught and from the slide's full travel it ends with the drawer
// shut, not a fixed distance further in (the hand pushes the drawer along,
// which the arm's planner leaves out of the push's moves: without that the
// forearm "collides" with the drawer where it stands before the push). The near miss: without the card
// nothing is pushed and the closed check fails, the drawer 20 cm open.
TEST(Drawer, ThePushShutsAFullyOpenDrawerAndWithoutItsLandmarkTheCheckFails) {
  for (const char* scenario : {"close_demo", "close_fully_open"}) {
    const Ran shut = RunTask("drawer", "close_drawer.flow.yaml", scenario, 0);
    EXPECT_EQ(shut.result["result"], "success") << scenario;
    EXPECT_EQ(shut.result["goal"], "pass") << scenario;
    EXPECT_LT(DrawerOpening(shut, "closed"), 0.005) << scenario;
    // The push's effect check (verify) saw marker 7 where the demonstration
    // left it.
    const json& push = Transition(shut, "close");
    EXPECT_LE(push["details"]["effect"]["distance"].get<double>(), 0.01) << scenario;
  }
  const Ran open = RunTask("drawer", "close_drawer.flow.yaml", "close_no_card", 0);
  EXPECT_EQ(open.result["result"], "failure");
  EXPECT_EQ(Transition(open, "close")["output"], "not_found");
  EXPECT_EQ(open.result["goal"], "fail");
  EXPECT_EQ(open.result["expected"], true);
  EXPECT_NEAR(DrawerOpening(open, "closed"), 0.2, 0.005);
}

// A set_drawer event (docs/scenarios.md "events") opens the shut drawer
// 20 cm once the robot has entered its first node: the push still shuts it.
// That the event did open it shows in what the robot perceived before the
// push: marker 7 on the drawer's front, 20 cm nearer than the shut front.
TEST(Drawer, ADrawerOpenedByAnEventDuringTheRunIsPushedShut) {
  const Ran ran = RunTask("drawer", "close_drawer.flow.yaml", "close_opened_by_event", 0);
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "pass") << ran.result["goal_checks"].dump(2);
  EXPECT_EQ(ran.result["expected"], true);
  ASSERT_EQ(ran.result["events"].size(), 1u);
  EXPECT_EQ(ran.result["events"][0]["ok"], true);
  EXPECT_EQ(ran.result["events"][0]["action"], "set_drawer cabinet.drawer_1 to 0.2 m");
  EXPECT_LT(DrawerOpening(ran, "closed"), 0.005);
  // The cabinet's front is at x = 1.05 - 0.25 = 0.80 in W, the robot at the
  // origin facing +x: the opened drawer's front stands at 0.60.
  const json& push = Transition(ran, "close");
  std::optional<double> marker_x;
  for (const json& marker : push["details"]["perception"]["markers"]) {
    if (marker["id"] == 7) marker_x = marker["position"][0].get<double>();
  }
  ASSERT_TRUE(marker_x.has_value()) << push["details"]["perception"]["markers"].dump();
  EXPECT_NEAR(*marker_x, 0.60, 0.02);
}

// The push's effect (docs/procedures.md "manipulate", step 5): recorded
// by `roboflow demo` as where the drawer's marker 7 ended, shut, relative to
// the marker card m3 (the committed action is that recording with `verify:
// true` switched on). Replayed, the push passes the check from 20 and 30 cm
// (above); the near miss `close_reopened`: every move is reached, but the
// drawer is pulled 10 cm open again while the hand backs off, and the check
// sees it: failure, failed_check effect, and the goal (ground truth) agrees.
TEST(Drawer, TheRecordedPushEffectCatchesADrawerLeftOpen) {
  const fs::path folder = testing::FreshFolder("scratch_tasks", "push_effect");
  for (const char* file : {"close_drawer.demo.yaml", "close_demo.scenario.yaml"})
    fs::copy_file(kScenarios / "drawer" / file, folder / file);
  const DemoReport demo = RecordDemo({folder / "close_drawer.demo.yaml", std::nullopt});
  ASSERT_EQ(demo.exit_code, 0) << demo.diagnostics.FormatAll();
  const actions::ActionLoadResult recorded =
      actions::LoadAction(folder / "actions" / "push_drawer.action.yaml");
  const actions::ActionLoadResult committed =
      actions::LoadAction(kScenarios / "drawer" / "actions" / "push_drawer.action.yaml");
  ASSERT_TRUE(recorded.action && committed.action) << recorded.diagnostics.FormatAll();
  ASSERT_TRUE(recorded.action->effect);
  EXPECT_EQ(recorded.action->effect->object_marker, 7);
  EXPECT_EQ(recorded.action->effect->relative_to, "m3");
  EXPECT_EQ(recorded.action->effect->position, committed.action->effect->position);
  EXPECT_FALSE(recorded.action->verify);
  EXPECT_TRUE(committed.action->verify);

  const Ran reopened = RunTask("drawer", "close_drawer.flow.yaml", "close_reopened", 0);
  EXPECT_EQ(reopened.result["result"], "failure");
  EXPECT_EQ(reopened.result["goal"], "fail");
  EXPECT_EQ(reopened.result["expected"], true);
  const json& push = Transition(reopened, "close");
  EXPECT_EQ(push["output"], "failure");
  EXPECT_EQ(push["details"]["failed_check"], "effect");
  for (const json& move : push["details"]["moves"]) EXPECT_EQ(move["outcome"], "reached") << move.dump();
  EXPECT_THAT(push["details"]["reason"].get<std::string>(), HasSubstr("effect: marker 7 is 0.10"));
  EXPECT_NEAR(DrawerOpening(reopened, "closed"), 0.1, 0.005);
}

}  // namespace
}  // namespace roboflow::run
