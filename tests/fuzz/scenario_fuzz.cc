// Fuzz target of scenario files (scenario::ParseScenario), as `validate`,
// `scene` and `run` read them, and of what `run` does next with one: the
// seeded randomization and the full write-back recorded with each result.
//
// The input's files (meshes the scenario names) are written to a scratch
// folder, because the loader checks that a mesh file exists.
//
// Checks: the common diagnostics invariants (fuzz_input.h); diagnostics are
// deterministic; an accepted scenario written back (ToYaml) parses again to
// the same scenario (ToJson) and the same text; its randomized layout is
// drawn the same way twice and also parses back.

#include "fuzz_input.h"
#include "roboflow/scenario/scenario.h"
#include "targets.h"

namespace roboflow::fuzz {
namespace {

namespace fs = std::filesystem;

void CheckRoundTrip(const scenario::Scenario& scenario, const fs::path& file, std::string_view what) {
  const std::string yaml = scenario::ToYaml(scenario);
  scenario::ScenarioLoadResult reparsed = scenario::ParseScenario(yaml, file);
  if (!reparsed.scenario)
    Fail(std::string(what) + " written back does not parse", reparsed.diagnostics.FormatAll() + yaml);
  if (scenario::ToJson(*reparsed.scenario) != scenario::ToJson(scenario))
    Fail(std::string(what) + " written back parses to another scenario", yaml);
  if (scenario::ToYaml(*reparsed.scenario) != yaml) Fail(std::string(what) + " written twice differs", yaml);
}

}  // namespace

void ScenarioInput(std::string_view input) {
  const InputFiles split = SplitFiles(input, "fuzz.scenario.yaml");
  if (!split.usable) return;
  const fs::path folder = ScratchFolder("scenario");
  WriteFiles(split, folder);
  const fs::path file = folder / split.root;
  const std::string& text = split.files.at(split.root);

  scenario::ScenarioLoadResult loaded = scenario::ParseScenario(text, file);
  CheckDiagnostics(loaded.diagnostics, loaded.scenario.has_value());
  if (CheckDeterminism(input) &&
      scenario::ParseScenario(text, file).diagnostics.FormatAll() != loaded.diagnostics.FormatAll()) {
    Fail("diagnostics differ between two runs", loaded.diagnostics.FormatAll());
  }
  if (!loaded.scenario) return;
  CheckRoundTrip(*loaded.scenario, file, "the scenario");

  const std::uint64_t job_seed = input.size();
  const scenario::Scenario randomized = scenario::ApplyRandomization(*loaded.scenario, job_seed);
  if (scenario::ToJson(randomized) !=
      scenario::ToJson(scenario::ApplyRandomization(*loaded.scenario, job_seed)))
    Fail("the same seed gives two layouts", scenario::ToYaml(randomized));
  CheckRoundTrip(randomized, file, "the randomized scenario");
}

}  // namespace roboflow::fuzz
