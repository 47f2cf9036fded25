#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "roboflow/core/diagnostics.h"
#include "roboflow/lang/program.h"

namespace roboflow::authoring {

// One procedure a demonstration shows (scenarios.md §2), in order.
struct ProcedureInstance {
  lang::NodeKind kind = lang::NodeKind::kLookAt;  // look_at, navigate, manipulate or call
  // Matching `kind`. manipulate: `action` (action_file is derived from
  // DemoProgram::file); call: `target` as the program file will say it, "<import>" or
  // "<import>.<graph>" of one of DemoProgram::imports (`graph` is resolved).
  lang::NodeParams params;
  std::string name;               // the node's name; empty: step_<i> (1-based)
  core::SourceLocation location;  // where the demonstration shows it, for diagnostics
};

// A program file the demonstration calls, imported by the default program.
struct ProgramImport {
  std::string path;       // as the program's `imports` will list it, relative to DemoProgram::file
  lang::Program program;  // that file, loaded (lang::LoadProgram)
};

// What a demonstration recorded, for the default program built from it.
struct DemoProgram {
  std::string name;  // the program's name, [a-z][a-z0-9_]*
  std::string description;
  std::filesystem::path file;  // where the program will be written; actions are in <its folder>/actions/
  std::vector<ProcedureInstance> steps;
  std::vector<ProgramImport> imports;
  core::SourceLocation location;  // of the demonstration, for diagnostics about it as a whole
};

struct DefaultProgramResult {
  std::optional<lang::Program> program;  // set when there are no errors
  core::DiagnosticSink diagnostics;
};

// The default program of language.md §5: one graph `main`, linear. Step i's
// success output (`done` for look_at) leads to step i+1, the last step's to
// the success terminal `done`; every other output of every step leads to one
// failure terminal `failed` (only present if some step can fail). A terminal
// name a demonstration already uses gets a numeric suffix. Imported programs'
// graphs are merged under their qualified names, so the result runs and draws
// as it is, and writes (authoring/yaml_writer.h) to a file that loads back to
// the same program. Errors: no steps, bad or repeated node names, params that
// do not match the kind, calls to no import.
DefaultProgramResult BuildDefaultProgram(const DemoProgram& demo);

}  // namespace roboflow::authoring
