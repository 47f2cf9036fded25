#pragma once

#include "roboflow/core/diagnostics.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/world_index.h"

// Checks of a scenario's layout that need the composed world (the size of a
// mesh, a surface's usable area) but hold for every seed, so `validate` can
// refuse a scenario that only some seeds would break.
namespace roboflow::world {

// A randomized object on a surface must fit on it, with its whole footprint,
// at every offset and turn its `randomize` entry can draw (the corners of the
// ±at rectangle, the turns across ±yaw). `world` is the scenario composed as
// written (before randomization). Errors (rule `world`) are located at the
// randomize entry.
core::DiagnosticSink CheckRandomizedExtents(const scenario::Scenario& scenario, const ComposedWorld& world);

}  // namespace roboflow::world
