#include "roboflow/batch/record.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixture.h"
#include "roboflow/record/run_record.h"

namespace roboflow::batch {
namespace {

using ::testing::HasSubstr;
using testing::Scratch;
using ::testing::StartsWith;

Job SampleJob(bool has_expectation = true) {
  Job job;
  job.id = "0123456789ab";
  job.program = "blocks/blocks.flow.yaml";
  job.scenario = "blocks/three.scenario.yaml";
  job.seed = 2;
  job.sweep.similarity = 0.075;
  job.has_expectation = has_expectation;
  return job;
}

Record WorkerResult() {
  return Record::parse(R"({"job": null, "suite": null, "program": "/abs/blocks.flow.yaml",
    "scenario": "/abs/three.scenario.yaml", "seed": 2, "sweep": {"similarity": 0.075}, "status": "ok",
    "result": "success", "goal": "pass", "expected": true, "transitions": 14, "sim_time": 212.4,
    "wall_time": 9.8, "steps": 106200, "edges": {"main/put.success": 3}, "outcomes": {"manipulate.success": 3},
    "error": null, "versions": {"roboflow": "0.1.0", "mujoco": "2.2.2"}, "trace": "trace.jsonl",
    "perception_ms": 120})");
}

TEST(MakeRecordTest, KeepsTheWorkersVerdictAndSetsTheBatchFields) {
  WorkerOutcome outcome;
  outcome.result = WorkerResult();
  outcome.exit_code = 0;
  outcome.wall_time = 10.5;
  outcome.has_trace = true;
  const Record record = MakeRecord(SampleJob(), "paper", outcome);
  EXPECT_EQ(RecordLine(record),
            R"({"job":"0123456789ab","suite":"paper","program":"blocks/blocks.flow.yaml",)"
            R"("scenario":"blocks/three.scenario.yaml","seed":2,"sweep":{"similarity":0.075},"status":"ok",)"
            R"("result":"success","goal":"pass","expected":true,"transitions":14,"sim_time":212.4,)"
            R"("wall_time":9.8,"steps":106200,"edges":{"main/put.success":3},)"
            R"("outcomes":{"manipulate.success":3},"error":null,"versions":{"roboflow":"0.1.0",)"
            R"("mujoco":"2.2.2"},"trace":"jobs/0123456789ab/trace.jsonl",)"
            R"("worker":{"exit_code":0,"signal":null,"log":"jobs/0123456789ab/worker.log"},)"
            R"("perception_ms":120})");
}

TEST(MakeRecordTest, ADeadWorkerIsACrashWithItsSignalAndLogTail) {
  WorkerOutcome outcome;
  outcome.signal = 6;
  outcome.result_error = "no result.json";
  outcome.wall_time = 0.25;
  outcome.log_tail = "loading scene\nassertion failed: qpos finite";
  const Record record = MakeRecord(SampleJob(), "paper", outcome);
  EXPECT_EQ(record["status"], "crash");
  EXPECT_EQ(
      record["error"],
      "worker died from SIGABRT (Aborted); last lines of worker.log:\nloading scene\nassertion failed: qpos "
      "finite");
  EXPECT_EQ(record["worker"]["signal"], 6);
  EXPECT_TRUE(record["worker"]["exit_code"].is_null());
  EXPECT_TRUE(record["result"].is_null());
  EXPECT_TRUE(record["goal"].is_null());
  EXPECT_EQ(record["expected"], false);  // the scenario expected something; a crash is not it
  EXPECT_EQ(record["wall_time"], 0.25);
  EXPECT_TRUE(record["trace"].is_null());
  EXPECT_EQ(record["edges"], Record::object());
  EXPECT_TRUE(record["versions"].contains("roboflow"));
}

TEST(MakeRecordTest, WithoutAnExpectationACrashLeavesExpectedNull) {
  WorkerOutcome outcome;
  outcome.signal = 11;
  const Record record = MakeRecord(SampleJob(false), "paper", outcome);
  EXPECT_TRUE(record["expected"].is_null());
  EXPECT_THAT(record["error"].get<std::string>(), StartsWith("worker died from SIGSEGV"));
  EXPECT_THAT(record["error"].get<std::string>(), HasSubstr("worker.log is empty"));
}

TEST(MakeRecordTest, AKilledWorkerIsATimeout) {
  WorkerOutcome outcome;
  outcome.timed_out = true;
  outcome.timeout_s = 1.5;
  outcome.signal = 9;  // ignored: the batch sent it
  outcome.log_tail = "step 1000";
  const Record record = MakeRecord(SampleJob(), "paper", outcome);
  EXPECT_EQ(record["status"], "timeout");
  EXPECT_EQ(record["error"],
            "wall-clock limit of 1.5 s (--timeout) exceeded: the batch killed the worker; last lines of "
            "worker.log:\nstep 1000");
}

TEST(MakeRecordTest, AnExitWithoutAResultIsAnErrorOrACrashByItsCode) {
  WorkerOutcome outcome;
  outcome.exit_code = 3;
  outcome.result_error = "no result.json";
  outcome.log_tail = "scene.yaml:3:1: error[scenario]: bad";
  Record record = MakeRecord(SampleJob(), "paper", outcome);
  EXPECT_EQ(record["status"], "error");
  EXPECT_EQ(record["error"],
            "worker exited with code 3 without a usable result.json (no result.json); last lines of "
            "worker.log:\nscene.yaml:3:1: error[scenario]: bad");
  EXPECT_EQ(record["worker"]["exit_code"], 3);
  outcome.exit_code = 0;
  record = MakeRecord(SampleJob(), "paper", outcome);
  EXPECT_EQ(record["status"], "crash");
}

TEST(MakeRecordTest, AResultWithoutAValidStatusIsAnError) {
  WorkerOutcome outcome;
  outcome.exit_code = 0;
  outcome.result = Record::parse(R"({"status": "fine", "result": "success"})");
  const Record record = MakeRecord(SampleJob(), "paper", outcome);
  EXPECT_EQ(record["status"], "error");
  EXPECT_EQ(record["error"], "worker's result.json has no valid status (got \"fine\")");
  EXPECT_EQ(record["result"], "success");
}

TEST(MakeRecordTest, SweepIsEmptyWithoutOne) {
  Job job = SampleJob();
  job.sweep.similarity.reset();
  WorkerOutcome outcome;
  outcome.result = WorkerResult();
  EXPECT_EQ(MakeRecord(job, "paper", outcome)["sweep"], Record::object());
}

TEST(MakeRecordTest, RobustnessSweepValuesAreTheJobsInTheirOrder) {
  Job job = SampleJob();
  job.sweep.sensor_noise = 0.0;
  job.sweep.friction = 0.3;
  job.sweep.mass = 4.0;
  WorkerOutcome outcome;
  outcome.result = WorkerResult();
  outcome.exit_code = 0;
  const Record record = MakeRecord(job, "robustness", outcome);
  EXPECT_EQ(RecordLine(record["sweep"]),
            R"({"similarity":0.075,"friction":0.3,"mass":4.0,"sensor_noise":0.0})");
  // Read back, written again: the same record.
  const record::ParsedRecord parsed = record::FromJson(record);
  ASSERT_TRUE(parsed.ok()) << parsed.problems.front();
  EXPECT_EQ(parsed.record.sweep, job.sweep);
  EXPECT_EQ(record::ToJson(parsed.record), record);
}

TEST(ResultsFileTest, AppendsOneLinePerRecordAndReadsThemBack) {
  Scratch dir;
  const auto file = dir / "results.jsonl";
  AppendRecord(file, Record{{"job", "a"}, {"status", "ok"}});
  AppendRecord(file, Record{{"job", "b"}, {"status", "crash"}, {"error", "line one\nline two"}});
  EXPECT_EQ(
      testing::ReadText(file),
      "{\"job\":\"a\",\"status\":\"ok\"}\n{\"job\":\"b\",\"status\":\"crash\",\"error\":\"line one\\nline "
      "two\"}\n");
  const ResultsFile results = ReadResults(file, false);
  ASSERT_EQ(results.records.size(), 2u);
  EXPECT_EQ(results.records[1]["error"], "line one\nline two");
  EXPECT_EQ(results.torn_bytes, 0u);
}

TEST(ResultsFileTest, RepairCutsATornLastLine) {
  Scratch dir;
  const auto file = dir.Write("results.jsonl", "{\"job\":\"a\",\"status\":\"ok\"}\n{\"job\":\"b\",\"sta");
  const ResultsFile peek = ReadResults(file, false);
  EXPECT_EQ(peek.records.size(), 1u);
  EXPECT_EQ(peek.torn_bytes, 15u);
  EXPECT_EQ(testing::ReadText(file).size(), 41u);  // untouched without repair
  const ResultsFile repaired = ReadResults(file, true);
  EXPECT_EQ(repaired.torn_bytes, 15u);
  EXPECT_EQ(testing::ReadText(file), "{\"job\":\"a\",\"status\":\"ok\"}\n");
  AppendRecord(file, Record{{"job", "c"}});
  EXPECT_EQ(ReadResults(file, false).records.size(), 2u);
}

TEST(ResultsFileTest, UnreadableCompleteLinesAreReportedAndSkipped) {
  Scratch dir;
  const auto file =
      dir.Write("results.jsonl", "{\"job\":\"a\"}\nnot json\n[1]\n\n{\"status\":\"ok\"}\n{\"job\":\"b\"}\n");
  const ResultsFile results = ReadResults(file, false);
  ASSERT_EQ(results.records.size(), 2u);
  EXPECT_EQ(results.records[1]["job"], "b");
  EXPECT_EQ(results.problems,
            (std::vector<std::string>{
                file.string() + ":2: not a result record (a JSON object with a job id); ignored",
                file.string() + ":3: not a result record (a JSON object with a job id); ignored",
                file.string() + ":5: not a result record (a JSON object with a job id); ignored"}));
}

TEST(ResultsFileTest, MissingFileHasNoRecords) {
  Scratch dir;
  EXPECT_TRUE(ReadResults(dir / "none.jsonl", true).records.empty());
}

TEST(RecordLineTest, InvalidUtf8IsReplacedNotThrown) {
  Record record{{"job", "a"}, {"error", std::string("bad \xff byte")}};
  EXPECT_EQ(RecordLine(record), "{\"job\":\"a\",\"error\":\"bad \xEF\xBF\xBD byte\"}");
}

TEST(RecordFailedTest, StatusAndExpectationDecide) {
  EXPECT_FALSE(RecordFailed(Record{{"status", "ok"}, {"expected", true}}));
  EXPECT_FALSE(RecordFailed(Record{{"status", "ok"}, {"expected", nullptr}, {"goal", "fail"}}));
  EXPECT_TRUE(RecordFailed(Record{{"status", "ok"}, {"expected", false}}));
  EXPECT_TRUE(RecordFailed(Record{{"status", "timeout"}, {"expected", nullptr}}));
}

}  // namespace
}  // namespace roboflow::batch
