#include "roboflow/batch/job.h"

#include <map>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixture.h"
#include "roboflow/batch/output.h"

namespace roboflow::batch {
namespace {

using ::testing::HasSubstr;
using testing::Scratch;

// The job id itself (the hash, FormatNumber) is tested in tests/record/job_id_test.cc.

TEST(PlanSuiteTest, ExpandsEntriesScenariosSeedsAndSweepInOrder) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const PlanResult result = PlanSuite(suite);
  ASSERT_TRUE(result.plan) << result.diagnostics.FormatAll();
  const Plan& plan = *result.plan;
  EXPECT_EQ(plan.suite, "small");
  EXPECT_EQ(plan.suite_file, std::filesystem::absolute(suite).lexically_normal());
  ASSERT_EQ(plan.jobs.size(), static_cast<size_t>(testing::kSuiteJobs));
  const std::vector<std::tuple<std::string, std::uint64_t, std::optional<double>, int>> expected = {
      {"scenarios/a.scenario.yaml", 0, std::nullopt, 0}, {"scenarios/a.scenario.yaml", 1, std::nullopt, 0},
      {"scenarios/b.scenario.yaml", 0, std::nullopt, 0}, {"scenarios/b.scenario.yaml", 1, std::nullopt, 0},
      {"scenarios/c.scenario.yaml", 0, std::nullopt, 0}, {"scenarios/c.scenario.yaml", 1, std::nullopt, 0},
      {"scenarios/a.scenario.yaml", 5, 0.05, 1},         {"scenarios/a.scenario.yaml", 5, 0.1, 1}};
  std::set<std::string> ids;
  for (size_t i = 0; i < plan.jobs.size(); ++i) {
    const Job& job = plan.jobs[i];
    EXPECT_EQ(job.index, static_cast<int>(i));
    EXPECT_EQ(job.program, "programs/pick_block.flow.yaml");
    EXPECT_EQ(job.scenario, std::get<0>(expected[i]));
    EXPECT_EQ(job.seed, std::get<1>(expected[i]));
    EXPECT_EQ(job.sweep.similarity, std::get<2>(expected[i]));
    EXPECT_EQ(job.entry, std::get<3>(expected[i]));
    EXPECT_EQ(job.program_path, (dir.path() / job.program).lexically_normal());
    EXPECT_EQ(job.has_expectation, job.scenario != "scenarios/c.scenario.yaml");
    EXPECT_TRUE(ids.insert(job.id).second) << "duplicate id " << job.id;
  }
  ASSERT_EQ(plan.entries.size(), 2u);
  EXPECT_EQ(plan.entries[0].scenarios,
            (std::vector<std::string>{"scenarios/a.scenario.yaml", "scenarios/b.scenario.yaml",
                                      "scenarios/c.scenario.yaml"}));
  EXPECT_EQ(plan.entries[1].sweep.similarity, (std::vector<double>{0.05, 0.1}));
}

std::vector<std::string> Ids(const std::filesystem::path& suite) {
  const PlanResult result = PlanSuite(suite);
  EXPECT_TRUE(result.plan) << result.diagnostics.FormatAll();
  std::vector<std::string> ids;
  if (result.plan) {
    for (const Job& job : result.plan->jobs) ids.push_back(job.id);
  }
  return ids;
}

TEST(PlanSuiteTest, SameFilesGiveSameIds) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const std::vector<std::string> first = Ids(suite);
  EXPECT_EQ(Ids(suite), first);
  // Rewriting a file with the same bytes changes nothing either.
  dir.Write("scenarios/b.scenario.yaml", testing::ScenarioText("b", true));
  EXPECT_EQ(Ids(suite), first);
}

