// Composed worlds for the procedures' tests: a scenario from its text or
// from scenarios/, composed with the PR2 (or without it, for fast tests of
// what does not need the robot), and the blocks_in_box action.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "roboflow/actions/action.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

namespace roboflow::procedures::testing {

inline const std::filesystem::path kBlocksInBox =
    std::filesystem::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "blocks_in_box";

// A scenario and its composed world. Keep it in place while a robot or a
// world over it lives (they refer to the composed world).
struct Scene {
  scenario::Scenario scenario;
  std::optional<world::ComposedWorld> world;

  void Compose(scenario::ScenarioLoadResult loaded, bool with_robot) {
    ASSERT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
    scenario = std::move(*loaded.scenario);
    world::ComposeOptions options;
    options.include_robot = with_robot;
    world::ComposeResult composed = world::ComposeWorld(scenario, options);
    ASSERT_TRUE(composed.world) << composed.diagnostics.FormatAll();
    world = std::move(composed.world);
  }
  void Parse(std::string_view text, bool with_robot = true) {
    Compose(scenario::ParseScenario(text, "test.scenario.yaml"), with_robot);
  }
  void Load(const std::filesystem::path& file) { Compose(scenario::LoadScenario(file), true); }
};

// scenarios/blocks_in_box/actions/block_to_box.action.yaml: a demonstrated
// put of block b1 into box bin with the right arm.
inline actions::Action BlockToBox() {
  actions::ActionLoadResult loaded =
      actions::LoadAction(kBlocksInBox / "actions" / "block_to_box.action.yaml");
  EXPECT_TRUE(loaded.action) << loaded.diagnostics.FormatAll();
  return loaded.action ? *loaded.action : actions::Action{};
}

}  // namespace roboflow::procedures::testing
