#pragma once

#include <string>

namespace roboflow::core {

// The project's version, from CMake's project() call.
std::string RoboflowVersion();
// The MuJoCo library actually loaded at run time, e.g. "2.2.2".
std::string MujocoVersion();

}  // namespace roboflow::core
