// What a job reads and its id: the hash (pinned), the files of a program
// and of a scenario in the order they are hashed, and how they are named.

#include "roboflow/record/job_id.h"

#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/lang/parser.h"
#include "roboflow/test_support/temp_dir.h"

namespace roboflow::record {
namespace {

namespace fs = std::filesystem;
using test_support::TempDir;

TEST(Fnv1a64Test, MatchesPublishedVectors) {
  // From the FNV reference test suite (isthe.com/chongo/tech/comp/fnv).
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ull);
}

JobIdInput SampleInput() {
  JobIdInput input;
  input.program = "blocks/blocks.flow.yaml";
  input.scenario = "blocks/three.scenario.yaml";
  input.seed = 1;
  input.sweep.similarity = 0.075;
  input.files = {{"blocks/blocks.flow.yaml", "roboflow: 1\n"}, {"blocks/three.scenario.yaml", "x: 1\n"}};
  return input;
}

TEST(JobIdTest, IsTwelveHexDigitsAndStable) {
  const std::string id = JobId(SampleInput());
  EXPECT_EQ(id.size(), 12u);
  EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(JobId(SampleInput()), id);
  // Pinned: a change of the hashed byte string would re-run every finished
  // job of every batch folder, so it must be deliberate (docs/batch.md).
  EXPECT_EQ(id, "04eb2bbd65c4");
}

TEST(JobIdTest, RobustnessSweepValuesArePinnedToo) {
  JobIdInput input = SampleInput();
  input.sweep.friction = 0.3;
  input.sweep.mass = 2.0;
  input.sweep.sensor_noise = 0.0;
  // Pinned like the one above: these ids name finished jobs' folders.
  EXPECT_EQ(JobId(input), "149939d21680");  // checked with a Python implementation of docs/batch.md
}

TEST(JobIdTest, ChangesWithEveryInput) {
  const std::string base = JobId(SampleInput());
  std::set<std::string> ids{base};
  auto vary = [&](auto change) {
    JobIdInput input = SampleInput();
    change(input);
    const std::string id = JobId(input);
    EXPECT_NE(id, base);
    EXPECT_TRUE(ids.insert(id).second) << id;
  };
  vary([](JobIdInput& in) { in.program = "blocks/other.flow.yaml"; });
  vary([](JobIdInput& in) { in.scenario = "blocks/two.scenario.yaml"; });
  vary([](JobIdInput& in) { in.seed = 2; });
  vary([](JobIdInput& in) { in.sweep.similarity = 0.05; });
  vary([](JobIdInput& in) { in.sweep.similarity.reset(); });
  vary([](JobIdInput& in) { in.sweep.friction = 0.5; });
  vary([](JobIdInput& in) { in.sweep.friction = 1.0; });
  vary([](JobIdInput& in) { in.sweep.mass = 1.0; });
  vary([](JobIdInput& in) { in.sweep.sensor_noise = 1.0; });
  vary([](JobIdInput& in) { in.sweep.sensor_noise = 0.0; });
  vary([](JobIdInput& in) {
    in.sweep.friction = 0.5;
    in.sweep.mass = 2.0;
  });
  vary([](JobIdInput& in) { in.files[0].contents += "# comment\n"; });
  vary([](JobIdInput& in) { in.files[1].name = "blocks/renamed.scenario.yaml"; });
  vary([](JobIdInput& in) { in.files.push_back({"blocks/actions/a.action.yaml", ""}); });
}

TEST(JobIdTest, FieldsAreLengthPrefixed) {
  JobIdInput a = SampleInput();
  JobIdInput b = SampleInput();
  a.files = {{"ab", "c"}};
  b.files = {{"a", "bc"}};
  EXPECT_NE(JobId(a), JobId(b));
}

TEST(JobIdInputTest, AFileNamedTwiceIsHashedOnce) {
  JobIdInput input = SampleInput();
  input.AddFile("blocks/blocks.flow.yaml", "other bytes");
  input.AddFile("blocks/actions/a.action.yaml", "a");
  ASSERT_EQ(input.files.size(), 3u);
  EXPECT_EQ(input.files[0].contents, "roboflow: 1\n");
  EXPECT_EQ(input.files[2].name, "blocks/actions/a.action.yaml");
}

TEST(FormatNumberTest, IsShortestRoundTrip) {
  EXPECT_EQ(FormatNumber(0.075), "0.075");
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(2.0), "2");
  EXPECT_EQ(std::stod(FormatNumber(1.0 / 3.0)), 1.0 / 3.0);
}

