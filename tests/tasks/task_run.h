#pragma once

// What the tasks' end-to-end tests share: one run of a task's program on one
// of its scenarios, and the lookups into its result and trace they all make.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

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

}  // namespace roboflow::run::testing
