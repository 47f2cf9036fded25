#pragma once

#include <string>

#include <mujoco/mujoco.h>

// Small questions about a compiled model that the arm's contact sensing,
// its planner and the reach map all ask.
namespace roboflow::control {

// Whether `body` is `root` or below it in the kinematic tree (every body is
// below the world, body 0).
bool InSubtreeOf(const mjModel* model, int body, int root);

// What to call the thing a geom belongs to in a report: its body's name, or
// the geom's own when the body has none or is the world (a floor plane
// belongs to the world body), else "geom N".
std::string GeomOwnerName(const mjModel* model, int geom);

}  // namespace roboflow::control