// A suite's jobs without the robustness sweep keys keep the ids they had
// before those keys existed: the default suite plans every job recorded in
// results/baseline (written by the batch before them) under the same id.
TEST(PlanSuiteTest, DefaultSuitePlansTheBaselinesJobIds) {
  const std::filesystem::path root = ROBOFLOW_SOURCE_DIR;
  std::string error;
  const std::optional<Manifest> baseline = ReadManifest(root / "results" / "baseline", error);
  ASSERT_TRUE(baseline) << error;
  const PlanResult planned = PlanSuite(root / "scenarios" / "default.suite.yaml");
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  std::map<std::string, const Job*> by_id;
  for (const Job& job : planned.plan->jobs) by_id[job.id] = &job;
  ASSERT_GE(baseline->plan.jobs.size(), 33u);
  for (const Job& old : baseline->plan.jobs) {
    auto found = by_id.find(old.id);
    ASSERT_NE(found, by_id.end()) << "baseline job " << old.id << " (" << old.program << " on "
                                  << old.scenario << " seed " << old.seed << ") is not planned under its id";
    EXPECT_EQ(found->second->program, old.program);
    EXPECT_EQ(found->second->scenario, old.scenario);
    EXPECT_EQ(found->second->seed, old.seed);
    EXPECT_EQ(found->second->sweep, old.sweep);
  }
}

// Sweeping friction, mass and sensor noise adds jobs with ids of their own;
// the entries without them plan the ids they had.
TEST(PlanSuiteTest, RobustnessSweepsAddJobsAndKeepTheOtherIds) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const std::vector<std::string> before = Ids(suite);
  dir.Write("suite.suite.yaml", testing::ReadText(suite) +
                                    "  - program: programs/pick_block.flow.yaml\n"
                                    "    scenarios: [scenarios/b.scenario.yaml]\n"
                                    "    seeds: [5]\n"
                                    "    sweep: {friction: [0.5, 1], mass: [2], sensor_noise: [0, 1]}\n"
                                    "  - program: programs/pick_block.flow.yaml\n"
                                    "    scenarios: [scenarios/b.scenario.yaml]\n"
                                    "    seeds: [5]\n"
                                    "    sweep: {mass: [1]}\n");
  const PlanResult result = PlanSuite(suite);
  ASSERT_TRUE(result.plan) << result.diagnostics.FormatAll();
  const Plan& plan = *result.plan;
  ASSERT_EQ(plan.jobs.size(), before.size() + 4 + 1);
  std::set<std::string> ids;
  for (size_t i = 0; i < plan.jobs.size(); ++i) {
    if (i < before.size()) {
      EXPECT_EQ(plan.jobs[i].id, before[i]) << i;
    }
    EXPECT_TRUE(ids.insert(plan.jobs[i].id).second) << "duplicate id " << plan.jobs[i].id;
  }
  const Job& swept = plan.jobs[before.size() + 1];
  EXPECT_EQ(swept.entry, 2);
  EXPECT_EQ(scenario::SweepPointText(swept.sweep), "friction 0.5, mass 2, sensor_noise 1");
  EXPECT_EQ(plan.entries[2].sweep.friction, (std::vector<double>{0.5, 1}));
  EXPECT_EQ(plan.entries[2].sweep.sensor_noise, (std::vector<double>{0, 1}));
  // A scale of 1 is a job of its own, not the unswept job: its id differs.
  EXPECT_EQ(plan.jobs.back().entry, 3);
  EXPECT_EQ(plan.jobs.back().sweep.mass, 1.0);
}

TEST(PlanSuiteTest, ChangedScenarioChangesOnlyItsJobs) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const std::vector<std::string> before = Ids(suite);
  dir.Write("scenarios/b.scenario.yaml", testing::ScenarioText("b", true) + "# tuned\n");
  const std::vector<std::string> after = Ids(suite);
  ASSERT_EQ(after.size(), before.size());
  for (size_t i = 0; i < before.size(); ++i) {
    const bool is_b = i == 2 || i == 3;
    EXPECT_EQ(before[i] != after[i], is_b) << "job " << i;
  }
}

