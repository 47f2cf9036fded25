#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "roboflow/procedures/sim_robot.h"

namespace roboflow::procedures {

// look_at (docs/procedures.md): the head to (pan, tilt), clamped into the
// PR2's ranges, then steps until it settles (at most the move's duration +
// 2 s). Always output::kDone: a head that did not settle still looks about
// there. Details: commanded [pan, tilt], clamped, duration, settled.
// Throws RunEndedError when the world cannot go on.
std::string LookAt(SimRobot& robot, double pan, double tilt, nlohmann::json& details);

}  // namespace roboflow::procedures
