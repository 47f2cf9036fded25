#include "roboflow/scenario/suite.h"

#include <gtest/gtest.h>

namespace roboflow::scenario {
namespace {

const std::filesystem::path kData = SCENARIO_TEST_DATA;
const std::filesystem::path kSuiteFile = kData / "suite" / "x.suite.yaml";

constexpr std::string_view kHead =
    "roboflow_suite: 1\n"
    "name: s\n"
    "entries:\n";

std::string Diagnose(std::string_view text) {
  SuiteLoadResult result = ParseSuite(text, kSuiteFile);
  EXPECT_EQ(result.suite.has_value(), !result.diagnostics.has_errors());
  std::string all = result.diagnostics.FormatAll();
  const std::string path = kSuiteFile.string() + ":";
  for (size_t at = all.find(path); at != std::string::npos; at = all.find(path)) {
    all.replace(at, path.size(), "x.suite.yaml:");
  }
  return all;
}

std::string Entries(std::string_view entries) { return std::string(kHead) + std::string(entries); }

TEST(LoadSuiteTest, SpecExampleIsAccepted) {
  SuiteLoadResult result = LoadSuite(kData / "suite" / "paper.suite.yaml");
  EXPECT_EQ(result.diagnostics.FormatAll(), "");
  ASSERT_TRUE(result.suite.has_value());
  const Suite& suite = *result.suite;
  EXPECT_EQ(suite.name, "paper");
  ASSERT_EQ(suite.entries.size(), 1u);
  const SuiteEntry& entry = suite.entries[0];
  EXPECT_EQ(entry.program.relative, "blocks_in_box/blocks_in_box.flow.yaml");
  EXPECT_EQ(entry.program.path, kData / "suite" / "blocks_in_box" / "blocks_in_box.flow.yaml");
  // The glob is expanded and sorted.
  ASSERT_EQ(entry.scenarios.size(), 2u);
  EXPECT_EQ(entry.scenarios[0].relative, "blocks_in_box/one_block.scenario.yaml");
  EXPECT_EQ(entry.scenarios[1].relative, "blocks_in_box/two_blocks.scenario.yaml");
  EXPECT_EQ(entry.scenarios[1].path, kData / "suite" / "blocks_in_box" / "two_blocks.scenario.yaml");
  EXPECT_EQ(entry.seeds, (std::vector<std::uint64_t>{0, 1, 2}));
  ASSERT_TRUE(entry.sweep.has_value());
  EXPECT_EQ(entry.sweep->similarity, (std::vector<double>{0.05, 0.075, 0.15}));
  EXPECT_EQ(entry.location.line, 4);
}

TEST(LoadSuiteTest, JobsExpandInAStableOrder) {
  const Suite suite = *LoadSuite(kData / "suite" / "paper.suite.yaml").suite;
  const std::vector<SuiteJob> jobs = ExpandJobs(suite);
  ASSERT_EQ(jobs.size(), 2u * 3u * 3u);
  EXPECT_EQ(jobs[0].scenario.relative, "blocks_in_box/one_block.scenario.yaml");
  EXPECT_EQ(jobs[0].seed, 0u);
  EXPECT_EQ(jobs[0].sweep.similarity, 0.05);
  EXPECT_EQ(jobs[1].sweep.similarity, 0.075);
  EXPECT_EQ(jobs[3].seed, 1u);
  EXPECT_EQ(jobs[9].scenario.relative, "blocks_in_box/two_blocks.scenario.yaml");
  EXPECT_EQ(jobs[17].seed, 2u);
  EXPECT_EQ(jobs[17].sweep.similarity, 0.15);
}

TEST(LoadSuiteTest, SeedListDefaultsAndPlainPaths) {
  SuiteLoadResult result = ParseSuite(Entries("  - program: blocks_in_box/blocks_in_box.flow.yaml\n"
                                              "    scenarios: [blocks_in_box/two_blocks.scenario.yaml, "
                                              "blocks_in_box/*.scenario.yaml]\n"
                                              "    seeds: [7, 3]\n"
                                              "  - program: blocks_in_box/blocks_in_box.flow.yaml\n"
                                              "    scenarios: [./blocks_in_box/one_block.scenario.yaml]\n"),
                                      kSuiteFile);
  ASSERT_TRUE(result.suite.has_value()) << result.diagnostics.FormatAll();
  const Suite& suite = *result.suite;
  // Duplicates removed, sorted; explicit seeds kept as written.
  ASSERT_EQ(suite.entries[0].scenarios.size(), 2u);
  EXPECT_EQ(suite.entries[0].scenarios[0].relative, "blocks_in_box/one_block.scenario.yaml");
  EXPECT_EQ(suite.entries[0].seeds, (std::vector<std::uint64_t>{7, 3}));
  EXPECT_FALSE(suite.entries[0].sweep.has_value());
  EXPECT_EQ(suite.entries[1].seeds, (std::vector<std::uint64_t>{0}));
  EXPECT_EQ(suite.entries[1].scenarios[0].relative, "blocks_in_box/one_block.scenario.yaml");
  const std::vector<SuiteJob> jobs = ExpandJobs(suite);
  ASSERT_EQ(jobs.size(), 5u);
  EXPECT_EQ(jobs[1].seed, 3u);
  EXPECT_FALSE(jobs[4].sweep.similarity.has_value());
}

TEST(LoadSuiteTest, SweepsOfSeveralQuantitiesCombineAsTheirProduct) {
  SuiteLoadResult result = ParseSuite(Entries("  - program: blocks_in_box/blocks_in_box.flow.yaml\n"
                                              "    scenarios: [blocks_in_box/one_block.scenario.yaml]\n"
                                              "    seeds: 2\n"
                                              "    sweep: {sensor_noise: [0, 2], friction: [0.5, 1.5], "
                                              "mass: [4]}\n"),
                                      kSuiteFile);
  ASSERT_TRUE(result.suite.has_value()) << result.diagnostics.FormatAll();
  const Sweep& sweep = *result.suite->entries[0].sweep;
  EXPECT_TRUE(sweep.similarity.empty());
  EXPECT_EQ(sweep.friction, (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(sweep.mass, (std::vector<double>{4}));
  EXPECT_EQ(sweep.sensor_noise, (std::vector<double>{0, 2}));
  // 2 seeds x 2 friction x 1 mass x 2 sensor_noise; per seed, friction
  // varies slowest and sensor_noise fastest (kSweepQuantities order, not
  // the order the keys are written in).
  const std::vector<SuiteJob> jobs = ExpandJobs(*result.suite);
  ASSERT_EQ(jobs.size(), 8u);
  const std::vector<std::string> expected = {
      "friction 0.5, mass 4, sensor_noise 0", "friction 0.5, mass 4, sensor_noise 2",
      "friction 1.5, mass 4, sensor_noise 0", "friction 1.5, mass 4, sensor_noise 2"};
  for (size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(jobs[i].seed, i / 4);
    EXPECT_EQ(SweepPointText(jobs[i].sweep), expected[i % 4]) << i;
    EXPECT_FALSE(jobs[i].sweep.similarity.has_value());
  }
  EXPECT_EQ(jobs[5].sweep.friction, 0.5);
  EXPECT_EQ(jobs[5].sweep.mass, 4.0);
  EXPECT_EQ(jobs[5].sweep.sensor_noise, 2.0);
}

TEST(InvalidSuiteTest, RobustnessSweepValues) {
  const std::string entry =
      "  - program: blocks_in_box/blocks_in_box.flow.yaml\n"
      "    scenarios: [blocks_in_box/one_block.scenario.yaml]\n";
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {friction: [0.5, -1]}\n")),
            "x.suite.yaml:6:29: error[suite]: sweep.friction values must be in [0, 100], not -1\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {mass: [0, 1]}\n")),
            "x.suite.yaml:6:20: error[suite]: sweep.mass values must be in (0, 100], not 0\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {mass: [1, 250]}\n")),
            "x.suite.yaml:6:23: error[suite]: sweep.mass values must be in (0, 100], not 250\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {sensor_noise: [-0.5]}\n")),
            "x.suite.yaml:6:28: error[suite]: sweep.sensor_noise values must be in [0, 100], not -0.5\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {sensor_noise: [.nan]}\n")),
            "x.suite.yaml:6:28: error[suite]: sweep.sensor_noise must be a number, not '.nan'\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {friction: [1, low]}\n")),
            "x.suite.yaml:6:27: error[suite]: sweep.friction must be a number, not 'low'\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {mass: []}\n")),
            "x.suite.yaml:6:19: error[suite]: sweep.mass must be a list of numbers, not a sequence\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {mass: 2}\n")),
            "x.suite.yaml:6:19: error[suite]: sweep.mass must be a list of numbers, not '2'\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {friction: [1, 0.5, 1]}\n")),
            "x.suite.yaml:6:32: error[suite]: sweep.friction value 1 is listed twice\n");
  // Every bad value of every quantity is reported, not only the first.
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {friction: [-1], mass: [0]}\n")),
            "x.suite.yaml:6:24: error[suite]: sweep.friction values must be in [0, 100], not -1\n"
            "x.suite.yaml:6:36: error[suite]: sweep.mass values must be in (0, 100], not 0\n");
}

