// Reading what a run wrote, for the procedures tests: whole files, the
// trace's lines, and a fresh scratch folder per test.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace roboflow::run::testing {

inline std::string ReadAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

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
