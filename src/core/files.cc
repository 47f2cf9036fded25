#include "roboflow/core/files.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace roboflow::core {

std::optional<std::string> ReadFile(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) return std::nullopt;
  std::ostringstream contents;
  contents << stream.rdbuf();
  return contents.str();
}

std::string ReadExistingFile(const std::filesystem::path& file) {
  std::optional<std::string> contents = ReadFile(file);
  if (!contents) throw std::runtime_error("cannot read " + file.string());
  return std::move(*contents);
}

}  // namespace roboflow::core
