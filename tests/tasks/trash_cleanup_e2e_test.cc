// The paper's Fig. 7(a) trash clean-up (scenarios/trash_cleanup) on the real
// simulation, three runs: a cup on each table ends in the trash can beside
// its table; a cup out of reach is skipped (unreachable) and the robot goes on
// to the next table; a bottle, which is no cup, is left standing where it was.
// The two near misses add a goal check that must fail (the skipped cup, the
// bottle inside a trash can) to the scenario's own, so that a program that
// says `success` while it threw the wrong thing away, or nothing, would show
// in the ground truth.

#include <filesystem>
#include <fstream>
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

const fs::path kTask = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "trash_cleanup";

using Ran = testing::TaskRun;
using testing::GoalCheck;

// Runs the task's program on `scenario_file` with seed 0.
Ran RunScenario(const fs::path& scenario_file, const std::string& name) {
  return testing::RunTaskJob(kTask / "trash_cleanup.flow.yaml", scenario_file, 0, "scratch_trash_cleanup",
                             name);
}

// The task's scenario with `extra_check` put first in its goal and its
// expect dropped (the extra check is built to fail), written next to the
// original so that it reads the same: nothing in these scenarios names a file.
fs::path WithExtraCheck(const std::string& scenario, const std::string& extra_check) {
  std::string text = testing::ReadAll(kTask / (scenario + ".scenario.yaml"));
  const std::string goal = "\ngoal:\n";
  const std::size_t at = text.find(goal);
  EXPECT_NE(at, std::string::npos) << scenario;
  text.insert(at + goal.size(), "  - " + extra_check + "\n");
  const std::size_t expect = text.find("\nexpect:");
  EXPECT_NE(expect, std::string::npos) << scenario;
  text.erase(expect + 1, text.find('\n', expect + 1) - expect);
  const fs::path file =
      testing::FreshFolder("scratch_trash_cleanup", scenario + "_scenario") / "s.scenario.yaml";
  std::ofstream(file) << text;
  return file;
}

// The outputs of every throw_cup (the manipulate node of clear_table), in order.
std::vector<std::string> ThrowOutputs(const Ran& ran) {
  std::vector<std::string> outputs;
  for (const json& line : ran.trace) {
    if (line["graph"] == "clear_table" && line["node"] == "throw_cup") outputs.push_back(line["output"]);
  }
  return outputs;
}

const json& ThrowDetails(const Ran& ran, std::size_t index) {
  std::size_t seen = 0;
  for (const json& line : ran.trace) {
    if (line["graph"] == "clear_table" && line["node"] == "throw_cup" && seen++ == index)
      return line["details"];
  }
  static const json kNone;
  ADD_FAILURE() << "no throw_cup number " << index;
  return kNone;
}

// Both tables: at each, one throw and then not_found (the table is clear);
// each cup lies on the floor of the trash can beside its own table.
TEST(TrashCleanup, ACupOnEachTableEndsInTheTrashCanBesideIt) {
  const Ran ran = RunScenario(kTask / "both_tables.scenario.yaml", "both_tables");
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "pass") << ran.result["goal_checks"].dump(2);
  EXPECT_EQ(ran.result["expected"], true);
  EXPECT_THAT(ThrowOutputs(ran), ElementsAre("success", "not_found", "success", "not_found"));
  EXPECT_EQ(ran.result["edges"]["main/go_1.success"], 1);
  EXPECT_EQ(ran.result["edges"]["main/go_2.success"], 1);
  const json& c1 = GoalCheck(ran, "inside [c1, trash_1]");
  EXPECT_EQ(c1["pass"], true);
  EXPECT_THAT(c1["reason"].get<std::string>(), HasSubstr("trash_1 spans"));
  EXPECT_EQ(GoalCheck(ran, "inside [c2, trash_2]")["pass"], true);
  EXPECT_EQ(GoalCheck(ran, "robot_at table_2")["pass"], true);
  // The second not_found says why: no cup-sized object left on table_2.
  EXPECT_EQ(ThrowDetails(ran, 3)["failed_check"], "landmarks_present");
  EXPECT_THAT(ThrowDetails(ran, 3)["reason"].get<std::string>(), HasSubstr("'c1' not found"));
}

// The near miss: the cup at table_1's far corner is out of the right arm's
// reach (the reachability check, before any motion), the table is left as it
// is and table_2's cup is thrown away. The program ends `success`; the
// ground truth says the skipped cup stands where it was, not in the trash.
TEST(TrashCleanup, ACupOutOfReachIsSkippedAndStaysWhereItWas) {
  const Ran ran = RunScenario(WithExtraCheck("out_of_reach", "{inside: [c1, trash_1]}"), "out_of_reach");
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "fail");
  EXPECT_THAT(ThrowOutputs(ran), ElementsAre("unreachable", "success", "not_found"));
  const json& skipped = ThrowDetails(ran, 0);
  EXPECT_EQ(skipped["failed_check"], "reachable");
  EXPECT_THAT(skipped["reason"].get<std::string>(), HasSubstr("out of the right arm's reach"));
  // It leaves table_1 through the `skipped` terminal; table_2 is then cleared.
  std::vector<std::string> ends;
  for (const json& line : ran.trace) {
    if (line["graph"] == "clear_table" && line["kind"] == "success") ends.push_back(line["node"]);
  }
  EXPECT_THAT(ends, ElementsAre("skipped", "cleared"));
  const json& in_trash = GoalCheck(ran, "inside [c1, trash_1]");
  EXPECT_EQ(in_trash["pass"], false);
  EXPECT_THAT(in_trash["reason"].get<std::string>(), HasSubstr("c1's centre is at [0.990, 0.300"));
  EXPECT_EQ(GoalCheck(ran, "not_moved c1")["pass"], true);
  EXPECT_EQ(GoalCheck(ran, "inside [c2, trash_2]")["pass"], true);
  EXPECT_EQ(GoalCheck(ran, "robot_at table_2")["pass"], true);
}

// No cups: the bottle on table_2 does not match the cup landmark (not_found at
// both tables), and it stands upright where it stood, also after the arms
// untucked on arrival; it is not in the trash can.
TEST(TrashCleanup, ABottleIsNoCupAndIsLeftStanding) {
  const Ran ran = RunScenario(WithExtraCheck("bottle_only", "{inside: [bottle, trash_2]}"), "bottle_only");
  EXPECT_EQ(ran.result["result"], "success");
  EXPECT_EQ(ran.result["goal"], "fail");
  EXPECT_THAT(ThrowOutputs(ran), ElementsAre("not_found", "not_found"));
  // At table_2 the bottle is seen, but it is 20 cm tall: too far from the
  // demonstrated cup's dims to be taken for one.
  EXPECT_THAT(ThrowDetails(ran, 1)["reason"].get<std::string>(),
              HasSubstr("'c1' not found: no perceived object within 0.075 m of dims"));
  for (const json& line : ran.trace) {
    if (line["kind"] == "navigate") {
      EXPECT_EQ(line["output"], "success") << line["details"].dump(2);
    }
  }
  EXPECT_EQ(GoalCheck(ran, "inside [bottle, trash_2]")["pass"], false);
  EXPECT_EQ(GoalCheck(ran, "upright bottle")["pass"], true);
  const json& not_moved = GoalCheck(ran, "not_moved bottle");
  EXPECT_EQ(not_moved["pass"], true);
  EXPECT_THAT(not_moved["reason"].get<std::string>(), HasSubstr("0.000 m from where it started"));
  EXPECT_EQ(GoalCheck(ran, "robot_at table_2")["pass"], true);
}

}  // namespace
}  // namespace roboflow::run
