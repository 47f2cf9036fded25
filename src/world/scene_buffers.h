// How large MuJoCo's contact and constraint buffers of a composed world are
// (docs/world.md "Contact buffers"). MuJoCo 2.2 keeps an njmax x njmax matrix
// in every mjData (12 njmax^2 bytes with what comes with it), and a job holds
// several (the simulation's, the IK's, the picture snapshot), so pr2.xml's
// 2400 rows for a busy table would cost ~70 MB each in every scene. Should a
// run still fill them, MuJoCo warns and the run is a sim_error that says so
// (run::BufferOverflowError), never a quiet ok.
#pragma once

#include <cstddef>
#include <span>

#include "roboflow/scenario/scenario.h"

namespace roboflow::world {

// Contacts the scene can make at once: what the robot makes with itself, the
// floor, furniture and what it holds, plus per piece of furniture and per
// object at least twice the most contacts measured for its kind.
int SceneContactsBound(std::size_t furniture_count, std::span<const scenario::ObjectType> objects);

// Constraint rows for `contacts` contacts: 4 per contact (condim is at most 4
// in the robot's and the builders' geoms, and an elliptic cone takes condim
// rows) plus the robot's own rows (limits, friction losses, equalities).
int SceneConstraintRows(int contacts, int robot_rows);

}  // namespace roboflow::world
