#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include "roboflow/core/diagnostics.h"
#include "roboflow/lang/program.h"

namespace roboflow::lang {

// The outcome of reading a program file: the compiled program when it is
// valid (warnings may still be present), and every diagnostic found.
struct LoadResult {
  std::optional<Program> program;
  core::DiagnosticSink diagnostics;
};

// Reads, parses and validates a *.flow.yaml file with its imports and checks
// that every manipulate node's action file exists (language.md §3).
LoadResult LoadProgram(const std::filesystem::path& file);

// The same for text already in memory; `file` names it in diagnostics and is
// the base for relative imports and the actions folder.
LoadResult ParseProgram(std::string_view text, const std::filesystem::path& file);

}  // namespace roboflow::lang