TEST(JobFileNameTest, IsTheNormalPathRelativeToTheBase) {
  EXPECT_EQ(JobFileName("/suites/blocks/../blocks/a.flow.yaml", "/suites"), "blocks/a.flow.yaml");
  EXPECT_EQ(JobFileName("/elsewhere/s.scenario.yaml", "/suites"), "../elsewhere/s.scenario.yaml");
}

// main imports helpers; both name the action pick, main names put twice.
class ProgramInputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("p/actions/pick.action.yaml", test_support::ActionFileText("pick"));
    dir_.Write("p/actions/put.action.yaml", test_support::ActionFileText("put"));
    dir_.Write("p/helpers.flow.yaml", R"(roboflow: 1
name: helpers
main: fetch
graphs:
  fetch:
    start: pick
    nodes:
      pick:
        manipulate: {action: pick}
        outputs: {success: done, not_found: done, unreachable: done, failure: done}
      done: success
)");
    dir_.Write("p/main.flow.yaml", R"(roboflow: 1
name: main
main: main
imports: [helpers.flow.yaml]
graphs:
  main:
    start: put
    nodes:
      put:
        manipulate: {action: put}
        outputs: {success: again, not_found: done, unreachable: done, failure: done}
      again:
        manipulate: {action: put}
        outputs: {success: pick, not_found: done, unreachable: done, failure: done}
      pick:
        manipulate: {action: pick}
        outputs: {success: done, not_found: done, unreachable: done, failure: done}
      done: success
)");
    lang::LoadResult loaded = lang::LoadProgram(dir_ / "p/main.flow.yaml");
    ASSERT_TRUE(loaded.program) << loaded.diagnostics.FormatAll();
    program_ = std::move(*loaded.program);
  }

  TempDir dir_;
  lang::Program program_;
};

TEST_F(ProgramInputsTest, EachActionFileOnceWithTheFirstNodeNamingIt) {
  const std::vector<ActionFileUse> uses = ActionFiles(program_);
  ASSERT_EQ(uses.size(), 2u);
  EXPECT_EQ(uses[0].file, (dir_ / "p/actions/put.action.yaml").lexically_normal());
  EXPECT_EQ(uses[0].graph->name, "main");
  EXPECT_EQ(uses[0].node->name, "put");
  EXPECT_EQ(uses[1].file, (dir_ / "p/actions/pick.action.yaml").lexically_normal());
  EXPECT_EQ(uses[1].node->name, "pick");
}

TEST_F(ProgramInputsTest, AreTheProgramItsImportsAndItsSortedActions) {
  const std::vector<fs::path> files = ProgramInputs(program_);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0], program_.file);
  EXPECT_EQ(fs::path(files[1]).filename(), "helpers.flow.yaml");
  EXPECT_EQ(files[2].filename(), "pick.action.yaml");
  EXPECT_EQ(files[3].filename(), "put.action.yaml");
  EXPECT_TRUE(files[2].is_absolute());
}

TEST(ScenarioInputsTest, AreTheScenarioAndTheMeshesItsObjectsAndEventsName) {
  TempDir dir;
  dir.Write("meshes/a.obj",
            "v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nv 0 0 0.05\nf 1 "
            "2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n");
  dir.Write("meshes/b.obj",
            "v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nv 0 0 0.05\nf 1 "
            "2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n");
  const fs::path file = dir.Write("s.scenario.yaml", R"(roboflow_scenario: 1
name: meshes
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: mesh, name: a, file: meshes/a.obj, surface: table_1, at: [0.0, 0.0]}
events:
  - {at_time: 1.0, place: {type: mesh, name: b, file: meshes/b.obj, surface: table_1, at: [0.1, 0.2]}}
)");
  const scenario::ScenarioLoadResult loaded = scenario::LoadScenario(file);
  ASSERT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
  const std::vector<fs::path> files = ScenarioInputs(*loaded.scenario);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0], file);
  EXPECT_EQ(files[1].filename(), "a.obj");
  EXPECT_EQ(files[2].filename(), "b.obj");
}

}  // namespace
}  // namespace roboflow::record
