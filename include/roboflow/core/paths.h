#pragma once

#include <filesystem>

namespace roboflow::core {

// Root of the project's data (models/, scenarios/). The environment variable
// ROBOFLOW_DATA_DIR overrides the source tree the binary was built from, so an
// installed or relocated binary still finds its models.
std::filesystem::path DataDir();

// DataDir() / "models" / relative.
std::filesystem::path ModelPath(const std::filesystem::path& relative);

}  // namespace roboflow::core
