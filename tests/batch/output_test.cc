#include "roboflow/batch/output.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "batch_dirs.h"

namespace roboflow::batch {
namespace {

using ::testing::HasSubstr;
using testing::Scratch;

TEST(ManifestTest, RoundTripsThroughSuiteYaml) {
  Scratch dir;
  Manifest manifest = testing::SuiteManifest(dir);
  manifest.shard = {2, 3};
  std::filesystem::create_directories(dir / "out");
  std::ofstream(dir / "out/suite.yaml") << ManifestYaml(manifest);
  std::string error;
  const std::optional<Manifest> read = ReadManifest(dir / "out", error);
  ASSERT_TRUE(read) << error;
  EXPECT_EQ(read->plan.suite, "small");
  EXPECT_EQ(read->plan.suite_file, manifest.plan.suite_file);
  EXPECT_EQ(read->shard.index, 2);
  EXPECT_EQ(read->shard.count, 3);
  ASSERT_EQ(read->plan.entries.size(), 2u);
  EXPECT_EQ(read->plan.entries[0].scenarios, manifest.plan.entries[0].scenarios);
  EXPECT_EQ(read->plan.entries[0].seeds, (std::vector<std::uint64_t>{0, 1}));
  EXPECT_EQ(read->plan.entries[1].sweep.similarity, (std::vector<double>{0.05, 0.1}));
  EXPECT_EQ(read->plan.entries[1].program_path, manifest.plan.entries[1].program_path);
  ASSERT_EQ(read->plan.jobs.size(), manifest.plan.jobs.size());
  for (size_t i = 0; i < manifest.plan.jobs.size(); ++i) {
    const Job& a = manifest.plan.jobs[i];
    const Job& b = read->plan.jobs[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.index, b.index);
    EXPECT_EQ(a.entry, b.entry);
    EXPECT_EQ(a.program, b.program);
    EXPECT_EQ(a.scenario, b.scenario);
    EXPECT_EQ(a.program_path, b.program_path);
    EXPECT_EQ(a.scenario_path, b.scenario_path);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.sweep, b.sweep);
    EXPECT_EQ(a.has_expectation, b.has_expectation);
  }
}

TEST(ManifestTest, IsTheSuiteWithGlobsExpandedAndTheJobList) {
  Scratch dir;
  const Manifest manifest = testing::SuiteManifest(dir);
  const std::string yaml = ManifestYaml(manifest);
  EXPECT_THAT(
      yaml, HasSubstr("roboflow_suite: 1\nname: small\nentries:\n  - program: programs/pick_block.flow.yaml\n"
                      "    scenarios:\n      - scenarios/a.scenario.yaml\n      - scenarios/b.scenario.yaml\n"
                      "      - scenarios/c.scenario.yaml\n    seeds: [0, 1]\n"));
  EXPECT_THAT(yaml, HasSubstr("    sweep: {similarity: [0.05, 0.1]}\n"));
  EXPECT_THAT(yaml, HasSubstr("  shard: 1/1\n"));
  EXPECT_THAT(yaml,
              HasSubstr("{job: \"" + manifest.plan.jobs[6].id +
                        "\", index: 6, entry: 1, program: programs/pick_block.flow.yaml, scenario: "
                        "scenarios/a.scenario.yaml, seed: 5, sweep: {similarity: 0.05}, expect: true}"));
}

TEST(ManifestTest, RobustnessSweepsRoundTrip) {
  Scratch dir;
  testing::WriteSuite(dir);
  const auto suite = dir.Write("robust.suite.yaml", R"(roboflow_suite: 1
name: robust
entries:
  - program: programs/pick_block.flow.yaml
    scenarios: [scenarios/a.scenario.yaml]
    sweep: {similarity: [0.05], friction: [0.3, 1.5], sensor_noise: [0, 4]}
)");
  const PlanResult planned = PlanSuite(suite);
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  const Manifest manifest{*planned.plan, {}, {}};
  const std::string yaml = ManifestYaml(manifest);
  EXPECT_THAT(yaml,
              HasSubstr("    sweep: {similarity: [0.05], friction: [0.3, 1.5], sensor_noise: [0, 4]}\n"));
  EXPECT_THAT(yaml, HasSubstr("sweep: {similarity: 0.05, friction: 1.5, sensor_noise: 4}, expect: true}"));
  std::filesystem::create_directories(dir / "out");
  std::ofstream(dir / "out/suite.yaml") << yaml;
  std::string error;
  const std::optional<Manifest> read = ReadManifest(dir / "out", error);
  ASSERT_TRUE(read) << error;
  EXPECT_EQ(read->plan.entries[0].sweep.friction, (std::vector<double>{0.3, 1.5}));
  EXPECT_EQ(read->plan.entries[0].sweep.sensor_noise, (std::vector<double>{0, 4}));
  EXPECT_TRUE(read->plan.entries[0].sweep.mass.empty());
  ASSERT_EQ(read->plan.jobs.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(read->plan.jobs[i].id, manifest.plan.jobs[i].id);
    EXPECT_EQ(read->plan.jobs[i].sweep, manifest.plan.jobs[i].sweep);
  }
}

TEST(ManifestTest, MissingOrForeignSuiteYamlIsAnError) {
  Scratch dir;
  std::string error;
  EXPECT_FALSE(ReadManifest(dir.path(), error));
  EXPECT_THAT(error, HasSubstr((dir / "suite.yaml").string() + ": cannot read the batch's suite.yaml: "));
  dir.Write("suite.yaml", "roboflow_suite: 1\nname: plain\nentries: []\n");
  EXPECT_FALSE(ReadManifest(dir.path(), error));
  EXPECT_THAT(error, HasSubstr("no `batch` key (not written by roboflow batch)"));
}

// Job ids become folder names under jobs/ and anchors in report.html: a
// hand-edited id must not name a path or hold markup.
TEST(ManifestTest, AJobIdThatIsNotTwelveHexDigitsIsAnError) {
  Scratch dir;
  const Manifest manifest = testing::SuiteManifest(dir);
  const std::string yaml = ManifestYaml(manifest);
  const std::string id = manifest.plan.jobs[1].id;
  for (const std::string bad : {"../x", "0123456789AB", "0123456789a", "\\\"><b>"}) {
    std::string text = yaml;
    text.replace(text.find(id), id.size(), bad);
    dir.Write("out/suite.yaml", text);
    std::string error;
    EXPECT_FALSE(ReadManifest(dir / "out", error)) << bad;
    const std::string shown = bad == "\\\"><b>" ? "\"><b>" : bad;
    EXPECT_THAT(error, HasSubstr(": cannot read the batch's suite.yaml: job 2: the id '" + shown +
                                 "' is not 12 lower-case hex digits (as roboflow batch writes it)"));
  }
}

TEST(LoadBatchDirTest, KeepsTheFirstRecordPerJobAndCountsStaleOnes) {
  Scratch dir;
  const Manifest manifest = testing::SuiteManifest(dir);
  const Job& job = manifest.plan.jobs[0];
  Record first = testing::OkRecord(job);
  Record second = first;
  second["status"] = "crash";
  Record stale = first;
  stale["job"] = "ffffffffffff";
  testing::WriteBatchDir(dir / "out", manifest, {first, stale, second});
  std::string error;
  const std::optional<BatchDir> batch = LoadBatchDir(dir / "out", error);
  ASSERT_TRUE(batch) << error;
  ASSERT_EQ(batch->records.size(), 1u);
  EXPECT_EQ(batch->records.at(job.id)["status"], "ok");
  EXPECT_EQ(batch->stale, 1);
  EXPECT_EQ(batch->duplicates, 1);
}

TEST(LoadBatchDirTest, ScopeIsTheShardsJobs) {
  Scratch dir;
  Manifest manifest = testing::SuiteManifest(dir);
  manifest.shard = {3, 3};
  const std::vector<Job> jobs = ScopeJobs(manifest);
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].index, 2);
  EXPECT_EQ(jobs[1].index, 5);
}

}  // namespace
}  // namespace roboflow::batch
