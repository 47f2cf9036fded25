#pragma once

#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

namespace roboflow::world::testing {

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
