#pragma once

#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

// The scenario's goal (docs/scenarios.md `goal`), checked against the
// simulator's ground truth when a run ends. Ground truth is allowed here: it
// judges the program, it never informs it. Thresholds are in docs/procedures.md.
namespace roboflow::procedures {

// How far an object may be from touching its support and still rest on it.
inline constexpr double kRestingGap = 0.02;  // m
// An object whose own +z axis is within this angle of the world's +z is upright.
inline constexpr double kUprightTiltDeg = 15.0;
// On top of its support: the top's centre is at least this much higher than
// the support's (two tipped cups side by side have their centres level).
inline constexpr double kAboveMargin = 0.005;  // m
// not_moved: the object's centre is at most this far from where it started.
inline constexpr double kNotMovedDistance = 0.02;  // m
// A drawer open by more than this is open (scenarios.md: 2 cm).
inline constexpr double kDrawerOpenThreshold = 0.02;  // m

struct GoalCheckResult {
  std::string check;  // e.g. "inside [b1, bin]"
  bool pass = false;
  std::string reason;  // what was measured
};

struct GoalReport {
  bool has_goal = false;  // false: the scenario has no goal (result record: null)
  bool pass = false;      // every check passed
  std::vector<GoalCheckResult> checks;

  // [{check, pass, reason}, ...]
  nlohmann::json ChecksJson() const;
};

GoalReport EvaluateGoal(const world::ComposedWorld& world, const mjData* data,
                        const scenario::Scenario& scenario);

}  // namespace roboflow::procedures
