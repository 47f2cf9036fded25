#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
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

// A file's text, or why it could not be read.
struct FileText {
  std::optional<std::string> text;
  std::string error;  // e.g. "no such file", set when text is empty
};

// How the loader reads imported program files and action files. Tests and the
// fuzzer substitute an in-memory file system.
using FileReader = std::function<FileText(const std::filesystem::path& file)>;

// Checks one action file named by a manipulate node (rule `action`), reporting
// into `sink` with the action file's own locations. Called once per file.
using ActionChecker =
    std::function<void(const std::filesystem::path& file, std::string_view text, core::DiagnosticSink& sink)>;

struct LoadOptions {
  FileReader read_file;        // empty: ReadTextFile
  ActionChecker check_action;  // empty: CheckActionHeader
};

// Reads a regular file of at most kMaxFileBytes. Devices, pipes and folders
// are refused so that a path like /dev/zero cannot hang validation.
inline constexpr std::uintmax_t kMaxFileBytes = 16u << 20;
FileText ReadTextFile(const std::filesystem::path& file);

// The built-in action check: the file is strict YAML (no duplicate keys) and
// is a mapping whose first key is `roboflow_action`.
void CheckActionHeader(const std::filesystem::path& file, std::string_view text, core::DiagnosticSink& sink);

// Reads, parses and validates a *.flow.yaml file with its imports and checks
// that every manipulate node's action file exists (language.md §3).
LoadResult LoadProgram(const std::filesystem::path& file);
LoadResult LoadProgram(const std::filesystem::path& file, const LoadOptions& options);

// The same for text already in memory; `file` names it in diagnostics and is
// the base for relative imports and the actions folder.
LoadResult ParseProgram(std::string_view text, const std::filesystem::path& file);
LoadResult ParseProgram(std::string_view text, const std::filesystem::path& file, const LoadOptions& options);

}  // namespace roboflow::lang
