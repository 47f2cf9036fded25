// The result record: written in the documented field order, read back into
// the same record, unknown fields kept, wrong types reported.

#include "roboflow/record/run_record.h"

#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace roboflow::record {
namespace {

using nlohmann::ordered_json;

std::vector<std::string> Keys(const ordered_json& json) {
  std::vector<std::string> keys;
  for (auto it = json.begin(); it != json.end(); ++it) keys.push_back(it.key());
  return keys;
}

RunRecord Finished() {
  RunRecord r;
  r.job = "3f9c2a1e04b7";
  r.suite = "paper";
  r.program = "blocks_in_box/blocks_in_box.flow.yaml";
  r.scenario = "blocks_in_box/three_blocks.scenario.yaml";
  r.seed = 1;
  r.sweep.similarity = 0.075;
  r.status = RunStatus::kOk;
  r.result = scenario::ProgramResult::kSuccess;
  r.goal = scenario::GoalResult::kPass;
  r.expected = true;
  r.transitions = 14;
  r.sim_time = 212.4;
  r.wall_time = 9.8;
  r.steps = 106200;
  r.edges = {{"main/put_block.success", 3}, {"main/put_block.not_found", 1}, {"main/look_down.done", 4}};
  r.outcomes = {{"manipulate.success", 3}, {"manipulate.not_found", 1}};
  r.versions = Versions{"0.1.0", "2.2.2"};
  r.trace = "jobs/3f9c2a1e04b7/trace.jsonl";
  return r;
}

TEST(RunRecordTest, IsWrittenInTheDocumentedOrder) {
  EXPECT_EQ(ToJson(Finished()).dump(),
            R"({"job":"3f9c2a1e04b7","suite":"paper","program":"blocks_in_box/blocks_in_box.flow.yaml",)"
            R"("scenario":"blocks_in_box/three_blocks.scenario.yaml","seed":1,"sweep":{"similarity":0.075},)"
            R"("status":"ok","result":"success","goal":"pass","expected":true,"transitions":14,)"
            R"("sim_time":212.4,"wall_time":9.8,"steps":106200,)"
            R"("edges":{"main/put_block.success":3,"main/put_block.not_found":1,"main/look_down.done":4},)"
            R"("outcomes":{"manipulate.success":3,"manipulate.not_found":1},"error":null,)"
            R"("versions":{"roboflow":"0.1.0","mujoco":"2.2.2"},"trace":"jobs/3f9c2a1e04b7/trace.jsonl"})");
}

TEST(RunRecordTest, AbsentFieldsAreNullAndTheOptionalOnesFollowInOrder) {
  RunRecord r;
  r.job = "x";
  r.scenario_seed = 7;
  r.video = "video.mp4";
  r.goal_checks = ordered_json::array();
  r.worker = WorkerInfo{0, std::nullopt, "jobs/x/worker.log"};
  r.extra["perception_ms"] = 120;
  const ordered_json json = ToJson(r);
  EXPECT_EQ(Keys(json),
            (std::vector<std::string>{"job",           "suite",       "program",   "scenario",     "seed",
                                      "sweep",         "status",      "result",    "goal",         "expected",
                                      "transitions",   "sim_time",    "wall_time", "steps",        "edges",
                                      "outcomes",      "error",       "versions",  "trace",        "worker",
                                      "scenario_seed", "goal_checks", "video",     "perception_ms"}));
  EXPECT_EQ(json["status"], "error");
  EXPECT_TRUE(json["suite"].is_null());
  EXPECT_EQ(json["sweep"], ordered_json::object());
  EXPECT_EQ(json["edges"], ordered_json::object());
  EXPECT_EQ(json["worker"].dump(), R"({"exit_code":0,"signal":null,"log":"jobs/x/worker.log"})");
}

TEST(RunRecordTest, ReadsBackWhatItWrote) {
  RunRecord r = Finished();
  r.status = RunStatus::kCrash;
  r.result.reset();
  r.goal = scenario::GoalResult::kFail;
  r.expected = false;
  r.error = "worker died from SIGABRT (Aborted)";
  r.worker = WorkerInfo{std::nullopt, 6, "jobs/3f9c2a1e04b7/worker.log"};
  r.scenario_seed = 1;
  r.goal_checks = ordered_json::parse(R"([{"check": "inside [b1, bin]", "pass": false, "reason": "r"}])");
  r.events = ordered_json::array();
  r.images = "images/";
  r.extra["perception_ms"] = 120;
  const ordered_json json = ToJson(r);
  const ParsedRecord parsed = FromJson(json);
  EXPECT_TRUE(parsed.ok()) << ::testing::PrintToString(parsed.problems);
  EXPECT_TRUE(parsed.status_valid);
  EXPECT_EQ(ToJson(parsed.record).dump(), json.dump());
  EXPECT_EQ(parsed.record.status, RunStatus::kCrash);
  EXPECT_EQ(parsed.record.edges, r.edges);
  EXPECT_EQ(parsed.record.worker->signal, 6);
}

TEST(RunRecordTest, MaxRssFollowsTheWorkerAndReadsBack) {
  RunRecord r;
  r.job = "x";
  r.worker = WorkerInfo{0, std::nullopt, "jobs/x/worker.log"};
  r.max_rss_mb = 97.5;
  r.scenario_seed = 7;
  const ordered_json json = ToJson(r);
  const std::vector<std::string> keys = Keys(json);
  const auto worker = std::find(keys.begin(), keys.end(), "worker");
  ASSERT_NE(worker, keys.end());
  EXPECT_EQ(*(worker + 1), "max_rss_mb");
  EXPECT_EQ(*(worker + 2), "scenario_seed");
  EXPECT_EQ(json["max_rss_mb"], 97.5);
  const ParsedRecord parsed = FromJson(json);
  EXPECT_TRUE(parsed.ok());
  EXPECT_EQ(parsed.record.max_rss_mb, 97.5);
  EXPECT_TRUE(parsed.record.extra.empty());
  // A standalone run's result.json has none.
  EXPECT_FALSE(ToJson(RunRecord{}).contains("max_rss_mb"));
  const ParsedRecord wrong =
      FromJson(ordered_json::parse(R"({"job": "a", "status": "ok", "max_rss_mb": "big"})"));
  EXPECT_EQ(wrong.problems, std::vector<std::string>{"`max_rss_mb` is \"big\", not a number"});
}

TEST(RunRecordTest, RobustnessSweepValuesReadBackAndOldRecordsStillRead) {
  RunRecord r = Finished();
  r.sweep.friction = 0.3;
  r.sweep.mass = 2.0;
  r.sweep.sensor_noise = 0.0;
  const ordered_json json = ToJson(r);
  EXPECT_EQ(json["sweep"].dump(), R"({"similarity":0.075,"friction":0.3,"mass":2.0,"sensor_noise":0.0})");
  const ParsedRecord parsed = FromJson(ordered_json::parse(json.dump()));
  ASSERT_TRUE(parsed.ok()) << ::testing::PrintToString(parsed.problems);
  EXPECT_EQ(parsed.record.sweep, r.sweep);
  EXPECT_EQ(ToJson(parsed.record), json);
  // A record written before these keys existed reads as it did.
  const ParsedRecord old = FromJson(ordered_json::parse(R"({"job": "a", "sweep": {"similarity": 0.05},
      "status": "ok"})"));
  ASSERT_TRUE(old.ok());
  EXPECT_EQ(old.record.sweep, (scenario::SweepPoint{0.05, std::nullopt, std::nullopt, std::nullopt}));
  // A hand-edited one is named, not taken.
  const ParsedRecord wrong =
      FromJson(ordered_json::parse(R"({"sweep": {"friction": "low", "speed": 2}, "status": "ok"})"));
  EXPECT_EQ(wrong.problems, (std::vector<std::string>{"`sweep.friction` is \"low\", not a number",
                                                      "`sweep` has an unknown parameter 'speed'"}));
  EXPECT_FALSE(wrong.record.sweep.friction.has_value());
}

TEST(RunRecordTest, KeepsUnknownFieldsInTheirOrder) {
  const ParsedRecord parsed = FromJson(ordered_json::parse(
      R"({"zeta": 1, "job": "a", "status": "ok", "alpha": {"b": [1, 2]}, "test_worker": true})"));
  EXPECT_TRUE(parsed.ok());
  EXPECT_EQ(Keys(parsed.record.extra), (std::vector<std::string>{"zeta", "alpha", "test_worker"}));
  const ordered_json json = ToJson(parsed.record);
  EXPECT_EQ(Keys(json).back(), "test_worker");
  EXPECT_EQ(json["alpha"].dump(), R"({"b":[1,2]})");
}

TEST(RunRecordTest, MissingFieldsAreNullAndWrongTypesAreReported) {
  ParsedRecord parsed = FromJson(ordered_json::parse(R"({"job": "a"})"));
  EXPECT_FALSE(parsed.status_valid);
  EXPECT_EQ(parsed.problems, (std::vector<std::string>{"`status` is missing"}));
  EXPECT_FALSE(parsed.record.transitions);
  EXPECT_TRUE(parsed.record.edges.empty());

  parsed = FromJson(ordered_json::parse(
      R"({"job": "a", "status": "fine", "result": "won", "transitions": "x", "sim_time": "1.5", "expected": 1,
          "edges": {"main/a.done": "two"}, "versions": {"roboflow": "0.1.0"}})"));
  EXPECT_FALSE(parsed.status_valid);
  EXPECT_EQ(parsed.problems,
            (std::vector<std::string>{
                "`status` is \"fine\", not one of ok, timeout, sim_error, error, "
                "crash",
                "`result` is \"won\", not success, failure or null", "`transitions` is \"x\", not an integer",
                "`sim_time` is \"1.5\", not a number", "`expected` is 1, not true or false",
                "`edges` is {\"main/a.done\":\"two\"}, not an object of counts",
                "`versions` is {\"roboflow\":\"0.1.0\"}, not {roboflow, mujoco}"}));
  EXPECT_FALSE(parsed.record.result);
  EXPECT_FALSE(parsed.record.expected);
  EXPECT_EQ(FromJson(ordered_json::array()).problems, (std::vector<std::string>{"[] is not a JSON object"}));
}

TEST(RunStatusTest, NamesReadBack) {
  for (RunStatus status :
       {RunStatus::kOk, RunStatus::kTimeout, RunStatus::kSimError, RunStatus::kError, RunStatus::kCrash}) {
    EXPECT_EQ(ParseRunStatus(RunStatusName(status)), status);
  }
  EXPECT_EQ(RunStatusName(RunStatus::kSimError), "sim_error");
  EXPECT_EQ(RunStatusName(RunStatus::kCrash), "crash");
  EXPECT_EQ(ParseRunStatus("fine"), std::nullopt);
}

TEST(RunRecordTest, FailedMeansNotOkOrNotAsExpected) {
  RunRecord r = Finished();
  EXPECT_FALSE(Failed(r));
  r.expected.reset();
  r.goal = scenario::GoalResult::kFail;
  EXPECT_FALSE(Failed(r));  // no expectation: a failed goal is a result, not a failed check
  r.expected = false;
  EXPECT_TRUE(Failed(r));
  r = Finished();
  r.status = RunStatus::kTimeout;
  EXPECT_TRUE(Failed(r));
}

}  // namespace
}  // namespace roboflow::record
