#include "roboflow/core/paths.h"

#include <cstdlib>

namespace roboflow::core {

std::filesystem::path DataDir() {
  if (const char* overridden = std::getenv("ROBOFLOW_DATA_DIR"); overridden && *overridden) {
    return overridden;
  }
  return ROBOFLOW_SOURCE_DIR;
}

std::filesystem::path ModelPath(const std::filesystem::path& relative) {
  return DataDir() / "models" / relative;
}

}  // namespace roboflow::core
