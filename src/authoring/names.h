#pragma once

#include <array>
#include <string_view>

#include "roboflow/yaml/reader.h"

namespace roboflow::authoring {

// A name the program format accepts for a program, graph or node: an
// identifier that YAML 1.1 libraries do not read as a boolean (language.md §2).
inline bool IsProgramName(std::string_view name) {
  static constexpr std::array<std::string_view, 8> kYaml11Booleans = {"y",  "n",   "yes",  "no",
                                                                      "on", "off", "true", "false"};
  if (!yaml::IsIdentifier(name)) return false;
  for (std::string_view word : kYaml11Booleans) {
    if (name == word) return false;
  }
  return true;
}

}  // namespace roboflow::authoring
