#pragma once

// What the tasks' end-to-end tests share: one run of a task's program on one
// of its scenarios, and the lookups into its result and trace they all make.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../run/run_files.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/run/job.h"

namespace roboflow::run::testing {

struct TaskRun {
  nlohmann::json result;
  std::vector<nlohmann::json> trace;
};

// Runs `program` on `scenario` with `seed` into a fresh folder `name` under
// `scratch`; the job must end with exit 0 (its outcome is the test's to check).
inline TaskRun RunTaskJob(const std::filesystem::path& program, const std::filesystem::path& scenario,
                          std::uint64_t seed, const std::string& scratch, const std::string& name) {
  RunRequest request;
  request.program = program;
  request.scenario = scenario;
  request.seed = seed;
  const std::filesystem::path out = FreshFolder(scratch, name);
  request.out = out;
  const RunReport report = RunJob(request);
  EXPECT_EQ(report.exit_code, core::kExitOk) << report.diagnostics.FormatAll() << report.result.dump(2);
  return {report.result, TraceLines(out / "trace.jsonl")};
}

// The trace line of the first transition through `node`.
inline const nlohmann::json& Transition(const TaskRun& ran, const std::string& node) {
  for (const nlohmann::json& line : ran.trace) {
    if (line["node"] == node) return line;
  }
  static const nlohmann::json kNone;
  ADD_FAILURE() << "no transition through " << node;
  return kNone;
}

// The result's goal check called `check` ("held c1", "drawer cabinet.drawer_1 open").
inline const nlohmann::json& GoalCheck(const TaskRun& ran, const std::string& check) {
  for (const nlohmann::json& entry : ran.result["goal_checks"]) {
    if (entry["check"] == check) return entry;
  }
  static const nlohmann::json kNone;
  ADD_FAILURE() << "no goal check " << check << " in " << ran.result["goal_checks"];
  return kNone;
}

// How far cabinet.drawer_1 is open at the end, as the goal check
// `{drawer: cabinet.drawer_1, state: closed}` measured it (ground truth: the
// slide joint).
inline double DrawerOpening(const TaskRun& ran) {
  const std::string reason = GoalCheck(ran, "drawer cabinet.drawer_1 closed")["reason"];
  EXPECT_THAT(reason, ::testing::HasSubstr("cabinet.drawer_1 is open by "));
  return std::stod(reason.substr(reason.find(" by ") + 4));
}

// The main graph's edges the run took, in order, without the look
// ("put_in.not_found"). A call's edge is on the line of the callee's
// terminal, so this is where each call returned and with what.
inline std::vector<std::string> MainSteps(const TaskRun& ran) {
  std::vector<std::string> steps;
  for (const nlohmann::json& line : ran.trace) {
    if (!line["edge"].is_string()) continue;
    const std::string edge = line["edge"];
    if (!edge.starts_with("main/") || edge == "main/look.done") continue;
    steps.push_back(edge.substr(5));
  }
  return steps;
}

}  // namespace roboflow::run::testing
