#pragma once

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

#include "roboflow/core/diagnostics.h"

// What every fuzz target shares: one input holds several files, the checks a
// target makes on the loaders' results, and the scratch folder that holds the
// files of loaders that read the disk themselves (demo, suite, batch folder).
//
// Input format: files separated by lines "#file NAME", NAME relative to the
// root file's folder, which is root/ in the input's folder (so "../x" names a
// sibling folder, "../../x" nothing). Text before the first such line is the
// root file, named by the target; an input that starts with "#file NAME"
// names its root itself (so that an action's file name can match its `name`).
namespace roboflow::fuzz {

// An invariant of a loader does not hold. Thrown, not aborted: libFuzzer
// reports the uncaught exception with its text as a crash, the regression
// test reports it as a failure naming the input file.
class Violation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void Fail(std::string_view what, std::string_view detail);

struct InputFiles {
  std::string root;                          // the root file, e.g. "root/x.suite.yaml"
  std::map<std::string, std::string> files;  // by name relative to the input's folder, root included
  bool usable = true;                        // false: a name escapes the folder or is absurd
};

InputFiles SplitFiles(std::string_view input, std::string_view default_root);

// A fresh, empty folder of this process (on /dev/shm when it exists), the
// same for every call; its contents are removed first.
std::filesystem::path ScratchFolder(std::string_view target);

// Writes the files under `folder` (created as needed).
void WriteFiles(const InputFiles& input, const std::filesystem::path& folder);

// True when a scalar of one of the YAML files is an absolute path or climbs
// out of `folder` with "..": the loaders would then read (and glob) the real
// file system, which makes a run slow and non-repeatable, not a finding.
bool ReachesOutside(const InputFiles& input, const std::filesystem::path& folder);

// The checks of every loader result: no diagnostic of rule `internal`, no
// empty rule or message, and a result exactly when there are no errors.
void CheckDiagnostics(const core::DiagnosticSink& diagnostics, bool has_result);

// Determinism is checked on one input in eight: a second load of every input
// would halve the executions for a property that fails wholesale.
inline bool CheckDeterminism(std::string_view input) { return input.size() % 8 == 0; }

}  // namespace roboflow::fuzz