TEST(InvalidSuiteTest, GlobMatchingNothing) {
  EXPECT_EQ(
      Diagnose(Entries("  - program: blocks_in_box/blocks_in_box.flow.yaml\n"
                       "    scenarios: [kitchen/*.scenario.yaml]\n")),
      "x.suite.yaml:5:17: error[suite]: scenario pattern 'kitchen/*.scenario.yaml' matches no file (looked "
      "for " +
          (kData / "suite" / "kitchen" / "*.scenario.yaml").string() + ")\n");
}

TEST(InvalidSuiteTest, MissingProgram) {
  EXPECT_EQ(Diagnose(Entries("  - program: nowhere.flow.yaml\n"
                             "    scenarios: [blocks_in_box/*.scenario.yaml]\n")),
            "x.suite.yaml:4:14: error[suite]: program file 'nowhere.flow.yaml' not found (looked for " +
                (kData / "suite" / "nowhere.flow.yaml").string() + ")\n");
}

TEST(InvalidSuiteTest, InvalidScenarioIsReported) {
  EXPECT_EQ(Diagnose(Entries("  - program: blocks_in_box/blocks_in_box.flow.yaml\n"
                             "    scenarios: [bad/*.scenario.yaml]\n")),
            "x.suite.yaml:5:17: error[suite]: scenario 'bad/broken.scenario.yaml' (matched by "
            "'bad/*.scenario.yaml') is not valid:\n" +
                (kData / "suite" / "bad" / "broken.scenario.yaml").string() +
                ":3:16: error[scenario]: torso must be within 0..0.33 m, not 0.5\n");
}

