#include "roboflow/core/version.h"

#include <mujoco/mujoco.h>

#include <fmt/format.h>

namespace roboflow::core {

std::string RoboflowVersion() { return ROBOFLOW_VERSION; }

std::string MujocoVersion() {
  const int version = mj_version();  // 222 for 2.2.2
  return fmt::format("{}.{}.{}", version / 100, (version / 10) % 10, version % 10);
}

}  // namespace roboflow::core
