#pragma once

// An in-memory file system for loader tests: files by their normalised path.

#include <filesystem>
#include <map>
#include <string>

#include "roboflow/lang/parser.h"

namespace roboflow::lang::testing {

class MemoryFiles {
 public:
  MemoryFiles& Add(const std::string& path, std::string text) {
    files_[std::filesystem::path(path).lexically_normal().string()] = std::move(text);
    return *this;
  }
  // An action file that passes the built-in check.
  MemoryFiles& AddAction(const std::string& path) { return Add(path, "roboflow_action: 1\nname: a\n"); }

  LoadOptions Options() const {
    LoadOptions options;
    options.read_file = [this](const std::filesystem::path& file) -> FileText {
      auto it = files_.find(file.lexically_normal().string());
      if (it == files_.end()) return {std::nullopt, "no such file"};
      return {it->second, {}};
    };
    return options;
  }

  LoadResult Load(const std::string& path) const { return LoadProgram(path, Options()); }

 private:
  std::map<std::string, std::string> files_;
};

}  // namespace roboflow::lang::testing
