#include "roboflow/world/layout_check.h"

#include <string>

#include <gtest/gtest.h>

#include "roboflow/world/compose.h"

namespace roboflow::world {
namespace {

// A 0.6 m deep table and one 5 cm block on it, randomized by `randomize`.
core::DiagnosticSink Check(const std::string& at, const std::string& randomize) {
  const std::string text =
      "roboflow_scenario: 1\nname: t\nworld:\n  furniture:\n"
      "    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}\n  objects:\n"
      "    - {type: block, name: b1, surface: table_1, at: " +
      at + ", size: [0.05, 0.05, 0.05]}\nrandomize:\n  b1: " + randomize + "\n";
  scenario::ScenarioLoadResult loaded = scenario::ParseScenario(text, "t.scenario.yaml");
  EXPECT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
  ComposeOptions options;
  options.include_robot = false;
  ComposeResult composed = ComposeWorld(*loaded.scenario, options);
  EXPECT_TRUE(composed.world) << composed.diagnostics.FormatAll();
  return CheckRandomizedExtents(*loaded.scenario, *composed.world);
}

TEST(LayoutCheckTest, TheWholeFootprintMustFitForEveryDraw) {
  // Edge at 0.25 + 0.02 + 0.025 = 0.295 < 0.3: fits for every draw.
  EXPECT_EQ(Check("[0.25, 0]", "{at: [0.02, 0]}").FormatAll(), "");
  // 1 cm further out: the centre stays on (0.28 < 0.3), the edge does not.
  EXPECT_EQ(
      Check("[0.26, 0]", "{at: [0.02, 0]}").FormatAll(),
      "t.scenario.yaml:9:3: error[world]: randomize can put 'b1' (0.05 x 0.05 m) 0.005 m past the edge of "
      "'table_1': at [0.28, 0], turned 0 rad; narrow the range or move it inwards\n");
  // Turning reaches further: a quarter turn of yaw range takes the square's
  // corner (half diagonal 0.0354) past the edge at 0.25 + 0.02.
  EXPECT_EQ(Check("[0.25, 0]", "{at: [0.02, 0], yaw: 0.8}").error_count(), 1);
  // Along y too, at the other end of the range.
  EXPECT_EQ(Check("[0, -0.57]", "{at: [0, 0.01]}").error_count(), 1);
  EXPECT_EQ(Check("[0, -0.56]", "{at: [0, 0.01]}").error_count(), 0);
}

}  // namespace
}  // namespace roboflow::world