TEST(InvalidSuiteTest, SeedsAndSweep) {
  const std::string entry =
      "  - program: blocks_in_box/blocks_in_box.flow.yaml\n"
      "    scenarios: [blocks_in_box/one_block.scenario.yaml]\n";
  EXPECT_EQ(Diagnose(Entries(entry + "    seeds: 0\n")),
            "x.suite.yaml:6:12: error[suite]: seeds must be within 1..100000, not 0\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    seeds: [1, 1]\n")),
            "x.suite.yaml:6:16: error[suite]: seed 1 is listed twice\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {similarity: [0.05, -1]}\n")),
            "x.suite.yaml:6:32: error[suite]: sweep.similarity values must be positive, not -1\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {speed: [1]}\n")),
            "x.suite.yaml:6:13: error[suite]: unknown key 'speed' in sweep (expected one of: friction, mass, "
            "sensor_noise, similarity)\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    sweep: {}\n")),
            "x.suite.yaml:6:12: error[suite]: sweep needs at least one parameter: similarity, friction, mass "
            "or sensor_noise\n");
  EXPECT_EQ(Diagnose(Entries(entry + "    seed: 3\n")),
            "x.suite.yaml:6:5: error[suite]: unknown key 'seed' in suite entry (expected one of: program, "
            "scenarios, seeds, sweep)\n");
}

TEST(InvalidSuiteTest, ShapeAndVersion) {
  EXPECT_EQ(Diagnose(std::string(kHead)),
            "x.suite.yaml:3:1: error[suite]: entries must be a non-empty list\n");
  EXPECT_EQ(Diagnose("roboflow_suite: 3\nname: s\n"),
            "x.suite.yaml:1:17: error[version]: unsupported suite version 3 (this build reads version 1)\n");
  EXPECT_EQ(
      Diagnose(Entries("  - program: blocks_in_box/blocks_in_box.flow.yaml\n"
                       "    scenarios: blocks_in_box/*.scenario.yaml\n")),
      "x.suite.yaml:5:16: error[suite]: scenarios must be a non-empty list of paths or glob patterns\n");
}

}  // namespace
}  // namespace roboflow::scenario
