#pragma once

// Batch folders written directly (suite.yaml, results.jsonl, job folders),
// for testing what reads them without running workers.

#include <map>
#include <string>

#include <gtest/gtest.h>

#include "fixture.h"
#include "roboflow/batch/output.h"
#include "roboflow/batch/record.h"

namespace roboflow::batch::testing {

inline Manifest SuiteManifest(const Scratch& dir) {
  const PlanResult planned = PlanSuite(WriteSuite(dir));
  EXPECT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  return Manifest{planned.plan.value_or(Plan{}), {}, {}};
}

// A record as a successful worker and the batch would leave it.
inline Record OkRecord(const Job& job) {
  Record record;
  record["job"] = job.id;
  record["suite"] = "small";
  record["program"] = job.program;
  record["scenario"] = job.scenario;
  record["seed"] = job.seed;
  record["sweep"] = SweepJson(job.sweep);
  record["status"] = "ok";
  record["result"] = "success";
  record["goal"] = "pass";
  record["expected"] = job.has_expectation ? Record(true) : Record(nullptr);
  record["transitions"] = 3;
  record["edges"] = Record{{"main/look.done", 1}, {"main/pick.success", 1}};
  record["error"] = nullptr;
  return record;
}

inline void WriteBatchDir(const std::filesystem::path& dir, const Manifest& manifest,
                          const std::vector<Record>& records) {
  std::filesystem::create_directories(dir / "jobs");
  std::ofstream(dir / "suite.yaml") << ManifestYaml(manifest);
  for (const Record& record : records) {
    AppendRecord(dir / "results.jsonl", record);
    const std::string id = record["job"];
    std::filesystem::create_directories(dir / "jobs" / id);
    std::ofstream(dir / "jobs" / id / "result.json") << record.dump(2) << '\n';
  }
}

}  // namespace roboflow::batch::testing