TEST(PlanSuiteTest, ChangedActionFileOrImportChangesEveryJobOfTheProgram) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const std::vector<std::string> before = Ids(suite);
  dir.Write("programs/actions/pick_block.action.yaml",
            testing::ActionFileText("pick_block") + "# retaught\n");
  const std::vector<std::string> after_action = Ids(suite);
  dir.Write("programs/helpers.flow.yaml", std::string(testing::kHelpers) + "# edited\n");
  const std::vector<std::string> after_import = Ids(suite);
  for (size_t i = 0; i < before.size(); ++i) {
    EXPECT_NE(before[i], after_action[i]);
    EXPECT_NE(after_action[i], after_import[i]);
  }
}

TEST(PlanSuiteTest, InvalidProgramIsReportedWithItsLocation) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  dir.Write("programs/pick_block.flow.yaml", "roboflow: 1\nname: pick_block\nmain: nowhere\ngraphs: {}\n");
  const PlanResult result = PlanSuite(suite);
  EXPECT_FALSE(result.plan);
  const std::string text = result.diagnostics.FormatAll();
  EXPECT_THAT(text,
              HasSubstr(suite.string() + ":4:5: error[suite]: program 'programs/pick_block.flow.yaml' is "
                                         "not valid:"));
  EXPECT_THAT(text, HasSubstr((dir / "programs/pick_block.flow.yaml").string() + ":"));
}

TEST(PlanSuiteTest, InvalidSuiteGivesTheSuiteLoadersDiagnostics) {
  Scratch dir;
  testing::WriteSuite(dir);
  const auto suite =
      dir.Write("bad.suite.yaml",
                "roboflow_suite: 1\nname: bad\nentries:\n  - program: programs/pick_block.flow.yaml\n"
                "    scenarios: [scenarios/none*.scenario.yaml]\n");
  const PlanResult result = PlanSuite(suite);
  EXPECT_FALSE(result.plan);
  EXPECT_THAT(
      result.diagnostics.FormatAll(),
      HasSubstr(suite.string() + ":5:17: error[suite]: scenario pattern 'scenarios/none*.scenario.yaml' "
                                 "matches no file"));
}

TEST(ShardTest, ParsesKOfN) {
  std::string error;
  const std::optional<Shard> shard = ParseShard("2/3", error);
  ASSERT_TRUE(shard) << error;
  EXPECT_EQ(shard->index, 2);
  EXPECT_EQ(shard->count, 3);
}

TEST(ShardTest, RejectsMalformedShards) {
  for (const char* text : {"", "3", "0/3", "4/3", "1/0", "a/b", "1/3x", "-1/3", "1/100001"}) {
    std::string error;
    EXPECT_FALSE(ParseShard(text, error)) << text;
    EXPECT_THAT(error, HasSubstr("--shard")) << text;
  }
  std::string error;
  ParseShard("4/3", error);
  EXPECT_EQ(error, "--shard 4/3: need 1 <= K <= N <= 100000");
  ParseShard("x", error);
  EXPECT_EQ(error, "--shard must be K/N (e.g. 2/3), not 'x'");
}

TEST(ShardTest, SharesPartitionTheJobs) {
  std::vector<Job> jobs(10);
  for (int i = 0; i < 10; ++i) {
    jobs[static_cast<size_t>(i)].index = i;
    jobs[static_cast<size_t>(i)].id = std::to_string(i);
  }
  std::multiset<std::string> seen;
  for (int k = 1; k <= 3; ++k) {
    const std::vector<Job> share = JobsOfShard(jobs, {k, 3});
    EXPECT_EQ(share.size(), k == 1 ? 4u : 3u);
    for (const Job& job : share) seen.insert(job.id);
  }
  EXPECT_EQ(seen.size(), 10u);
  for (const Job& job : jobs) EXPECT_EQ(seen.count(job.id), 1u);
}

}  // namespace
}  // namespace roboflow::batch
