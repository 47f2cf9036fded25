#pragma once

#include <string_view>

#include "roboflow/yaml/reader.h"

namespace roboflow::authoring {

// A name the program format accepts for a program, graph or node: an
// identifier that YAML 1.1 libraries do not read as a boolean (language.md §2).
inline bool IsProgramName(std::string_view name) {
  return yaml::IsIdentifier(name) && !yaml::IsYaml11Boolean(name);
}

}  // namespace roboflow::authoring
