#include "roboflow/batch/compare.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "batch_dirs.h"

namespace roboflow::batch {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::Scratch;

// The same suite after its files changed: every job has a new id (each hex
// digit of the old one shifted by one).
Manifest Renumbered(Manifest manifest) {
  for (Job& job : manifest.plan.jobs) {
    for (char& digit : job.id) digit = "123456789abcdef0"[digit <= '9' ? digit - '0' : digit - 'a' + 10];
  }
  return manifest;
}

class CompareTest : public ::testing::Test {
 protected:
  void SetUp() override {
    baseline_manifest_ = testing::SuiteManifest(dir_);
    current_manifest_ = Renumbered(baseline_manifest_);
    const std::vector<Job>& before = baseline_manifest_.plan.jobs;
    const std::vector<Job>& after = current_manifest_.plan.jobs;
    for (int i = 0; i < 7; ++i) baseline_.push_back(testing::OkRecord(before[static_cast<size_t>(i)]));
    baseline_[4]["goal"] = "fail";
    baseline_[4]["expected"] = false;
    for (int i : {0, 1, 2, 3, 4, 5, 7}) current_.push_back(testing::OkRecord(after[static_cast<size_t>(i)]));
    // 1: the goal now fails against its expectation.
    current_[1]["result"] = "failure";
    current_[1]["goal"] = "fail";
    current_[1]["expected"] = false;
    // 2: the worker crashed.
    current_[2]["status"] = "crash";
    current_[2]["result"] = nullptr;
    current_[2]["goal"] = nullptr;
    current_[2]["expected"] = false;
    // 3: same verdict by another path.
    current_[3]["edges"] = Record{{"main/look.done", 2}, {"main/pick.not_found", 1}};
    // 4: fixed.
    current_[4]["expected"] = true;
    // 5: unchanged. Job 6 only in the baseline, 7 only in the new folder.
  }

  std::optional<Comparison> Compare() {
    testing::WriteBatchDir(dir_ / "baseline", baseline_manifest_, baseline_);
    testing::WriteBatchDir(dir_ / "new", current_manifest_, current_);
    std::string error;
    std::optional<Comparison> comparison = CompareBatches(dir_ / "baseline", dir_ / "new", error);
    EXPECT_TRUE(comparison) << error;
    return comparison;
  }

