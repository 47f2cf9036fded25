#pragma once

#include <filesystem>
#include <optional>
#include <string>

// Reading a whole file, the one way every module does it: binary (the bytes
// as stored, no newline translation), into memory.
namespace roboflow::core {

// The contents of `file`, or nullopt when it cannot be opened. Callers that
// must refuse devices or huge files check the file's status first
// (lang::ReadTextFile does).
std::optional<std::string> ReadFile(const std::filesystem::path& file);

// The contents of a file that has to be there (the project's own models, a
// test's fixtures); throws std::runtime_error "cannot read FILE" otherwise.
std::string ReadExistingFile(const std::filesystem::path& file);

}  // namespace roboflow::core
