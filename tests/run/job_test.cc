// A standalone run's job id is the batch's: the same inputs, the same hash,
// names relative to where the run starts.

#include "roboflow/run/job.h"

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/batch/job.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/lang/parser.h"
#include "roboflow/run/inputs.h"
#include "roboflow/test_support/mujoco_warnings.h"
#include "roboflow/test_support/temp_dir.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios";

record::JobInputs InputsOf(const fs::path& program, const fs::path& scenario) {
  lang::LoadResult loaded = lang::LoadProgram(program, ProgramLoadOptions());
  scenario::ScenarioLoadResult scene = scenario::LoadScenario(scenario);
  EXPECT_TRUE(loaded.program && scene.scenario)
      << loaded.diagnostics.FormatAll() << scene.diagnostics.FormatAll();
  if (!loaded.program || !scene.scenario) return {};
  return record::InputsOf(*loaded.program, *scene.scenario);
}

TEST(StandaloneJobId, RunFromTheSuitesFolderIsTheIdTheBatchGivesTheJob) {
  const batch::PlanResult planned = batch::PlanSuite(kScenarios / "default.suite.yaml");
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  int checked = 0;
  for (const batch::Job& job : planned.plan->jobs) {
    if (job.index % 10 != 0) continue;  // a few, from every entry's start
    RunRequest request;
    request.program = job.program_path;
    request.scenario = job.scenario_path;
    request.seed = job.seed;
    request.sweep = job.sweep;
    EXPECT_EQ(StandaloneJobId(request, InputsOf(job.program_path, job.scenario_path), kScenarios), job.id)
        << job.program << " on " << job.scenario << " seed " << job.seed;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(StandaloneJobId, ChangesWithAnActionFileAndWithTheSweepValue) {
  test_support::TempDir dir;
  dir.Write("actions/grab.action.yaml", test_support::ActionFileText("grab"));
  const fs::path program = dir.Write("p.flow.yaml", R"(roboflow: 1
name: p
main: main
graphs:
  main:
    start: grab
    nodes:
      grab:
        manipulate: {action: grab}
        outputs: {success: done, not_found: done, unreachable: done, failure: done}
      done: success
)");
  fs::copy_file(kScenarios / "blocks_in_box" / "one_block.scenario.yaml", dir / "s.scenario.yaml");
  RunRequest request;
  request.program = program;
  request.scenario = dir / "s.scenario.yaml";
  const std::string id = StandaloneJobId(request, InputsOf(program, request.scenario), dir.path());
  EXPECT_EQ(id.size(), 12u);
  dir.Write("actions/grab.action.yaml", test_support::ActionFileText("grab") + "# retaught\n");
  EXPECT_NE(StandaloneJobId(request, InputsOf(program, request.scenario), dir.path()), id);
  request.sweep.similarity = 0.1;
  EXPECT_NE(StandaloneJobId(request, InputsOf(program, request.scenario), dir.path()), id);
}

TEST(RunJob, ABadInputJobIsNamedByTheFilesItWasGiven) {
  test_support::TempDir dir;
  RunRequest request;
  request.program = dir / "missing.flow.yaml";
  request.scenario = dir / "missing.scenario.yaml";
  const RunReport report = RunJob(request);
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_EQ(report.record.job,
            StandaloneJobId(request, {{request.program}, {request.scenario}}, fs::current_path()));
  EXPECT_EQ(report.result["job"], report.record.job);
  EXPECT_EQ(report.result, record::ToJson(report.record));
}

// MuJoCo's own texts for a full contact and constraint buffer are what
// the run turns into a sim_error: ten boxes dropped on a floor with room for
// 2 contacts and 6 rows.
TEST(BufferOverflowError, MujocosFullBufferWarningsAreTheRunsError) {
  std::string xml = R"(<mujoco><size nconmax="2" njmax="6"/><worldbody><geom type="plane" size="5 5 0.1"/>)";
  for (int i = 0; i < 10; ++i)
    xml += "<body pos=\"" + std::to_string(0.2 * i) +
           " 0 0.049\"><freejoint/><geom type=\"box\" size=\"0.05 0.05 0.05\"/></body>";
  xml += "</worldbody></mujoco>";
  const core::ModelPtr model = core::LoadModelFromXml(xml);
  const core::DataPtr data = core::MakeData(model.get());
  std::vector<std::string> warnings;
  {
    test_support::AllowMujocoWarnings allow;
    mj_step(model.get(), data.get());
    warnings = core::TakeMujocoWarnings();
  }
  const std::optional<std::string> error = BufferOverflowError(warnings, *model);
  ASSERT_TRUE(error) << ::testing::PrintToString(warnings);
  EXPECT_THAT(*error, ::testing::StartsWith(
                          "MuJoCo's preallocated buffers overflowed (this world has nconmax 2, njmax 6): "));
  EXPECT_THAT(*error, ::testing::HasSubstr("nconmax"));
  // Other warnings are not about the buffers.
  EXPECT_FALSE(
      BufferOverflowError({"Inertia matrix is too close to singular at DOF 3. Check model."}, *model));
  EXPECT_FALSE(BufferOverflowError({}, *model));
}

}  // namespace
}  // namespace roboflow::run