  Scratch dir_;
  Manifest baseline_manifest_;
  Manifest current_manifest_;
  std::vector<Record> baseline_;
  std::vector<Record> current_;
};

TEST_F(CompareTest, MatchesJobsByWhatTheyRanNotById) {
  const std::optional<Comparison> comparison = Compare();
  ASSERT_TRUE(comparison);
  ASSERT_EQ(comparison->jobs.size(), 8u);
  EXPECT_EQ(comparison->jobs[0].change, Change::kUnchanged);
  EXPECT_EQ(comparison->jobs[0].baseline->at("job"), baseline_manifest_.plan.jobs[0].id);
  EXPECT_EQ(comparison->jobs[0].current->at("job"), current_manifest_.plan.jobs[0].id);
  EXPECT_EQ(comparison->unchanged, 2);
}

TEST_F(CompareTest, FindsEachKindOfRegression) {
  const std::optional<Comparison> comparison = Compare();
  ASSERT_TRUE(comparison);
  EXPECT_EQ(comparison->regressed, 2);
  const JobComparison& goal = comparison->jobs[1];
  EXPECT_EQ(goal.change, Change::kRegressed);
  EXPECT_THAT(goal.regressions, ElementsAre("goal pass -> fail", "expected true -> false"));
  EXPECT_THAT(goal.other_changes, ElementsAre("result success -> failure"));
  const JobComparison& crash = comparison->jobs[2];
  EXPECT_EQ(crash.change, Change::kRegressed);
  EXPECT_THAT(crash.regressions, ElementsAre("status ok -> crash", "expected true -> false"));
  EXPECT_THAT(crash.other_changes, ElementsAre("goal pass -> null", "result success -> null"));
}

TEST_F(CompareTest, ReportsEdgeCoverageImprovementsAndMembership) {
  const std::optional<Comparison> comparison = Compare();
  ASSERT_TRUE(comparison);
  const JobComparison& edges = comparison->jobs[3];
  EXPECT_EQ(edges.change, Change::kChanged);
  EXPECT_THAT(edges.edges_lost, ElementsAre("main/pick.success"));
  EXPECT_THAT(edges.edges_gained, ElementsAre("main/pick.not_found"));
  EXPECT_EQ(edges.edges.at("main/look.done").baseline, 1);
  EXPECT_EQ(edges.edges.at("main/look.done").current, 2);
  EXPECT_EQ(comparison->jobs[4].change, Change::kImproved);
  EXPECT_THAT(comparison->jobs[4].improvements, ElementsAre("goal fail -> pass", "expected false -> true"));
  EXPECT_EQ(comparison->jobs[6].change, Change::kRemoved);
  EXPECT_EQ(comparison->jobs[7].change, Change::kAdded);
  EXPECT_EQ(comparison->jobs[7].scenario, "scenarios/a.scenario.yaml");
  EXPECT_EQ(comparison->jobs[7].sweep, Record({{"similarity", 0.1}}));
}

TEST_F(CompareTest, TableListsChangedJobsWithReasons) {
  const std::optional<Comparison> comparison = Compare();
  ASSERT_TRUE(comparison);
  const std::string table = ComparisonTable(*comparison, false);
  EXPECT_THAT(table, HasSubstr("REGRESSED  programs/pick_block.flow.yaml  scenarios/a.scenario.yaml  seed 1\n"
                               "           goal pass -> fail\n           expected true -> false\n"
                               "           result success -> failure\n"));
  EXPECT_THAT(table, HasSubstr("CHANGED    programs/pick_block.flow.yaml  scenarios/b.scenario.yaml  seed 1\n"
                               "           edges no longer taken: main/pick.success\n"
                               "           edges newly taken: main/pick.not_found\n"
                               "           edge counts: main/look.done 1 -> 2\n"));
  EXPECT_THAT(table, HasSubstr("ADDED      programs/pick_block.flow.yaml  scenarios/a.scenario.yaml  seed 5 "
                               "similarity 0.1\n           only in the new folder\n"));
  EXPECT_THAT(table, ::testing::Not(HasSubstr("UNCHANGED")));
  EXPECT_THAT(table,
              HasSubstr("8 jobs: 2 regressed, 1 improved, 1 changed, 2 unchanged, 1 added, 1 removed\n"));
  EXPECT_THAT(ComparisonTable(*comparison, true), HasSubstr("UNCHANGED  "));
}

TEST_F(CompareTest, JsonHasSummaryAndPerJobDetails) {
  const std::optional<Comparison> comparison = Compare();
  ASSERT_TRUE(comparison);
  const nlohmann::ordered_json json = ComparisonJson(*comparison);
  EXPECT_EQ(json["summary"]["regressed"], 2);
  EXPECT_EQ(json["jobs"].size(), 8u);
  EXPECT_EQ(json["jobs"][2]["change"], "regressed");
  EXPECT_EQ(json["jobs"][2]["baseline"]["status"], "ok");
  EXPECT_EQ(json["jobs"][2]["new"]["status"], "crash");
  EXPECT_EQ(json["jobs"][3]["edges"]["main/look.done"], nlohmann::ordered_json({1, 2}));
  EXPECT_TRUE(json["jobs"][6]["new"].is_null());
}

TEST_F(CompareTest, AFolderAgainstItselfHasNoChange) {
  testing::WriteBatchDir(dir_ / "baseline", baseline_manifest_, baseline_);
  std::string error;
  const std::optional<Comparison> comparison = CompareBatches(dir_ / "baseline", dir_ / "baseline", error);
  ASSERT_TRUE(comparison) << error;
  EXPECT_EQ(comparison->unchanged, 7);
  EXPECT_EQ(comparison->regressed + comparison->changed + comparison->added + comparison->removed, 0);
}

TEST(CompareErrorTest, NamesTheFolderThatIsNotABatchOutput) {
  Scratch dir;
  std::string error;
  EXPECT_FALSE(CompareBatches(dir / "nope", dir.path(), error));
  EXPECT_EQ(error, (dir / "nope").string() + ": not a folder");
}

TEST(WilsonIntervalTest, MatchesTheClosedFormAndStaysInsideZeroToOne) {
  const RateInterval none = WilsonInterval(0, 10);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.2775, 1e-4);
  const RateInterval all = WilsonInterval(10, 10);
  EXPECT_NEAR(all.low, 0.7225, 1e-4);
  EXPECT_EQ(all.high, 1.0);
  const RateInterval half = WilsonInterval(5, 10);
  EXPECT_NEAR(half.low, 0.2366, 1e-4);
  EXPECT_NEAR(half.high, 0.7634, 1e-4);
  const RateInterval empty = WilsonInterval(0, 0);
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 1.0);
  EXPECT_EQ(RateText(WilsonInterval(18, 20)), "18/20 (90 %, 95 % CI 70\u201397 %)");
  EXPECT_EQ(RateText(empty), "\u2013");
}

