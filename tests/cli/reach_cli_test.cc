// `roboflow reach` end to end: runs the built binary on a small scene with a
// coarse grid (a few dozen IK solves).

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "roboflow/core/files.h"
#include "roboflow/test_support/process.h"
#include "roboflow/test_support/temp_dir.h"

namespace roboflow {
namespace {

using test_support::Ran;
using ::testing::HasSubstr;

constexpr const char* kScenario = R"(roboflow_scenario: 1
name: small_table
robot: {base: [0.0, 0.0, 0.0], torso: 0.2, arms: untucked, head: [0.0, 0.0]}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.7, -0.2], size: [0.4, 0.4, 0.74]}
)";

Ran Reach(const test_support::TempDir& dir, const std::string& arguments) {
  return test_support::RunRoboflow("reach " + arguments, test_support::InDirectory(dir.path()));
}

TEST(ReachCommand, PrintsTheReachOfEachSurfaceAndDrawsTheMap) {
  test_support::TempDir dir;
  dir.Write("s.scenario.yaml", kScenario);
  const Ran ran = Reach(dir, "s.scenario.yaml --grid 0.1 -o map.png --size 400x300");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_THAT(ran.out,
              HasSubstr("reach small_table (s.scenario.yaml, seed 0): base (0, 0, 0), torso 0.2 m; tool "
                        "0.03 m above each surface, grid 0.1 m, collisions checked\n"
                        "table_1 (top at z 0.74 m, 0.4 x 0.4 m, 4 x 4 cells)\n"
                        "  right  top  "));
  EXPECT_THAT(ran.out, HasSubstr("\n  right  side "));
  EXPECT_THAT(ran.out, HasSubstr("\n  right  missed grasps: "));
  EXPECT_EQ(ran.err, "wrote map.png (400x300)\n");
  const cv::Mat map = cv::imread((dir / "map.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(map.cols, 400);
  EXPECT_EQ(map.rows, 300);
}

TEST(ReachCommand, JsonHasEveryCellAndTheSameNumbersEveryRun) {
  test_support::TempDir dir;
  dir.Write("s.scenario.yaml", kScenario);
  const Ran ran = Reach(dir, "s.scenario.yaml --grid 0.1 --arm both --json -o a.png --size 320x240");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  const nlohmann::json out = nlohmann::json::parse(ran.out);
  ASSERT_EQ(out["surfaces"].size(), 1u);
  const nlohmann::json& table = out["surfaces"][0];
  EXPECT_EQ(table["name"], "table_1");
  ASSERT_EQ(table["arms"].size(), 3u);  // either, right, left
  EXPECT_EQ(table["arms"][0]["arm"], "either");
  EXPECT_EQ(table["arms"][1]["arm"], "right");
  EXPECT_EQ(table["arms"][2]["arm"], "left");
  for (const nlohmann::json& arm : table["arms"]) {
    EXPECT_EQ(arm["cells"].size(), 16u);
    int top = 0;
    for (const nlohmann::json& cell : arm["cells"]) top += cell[2] == "top" || cell[2] == "both";
    EXPECT_EQ(arm["top"]["cells"].get<int>(), top);
    EXPECT_NEAR(arm["top"]["area"].get<double>(), 0.01 * top, 1e-4);
  }
  // The table is right of the robot's middle: the right arm reaches more of
  // it from the top than the left; either arm at least as much as each.
  const int either = table["arms"][0]["top"]["cells"], right = table["arms"][1]["top"]["cells"],
            left = table["arms"][2]["top"]["cells"];
  EXPECT_GT(right, 0);
  EXPECT_GE(right, left);
  EXPECT_GE(either, right);
  // Deterministic: the same bytes again, the PNG included.
  const Ran again = Reach(dir, "s.scenario.yaml --grid 0.1 --arm both --json -o b.png --size 320x240");
  EXPECT_EQ(again.out, ran.out);
  const std::optional<std::string> a = core::ReadFile(dir / "a.png"), b = core::ReadFile(dir / "b.png");
  ASSERT_TRUE(a && b);
  EXPECT_TRUE(*a == *b);
}

TEST(ReachCommand, BadInputIsRefusedWithItsExitCode) {
  test_support::TempDir dir;
  dir.Write("s.scenario.yaml", kScenario);
  dir.Write("bad.scenario.yaml", "roboflow_scenario: 1\nname: bad\nworld: 3\n");
  struct Case {
    std::string args;
    int exit_code;
    std::string error;
  };
  const Case cases[] = {
      {"s.scenario.yaml --arm middle", 2, "--arm: middle not in {right,left,both}"},
      {"s.scenario.yaml --grid 0", 2, "--grid: the cell side must be in [0.005, 0.5] m, got 0\n"},
      {"s.scenario.yaml --height -1", 2,
       "--height: the tool height above the surface must be in [0, 1] m, got -1\n"},
      {"s.scenario.yaml --height 0.1m", 2,
       "--height: the tool height above the surface must be in [0, 1] m, got 0.1m\n"},
      {"s.scenario.yaml --size 10x10", 2, "--size"},
      {"bad.scenario.yaml", 3, "bad.scenario.yaml:3:8: error[scenario]: world must be a mapping, not '3'\n"},
      {"missing.scenario.yaml", 3, "missing.scenario.yaml: error[scenario]: cannot read file"},
  };
  for (const Case& c : cases) {
    const Ran ran = Reach(dir, c.args);
    EXPECT_EQ(ran.exit_code, c.exit_code) << c.args << "\n" << ran.err;
    EXPECT_THAT(ran.err, HasSubstr(c.error)) << c.args;
    EXPECT_EQ(ran.out, "") << c.args;
  }
}

}  // namespace
}  // namespace roboflow
