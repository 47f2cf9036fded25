#include "fuzz_input.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace roboflow::fuzz {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMarker = "#file ";
// More files or deeper names than any seed has only slow the target down.
constexpr size_t kMaxFiles = 16;
constexpr size_t kMaxNameLength = 120;

// The folder of the root file inside the input's folder: names may climb
// one level out of it ("../other/x.flow.yaml"), never out of the input.
constexpr std::string_view kRootFolder = "root";

// NAME of "#file NAME" as a normalised path relative to the input's folder;
// nullopt for names that leave it, are absolute or hold odd characters.
std::optional<std::string> CleanName(std::string_view name) {
  if (name.empty() || name.size() > kMaxNameLength || name.front() == '/') return std::nullopt;
  for (char c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '-' || c == '.' || c == '/';
    if (!plain) return std::nullopt;
  }
  const fs::path normal = (fs::path(kRootFolder) / std::string(name)).lexically_normal();
  if (normal.empty() || normal.filename().empty() || *normal.begin() == "..") return std::nullopt;
  return normal.string();
}

// Aliases make a YAML tree a graph that can be exponentially larger than its
// text (the loaders reject such "alias bombs"): the walk stops after a
// budget of nodes.
void CollectScalars(const YAML::Node& node, std::vector<std::string>& scalars, int depth, int& budget) {
  if (depth > 64 || --budget < 0) return;
  if (node.IsScalar()) {
    scalars.push_back(node.Scalar());
  } else if (node.IsSequence()) {
    for (const YAML::Node& item : node) CollectScalars(item, scalars, depth + 1, budget);
  } else if (node.IsMap()) {
    for (const auto& item : node) {
      CollectScalars(item.first, scalars, depth + 1, budget);
      CollectScalars(item.second, scalars, depth + 1, budget);
    }
  }
}

bool Escapes(const fs::path& folder, const fs::path& file_folder, std::string_view scalar) {
  if (scalar.empty()) return false;
  if (scalar.front() == '/' || scalar.front() == '~') return true;
  if (scalar.find("..") == std::string_view::npos) return false;
  const fs::path resolved = (file_folder / std::string(scalar)).lexically_normal();
  const std::string inside = (folder.lexically_normal() / "").string();
  return resolved.string().compare(0, inside.size(), inside) != 0;
}

}  // namespace

void Fail(std::string_view what, std::string_view detail) {
  throw Violation("invariant violated: " + std::string(what) + "\n" + std::string(detail));
}

InputFiles SplitFiles(std::string_view input, std::string_view default_root) {
  InputFiles result;
  std::string name = (fs::path(kRootFolder) / std::string(default_root)).string();
  std::string text;
  bool first_line = true;
  bool root_named = false;
  auto flush = [&] {
    if (!root_named) {
      result.root = name;
      root_named = true;
    }
    result.files[name] += text;
    text.clear();
  };
  size_t at = 0;
  while (at <= input.size()) {
    size_t end = input.find('\n', at);
    if (end == std::string_view::npos) end = input.size();
    const std::string_view line = input.substr(at, end - at);
    if (line.starts_with(kMarker)) {
      std::optional<std::string> clean = CleanName(line.substr(kMarker.size()));
      if (!clean || result.files.size() >= kMaxFiles) {
        result.usable = false;
        return result;
      }
      // "#file NAME" on the first line names the root instead of ending it.
      if (!first_line) flush();
      name = *clean;
    } else {
      text.append(line);
      if (end < input.size()) text.push_back('\n');
    }
    first_line = false;
    at = end + 1;
  }
  flush();
  return result;
}

fs::path ScratchFolder(std::string_view target) {
  static const fs::path base = [] {
    std::error_code error;
    const fs::path shm = "/dev/shm";
    const fs::path parent = fs::is_directory(shm, error) ? shm : fs::temp_directory_path();
    return parent / ("roboflow-fuzz-" + std::to_string(::getpid()));
  }();
  static const bool cleanup_registered = [] {
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(base, ignored);
    });
    return true;
  }();
  (void)cleanup_registered;
  const fs::path folder = base / std::string(target);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

void WriteFiles(const InputFiles& input, const fs::path& folder) {
  for (const auto& [name, text] : input.files) {
    const fs::path file = folder / name;
    std::error_code error;
    fs::create_directories(file.parent_path(), error);
    // A name that is also a folder of another name ("a" and "a/b") keeps the
    // folder: the loaders then see a folder where they expect a file.
    if (error || fs::is_directory(file, error)) continue;
    std::ofstream(file, std::ios::binary) << text;
  }
}

bool ReachesOutside(const InputFiles& input, const fs::path& folder) {
  for (const auto& [name, text] : input.files) {
    std::vector<std::string> scalars;
    int budget = 20000;
    try {
      CollectScalars(YAML::Load(text), scalars, 0, budget);
    } catch (const std::exception&) {
      continue;  // not YAML: the loaders read no path from it
    }
    const fs::path file_folder = (folder / name).parent_path();
    for (const std::string& scalar : scalars) {
      if (Escapes(folder, file_folder, scalar)) return true;
    }
  }
  return false;
}

void CheckDiagnostics(const core::DiagnosticSink& diagnostics, bool has_result) {
  const std::string all = diagnostics.FormatAll();
  for (const core::Diagnostic& d : diagnostics.diagnostics()) {
    if (d.rule == "internal") Fail("internal error", all);
    if (d.rule.empty() || d.message.empty()) Fail("empty rule or message", all);
  }
  if (has_result == diagnostics.has_errors()) Fail("a result exactly when there are no errors", all);
}

}  // namespace roboflow::fuzz
