#pragma once

#include <filesystem>
#include <optional>

#include "roboflow/core/diagnostics.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/changes.h"
#include "roboflow/world/world_index.h"

// Composition of a scenario's world (docs/scenarios.md, scenario files) into
// one MuJoCo model: the robot (models/pr2/pr2.xml, included through the
// VFS), floor, lights, furniture, objects, markers and observer cameras, plus
// the index of every named thing (world_index.h). docs/world.md explains the
// layout, the reserved (off-stage) objects and the physical constants.
//
// changes.h comes with it: whoever composes a world also resets it to its
// initial state, and most fire its events or read ground truth.
namespace roboflow::world {

struct ComposeOptions {
  // The robot model; empty means core::ModelPath("pr2/pr2.xml").
  std::filesystem::path robot_model;
  // false: a world without the robot (physics tests of the furniture and
  // objects); the global settings of the robot model (<compiler>, <option>,
  // <size>, <visual>) are still copied so the physics is the same.
  bool include_robot = true;
  // A robustness sweep's scales (docs/batch.md "Sweeps"), on the objects
  // only (furniture, the floor and the robot keep theirs): every object
  // geom's friction coefficients (sliding, torsional, rolling) and every
  // object mass (explicit geom masses and densities). MuJoCo takes the
  // larger friction of two touching geoms, and the gripper pads' priority
  // makes theirs win in a grasp, so the scale acts on object-object
  // contacts and on object-furniture ones down to the furniture's friction.
  double friction_scale = 1.0;  // >= 0
  double mass_scale = 1.0;      // > 0
};

struct ComposeResult {
  std::optional<ComposedWorld> world;  // set when there are no errors
  core::DiagnosticSink diagnostics;    // rule `world`, located at the scenario item
};

// Builds the world of `scenario` (with randomization already applied, see
// scenario::ApplyRandomization). Bad input (unknown surface, object too large
// for its surface or overlapping another, a marker that does not fit, a mesh
// that does not load) is a located diagnostic; nothing throws.
ComposeResult ComposeWorld(const scenario::Scenario& scenario, const ComposeOptions& options = {});

}  // namespace roboflow::world