// 20 seeds of one scenario without an expectation or goal: a result that
// changes is only `changed` job by job, but the rate as a whole can fall
// beyond chance.
class CompareRatesTest : public ::testing::Test {
 protected:
  void Run(int successes_before, int successes_after) {
    testing::WriteSuite(dir_);
    const auto suite = dir_.Write("many.suite.yaml",
                                  "roboflow_suite: 1\nname: many\nentries:\n"
                                  "  - program: programs/pick_block.flow.yaml\n"
                                  "    scenarios: [scenarios/c.scenario.yaml]\n    seeds: 20\n");
    const PlanResult planned = PlanSuite(suite);
    ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
    const Manifest manifest{*planned.plan, {}, {}};
    ASSERT_EQ(manifest.plan.jobs.size(), 20u);
    std::vector<Record> before, after;
    for (const Job& job : manifest.plan.jobs) {
      Record record = testing::OkRecord(job);
      record["goal"] = nullptr;
      record["result"] = job.seed < static_cast<std::uint64_t>(successes_before) ? "success" : "failure";
      before.push_back(record);
      record["result"] = job.seed < static_cast<std::uint64_t>(successes_after) ? "success" : "failure";
      after.push_back(record);
    }
    testing::WriteBatchDir(dir_ / "baseline", manifest, before);
    testing::WriteBatchDir(dir_ / "new", manifest, after);
    std::string error;
    comparison_ = CompareBatches(dir_ / "baseline", dir_ / "new", error);
    ASSERT_TRUE(comparison_) << error;
  }
  Scratch dir_;
  std::optional<Comparison> comparison_;
};

TEST_F(CompareRatesTest, ARateWhoseIntervalNoLongerOverlapsIsARegression) {
  Run(18, 4);
  EXPECT_EQ(comparison_->regressed, 0);
  EXPECT_EQ(comparison_->changed, 14);
  ASSERT_EQ(comparison_->rates.size(), 1u);
  const RateComparison& rate = comparison_->rates[0];
  EXPECT_EQ(rate.scenario, "scenarios/c.scenario.yaml");
  EXPECT_EQ(rate.baseline.successes, 18);
  EXPECT_EQ(rate.current.successes, 4);
  EXPECT_EQ(rate.verdict, -1);
  EXPECT_EQ(comparison_->rates_regressed, 1);
  EXPECT_THAT(ComparisonTable(*comparison_, false),
              HasSubstr("RATE REGRESSED  programs/pick_block.flow.yaml  scenarios/c.scenario.yaml\n"
                        "                success 18/20 (90 %, 95 % CI 70\u201397 %) -> 4/20 (20 %, 95 % CI "
                        "8\u201342 %)\n"
                        "1 success rates: 1 regressed, 0 improved, 0 overlap the baseline's"));
  const nlohmann::ordered_json json = ComparisonJson(*comparison_);
  EXPECT_EQ(json["summary"]["rates_regressed"], 1);
  EXPECT_EQ(json["rates"][0]["verdict"], "regressed");
  EXPECT_EQ(json["rates"][0]["new"]["successes"], 4);
}

// A near miss: 11/20 -> 9/20 is within chance, not a regression.
TEST_F(CompareRatesTest, OverlappingIntervalsAreNoVerdict) {
  Run(11, 9);
  ASSERT_EQ(comparison_->rates.size(), 1u);
  EXPECT_EQ(comparison_->rates[0].verdict, 0);
  EXPECT_EQ(comparison_->rates_regressed, 0);
  EXPECT_EQ(comparison_->rates_improved, 0);
}

TEST_F(CompareRatesTest, ARateWhoseIntervalRoseAboveIsAnImprovement) {
  Run(4, 18);
  EXPECT_EQ(comparison_->rates_improved, 1);
  EXPECT_EQ(comparison_->rates_regressed, 0);
}

}  // namespace
}  // namespace roboflow::batch
