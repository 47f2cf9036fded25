#pragma once

#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

namespace roboflow::world::testing {

// A turned table with a block, an open box, a cup and a bottle, a second
// table, and events: a reserved cup, a move, reserved furniture.
inline constexpr const char* kTabletop = R"(roboflow_scenario: 1
name: tabletop
robot: {base: [-0.3, 0.0, 0.0], torso: 0.2, arms: untucked, head: [0.0, 0.6]}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], yaw: 0.2, size: [0.6, 1.2, 0.74]}
    - {type: table, name: table_2, pos: [0.0, 2.0], yaw: 1.5708, size: [0.6, 1.0, 0.70]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.10, 0.05], yaw: 0.3, size: [0.05, 0.05, 0.05], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
    - {type: cup, name: c1, surface: table_1, at: [0.1, 0.35], radius: 0.04, height: 0.10, color: white}
    - {type: bottle, name: bottle, surface: table_1, at: [0.15, 0.15], radius: 0.033, height: 0.22, color: green}
locations:
  table_1: [0.0, 0.0, 0.0]
events:
  - {at_time: 4.0, place: {type: cup, name: c4, surface: table_2, at: [0.1, -0.2], radius: 0.04, height: 0.10}}
  - {at_time: 5.0, move: {object: b1, surface: table_2, at: [-0.1, 0.1], yaw: 0.5}}
  - {at_time: 6.0, place: {type: obstacle, name: cart, pos: [1.0, -1.5], size: [0.5, 0.5, 1.0]}}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
)";

// Height of a surface's top in W.
inline double SurfaceTop(const ComposedWorld& world, const std::string& name) {
  return world.index.FindSurface(name)->geometry.top_z;
}

// A scenario from YAML text (the real loader), failing the test on errors.
inline scenario::Scenario ParseScenarioOrFail(std::string_view yaml,
                                              std::string file = "test.scenario.yaml") {
  scenario::ScenarioLoadResult loaded = scenario::ParseScenario(yaml, file);
  EXPECT_TRUE(loaded.scenario.has_value()) << loaded.diagnostics.FormatAll();
  if (!loaded.scenario) return {};
  return *loaded.scenario;
}

// The composed world of a YAML scenario, failing the test on errors.
inline ComposedWorld ComposeOrFail(std::string_view yaml, bool with_robot) {
  ComposeOptions options;
  options.include_robot = with_robot;
  ComposeResult result = ComposeWorld(ParseScenarioOrFail(yaml), options);
  EXPECT_TRUE(result.world.has_value()) << result.diagnostics.FormatAll();
  if (!result.world) throw std::runtime_error("composition failed:\n" + result.diagnostics.FormatAll());
  return std::move(*result.world);
}

// The diagnostics of a scenario that must not compose.
inline std::string ComposeErrors(std::string_view yaml) {
  ComposeResult result = ComposeWorld(ParseScenarioOrFail(yaml));
  EXPECT_FALSE(result.world.has_value());
  return result.diagnostics.FormatAll();
}

// Steps `seconds` of simulated time; fails on any MuJoCo warning counter.
inline void Simulate(const mjModel* m, mjData* d, double seconds) {
  const int steps = static_cast<int>(seconds / m->opt.timestep + 0.5);
  for (int i = 0; i < steps; ++i) mj_step(m, d);
  const auto warnings = core::DescribeDataWarnings(d);
  EXPECT_FALSE(warnings.has_value()) << *warnings;
}

}  // namespace roboflow::world::testing
