// Fuzz target of suite files, as `validate` and `batch` read them
// (batch::PlanSuite: the suite, every program with its imports and action
// files, every scenario its globs match, hashed into job ids), and of the
// suite.yaml the batch writes from the plan, which `merge` and `compare`
// read back.
//
// The input's files are written to a scratch folder; inputs whose values
// point outside it (absolute paths, "../.." climbs) are skipped, so globs
// only ever match the input's own files.
//
// Checks: the common diagnostics invariants; diagnostics and job ids are
// deterministic; an accepted plan has one job per ExpandJobs entry with
// distinct ids; ManifestYaml's text reads back (ReadManifest) to the same
// entries and jobs.

#include <fstream>
#include <set>

#include "fuzz_input.h"
#include "roboflow/batch/job.h"
#include "roboflow/batch/output.h"
#include "roboflow/scenario/suite.h"
#include "targets.h"

namespace roboflow::fuzz {
namespace {

namespace fs = std::filesystem;

std::string JobText(const batch::Job& job) {
  return job.id + " " + std::to_string(job.index) + " " + std::to_string(job.entry) + " " + job.program +
         " " + job.scenario + " " + std::to_string(job.seed) + " " +
         (job.sweep.empty() ? "-" : scenario::SweepPointText(job.sweep)) + " " +
         (job.has_expectation ? "expect" : "-");
}

std::string PlanText(const batch::Plan& plan) {
  std::string text = plan.suite + "\n";
  for (const batch::PlanEntry& entry : plan.entries) {
    text += entry.program + ":";
    for (const std::string& scenario : entry.scenarios) text += " " + scenario;
    for (std::uint64_t seed : entry.seeds) text += " " + std::to_string(seed);
    for (scenario::SweepQuantity quantity : scenario::kSweepQuantities) {
      for (double value : entry.sweep[quantity])
        text += " " + std::string(scenario::SweepKey(quantity)) + "=" + record::FormatNumber(value);
    }
    text += "\n";
  }
  for (const batch::Job& job : plan.jobs) text += JobText(job) + "\n";
  return text;
}

void CheckPlan(const batch::Plan& plan, const fs::path& suite_file, const fs::path& folder) {
  const std::string text = PlanText(plan);
  const scenario::SuiteLoadResult suite = scenario::LoadSuite(suite_file);
  if (!suite.suite) Fail("PlanSuite accepted a suite LoadSuite rejects", suite.diagnostics.FormatAll());
  if (scenario::ExpandJobs(*suite.suite).size() != plan.jobs.size())
    Fail("not one job per ExpandJobs entry", text);
  std::set<std::string> ids;
  for (const batch::Job& job : plan.jobs) {
    if (!ids.insert(job.id).second) Fail("two jobs share an id", text);
  }

  batch::Manifest manifest;
  manifest.plan = plan;
  const fs::path out = folder / "batch-out";
  fs::create_directories(out);
  const std::string yaml = batch::ManifestYaml(manifest);
  std::ofstream(out / "suite.yaml", std::ios::binary) << yaml;
  std::string error;
  const std::optional<batch::Manifest> read = batch::ReadManifest(out, error);
  if (!read) Fail("the batch's suite.yaml does not read back", error + "\n" + yaml);
  // Paths are absolute in the plan and rebuilt from suite_file when read.
  if (PlanText(read->plan) != text)
    Fail("the batch's suite.yaml reads back to another plan", PlanText(read->plan) + "--\n" + text);
}

}  // namespace

void SuiteInput(std::string_view input) {
  const InputFiles split = SplitFiles(input, "fuzz.suite.yaml");
  if (!split.usable) return;
  const fs::path folder = ScratchFolder("suite");
  if (ReachesOutside(split, folder)) return;
  WriteFiles(split, folder);
  const fs::path file = folder / split.root;

  batch::PlanResult planned = batch::PlanSuite(file);
  CheckDiagnostics(planned.diagnostics, planned.plan.has_value());
  if (CheckDeterminism(input)) {
    batch::PlanResult again = batch::PlanSuite(file);
    if (again.diagnostics.FormatAll() != planned.diagnostics.FormatAll())
      Fail("diagnostics differ between two runs", planned.diagnostics.FormatAll());
    if (planned.plan && (!again.plan || PlanText(*again.plan) != PlanText(*planned.plan)))
      Fail("job ids differ between two runs", PlanText(*planned.plan));
  }
  if (planned.plan) CheckPlan(*planned.plan, file, folder);
}

}  // namespace roboflow::fuzz
