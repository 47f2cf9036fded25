// Reading what a run wrote, for the run tests: whole files, the
// trace's lines, and a fresh scratch folder per test.
#pragma once

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "roboflow/core/files.h"

namespace roboflow::run::testing {

// The whole file; empty when it is not there.
inline std::string ReadAll(const std::filesystem::path& file) { return core::ReadFile(file).value_or(""); }

// One JSON value per line of a trace.jsonl.
inline std::vector<nlohmann::json> TraceLines(const std::filesystem::path& file) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(ReadAll(file));
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// An empty folder `name` under `area` in the test's working directory.
inline std::filesystem::path FreshFolder(const std::string& area, const std::string& name) {
  const std::filesystem::path folder = std::filesystem::current_path() / area / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

}  // namespace roboflow::run::testing
