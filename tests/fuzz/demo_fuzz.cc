// Fuzz target of demonstration files (scenario::ParseDemo), as `validate`
// and `demo` read them: the demo, the scenario it names (loaded from the
// disk) and the programs its call steps name (checked to exist).
//
// The input's files are written to a scratch folder; inputs whose values
// point outside it (absolute paths, "../.." climbs) are skipped.
//
// Checks: the common diagnostics invariants; diagnostics are deterministic;
// an accepted demo has steps, its scenario and every called program exist,
// and every step is exactly one of the four kinds with its fields set.

#include "fuzz_input.h"
#include "roboflow/scenario/demo.h"
#include "targets.h"

namespace roboflow::fuzz {
namespace {

namespace fs = std::filesystem;

void CheckDemo(const scenario::Demo& demo) {
  std::error_code error;
  if (demo.steps.empty()) Fail("a demo without steps", demo.name);
  if (!fs::is_regular_file(demo.scenario_path, error))
    Fail("the demo's scenario does not exist", demo.scenario);
  for (const scenario::DemoStep& step : demo.steps) {
    if (const auto* call = std::get_if<scenario::DemoCall>(&step.spec)) {
      if (!fs::is_regular_file(call->program_path, error))
        Fail("a called program does not exist", call->program);
    } else if (const auto* go = std::get_if<scenario::DemoNavigate>(&step.spec)) {
      if (go->to.has_value() == go->pose.has_value()) Fail("navigate: to xor pose", demo.name);
    } else if (const auto* taught = std::get_if<scenario::DemoDemonstrate>(&step.spec)) {
      if (taught->poses.empty() || taught->action.empty())
        Fail("demonstrate without poses or action", demo.name);
    }
  }
}

}  // namespace

void DemoInput(std::string_view input) {
  const InputFiles split = SplitFiles(input, "fuzz.demo.yaml");
  if (!split.usable) return;
  const fs::path folder = ScratchFolder("demo");
  if (ReachesOutside(split, folder)) return;
  WriteFiles(split, folder);
  const fs::path file = folder / split.root;
  const std::string& text = split.files.at(split.root);

  scenario::DemoLoadResult loaded = scenario::ParseDemo(text, file);
  CheckDiagnostics(loaded.diagnostics, loaded.demo.has_value());
  if (CheckDeterminism(input) &&
      scenario::ParseDemo(text, file).diagnostics.FormatAll() != loaded.diagnostics.FormatAll()) {
    Fail("diagnostics differ between two runs", loaded.diagnostics.FormatAll());
  }
  if (loaded.demo) CheckDemo(*loaded.demo);
}

}  // namespace roboflow::fuzz
