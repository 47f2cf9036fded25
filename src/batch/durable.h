#pragma once

#include <filesystem>
#include <string>
#include <string_view>

// Writing files so that a kill at any moment leaves either the old state or
// the new one. Every function throws std::system_error on failure.
namespace roboflow::batch::durable {

// fsync of one file or folder.
void Sync(const std::filesystem::path& path);
// fsync of every file and folder under `dir`, and `dir` itself.
void SyncTree(const std::filesystem::path& dir);
// Writes `text` to a temporary file beside `file`, fsyncs it, renames it
// over `file` and fsyncs the folder.
void WriteFile(const std::filesystem::path& file, std::string_view text);
// Reads a whole file; throws when it cannot.
std::string ReadFile(const std::filesystem::path& file);

}  // namespace roboflow::batch::durable

namespace roboflow::batch::durable {

// The last `max_lines` lines of a text file, at most `max_bytes` of it; ""
// when it cannot be read.
std::string ReadTail(const std::filesystem::path& file, int max_lines, std::size_t max_bytes);

}  // namespace roboflow::batch::durable
