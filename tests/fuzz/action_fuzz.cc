// Fuzz target of action files (actions::ParseAction), as `validate`, the
// program validator and `run` read them.
//
// The root file is fuzz/block_to_box.action.yaml unless the input names it
// ("#file NAME" on its first line), since an action's name must match its
// file name. Nothing is read from the disk.
//
// Checks: the common diagnostics invariants; diagnostics are deterministic;
// CheckActionFile (what the program validator uses) reports exactly
// ParseAction's errors; an accepted action is what the loader promises
// (landmarks with positive sorted dims or a marker id in range, steps whose
// frame exists, unit quaternions), and WriteActionYaml's text parses back to
// an action written the same way.

#include <cmath>

#include "fuzz_input.h"
#include "roboflow/actions/action.h"
#include "targets.h"

namespace roboflow::fuzz {
namespace {

namespace fs = std::filesystem;

std::string Errors(const core::DiagnosticSink& sink) {
  std::string errors;
  for (const core::Diagnostic& d : sink.diagnostics()) {
    if (d.severity == core::Severity::kError) errors += d.Format() + "\n";
  }
  return errors;
}

void CheckAction(const actions::Action& action, const std::string& yaml) {
  for (const actions::Landmark& landmark : action.landmarks) {
    if (landmark.dims.has_value() == landmark.marker.has_value()) Fail("landmark: dims xor marker", yaml);
    if (landmark.dims) {
      const auto& d = *landmark.dims;
      if (!(d[0] > 0 && d[1] > 0 && d[2] > 0) || d[0] > d[1])
        Fail("landmark dims not positive and sorted", yaml);
    }
    if (landmark.marker && (*landmark.marker < 0 || *landmark.marker > actions::kMaxMarkerId))
      Fail("marker id out of range", yaml);
  }
  for (const actions::Step& step : action.steps) {
    if (step.frame != actions::kBaseFrame && action.FindLandmark(step.frame) == nullptr)
      Fail("step frame names no landmark", yaml);
    double norm = 0;
    for (double q : step.orientation) norm += q * q;
    if (!(std::abs(std::sqrt(norm) - 1.0) < 1e-9)) Fail("orientation not normalised", yaml);
    for (double p : step.position) {
      if (!std::isfinite(p)) Fail("position not finite", yaml);
    }
  }
}

}  // namespace

void ActionInput(std::string_view input) {
  const InputFiles split = SplitFiles(input, "block_to_box.action.yaml");
  if (!split.usable) return;
  const fs::path file = fs::path("fuzz") / split.root;
  const std::string& text = split.files.at(split.root);

  actions::ActionLoadResult loaded = actions::ParseAction(text, file);
  CheckDiagnostics(loaded.diagnostics, loaded.action.has_value());
  const std::string diagnostics = loaded.diagnostics.FormatAll();
  if (CheckDeterminism(input) && actions::ParseAction(text, file).diagnostics.FormatAll() != diagnostics)
    Fail("diagnostics differ between two runs", diagnostics);
  core::DiagnosticSink checked;
  actions::CheckActionFile(file, text, checked);
  if (checked.FormatAll() != Errors(loaded.diagnostics))
    Fail("CheckActionFile differs from ParseAction's errors", checked.FormatAll() + "--\n" + diagnostics);
  if (!loaded.action) return;

  const std::string yaml = actions::WriteActionYaml(*loaded.action);
  CheckAction(*loaded.action, yaml);
  actions::ActionLoadResult reparsed = actions::ParseAction(yaml, file);
  if (!reparsed.action)
    Fail("the action written back does not parse", reparsed.diagnostics.FormatAll() + yaml);
  if (actions::WriteActionYaml(*reparsed.action) != yaml) Fail("the action written twice differs", yaml);
}

}  // namespace roboflow::fuzz
