#include <gtest/gtest.h>

#include "roboflow/scenario/scenario.h"

namespace roboflow::scenario {
namespace {

const std::filesystem::path kData = SCENARIO_TEST_DATA;

// Everything the format has that the scenarios.md example does not use.
constexpr std::string_view kExtras =
    "roboflow_scenario: 1\n"
    "name: extras\n"
    "description: 'Quotes: \"here\", a # hash and yes/no words'\n"
    "seed: 9223372036854775807\n"
    "robot:\n"
    "  base: [0.5, -0.25, 1.25]\n"
    "  torso: 0.33\n"
    "  arms: {left: [0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0], right: [-0.4, 1.0, 0.0, -2.05, 3.5, -0.1, "
    "-7.0]}\n"
    "  head: [-3.007, 1.39626]\n"
    "world:\n"
    "  furniture:\n"
    "    - {type: table, name: yes_table, pos: [1, 0], size: [0.6, 1.2, 0.74], color: [0.1, 0.2, 0.3]}\n"
    "    - {type: cabinet, name: cab, pos: [0, 1.5], size: [0.5, 0.45, 0.75], drawers: {drawer_1: 0.1, "
    "drawer_2: 0, drawer_3: 0.05}}\n"
    "    - {type: wall, name: w, from: [0, -3], to: [3, 0], height: 2.5, thickness: 0.2}\n"
    "  objects:\n"
    "    - {type: block, name: b1, pos: [2, 2, 0.1], yaw: -0.7, size: [0.04, 0.05, 0.06], color: orange}\n"
    "    - {type: marker, name: m1, id: 3, size: 0.08, surface: yes_table, at: [0.1, 0.1], yaw: 1.0}\n"
    "    - {type: marker, name: m2, id: 4, size: 0.05, attach: cab.drawer_3}\n"
    "    - {type: mesh, name: sponge, file: meshes/sponge.ply, scale: 2.0, surface: yes_table}\n"
    "    - {type: block, name: post, pos: [2, 1, 0.1], size: [0.04, 0.05, 0.06], fixed: true}\n"
    "    - {type: block, name: steel, pos: [2, 0, 0.1], size: [0.04, 0.05, 0.06], density: 7850}\n"
    "    - {type: cup, name: full, pos: [2, -1, 0.1], radius: 0.04, height: 0.1, mass: 0.3}\n"
    "locations:\n"
    "  start: [0.1, 0.2, 0.3]\n"
    "randomize:\n"
    "  b1: {at: [0.3, 0.0]}\n"
    "events:\n"
    "  - {after_node: {node: main/put_block}, move: {object: b1, pos: [1, 1, 0], yaw: 2}}\n"
    "  - {after_node: {node: drawer.main/pull, count: 3}, place: {type: wall, name: w2, from: [0, 0], to: "
    "[0, 1], "
    "height: 1}}\n"
    "goal:\n"
    "  - {resting_on: [b1, yes_table]}\n"
    "  - {drawer: cab.drawer_2, state: open}\n"
    "  - {not_present: [b1, yes_table], allow_floor: true}\n"
    "  - {stack: [b1, sponge]}\n"
    "  - {held: b1}\n"
    "  - {upright: sponge}\n"
    "  - {on_floor: b1}\n"
    "  - {not_moved: steel}\n"
    "  - {robot_at: start}\n"
    "  - {robot_at: start, within: 0.05, yaw_within: 0.2}\n"
    "expect: {goal: fail}\n"
    "limits: {sim_time: 12.5}\n";

Scenario Load(std::string_view text, const std::filesystem::path& file) {
  ScenarioLoadResult result = ParseScenario(text, file);
  EXPECT_FALSE(result.diagnostics.has_errors()) << result.diagnostics.FormatAll();
  return result.scenario.value();
}

// Round trip: the written text parses back to the same scenario (compared
// field by field through the JSON, which holds every field), and writing that
// again gives the same text.
void ExpectRoundTrip(const Scenario& original) {
  const std::string yaml = ToYaml(original);
  ScenarioLoadResult reparsed = ParseScenario(yaml, "/results/job/scenario.yaml");
  ASSERT_FALSE(reparsed.diagnostics.has_errors()) << reparsed.diagnostics.FormatAll() << yaml;
  EXPECT_EQ(ToJson(*reparsed.scenario), ToJson(original)) << yaml;
  EXPECT_EQ(ToYaml(*reparsed.scenario), yaml);
}

TEST(WriteTest, SpecExampleRoundTrips) {
  ExpectRoundTrip(*LoadScenario(kData / "three_blocks.scenario.yaml").scenario);
}

TEST(WriteTest, EveryFeatureRoundTrips) { ExpectRoundTrip(Load(kExtras, kData / "extras.scenario.yaml")); }

TEST(WriteTest, RandomizedLayoutRoundTrips) {
  ExpectRoundTrip(ApplyRandomization(*LoadScenario(kData / "three_blocks.scenario.yaml").scenario, 12));
}

TEST(WriteTest, DefaultsAreWrittenOut) {
  const Scenario scenario = Load("roboflow_scenario: 1\nname: bare\n", "bare.scenario.yaml");
  EXPECT_EQ(ToYaml(scenario),
            "roboflow_scenario: 1\n"
            "name: bare\n"
            "description: \"\"\n"
            "seed: 0\n"
            "robot:\n"
            "  base: [0.0, 0.0, 0.0]\n"
            "  torso: 0.0\n"
            "  arms: tucked\n"
            "  head: [0.0, 0.0]\n"
            "world:\n"
            "  furniture: []\n"
            "  objects: []\n"
            "locations: {}\n"
            "randomize: {}\n"
            "events: []\n"
            "goal: []\n"
            "limits:\n"
            "  sim_time: 600.0\n"
            "  transitions: 1000\n"
            "cameras: []\n");
}

TEST(WriteTest, JsonHasTypedValues) {
  const nlohmann::json json = ToJson(Load(kExtras, kData / "extras.scenario.yaml"));
  EXPECT_EQ(json["seed"], 9223372036854775807ULL);
  EXPECT_EQ(json["world"]["furniture"][2]["to"], nlohmann::json::array({3.0, 0.0}));
  EXPECT_EQ(json["world"]["objects"][2]["attach"], "cab.drawer_3");
  EXPECT_FALSE(json["world"]["objects"][2].contains("yaw"));
  EXPECT_EQ(json["world"]["objects"][3]["file"], (kData / "meshes" / "sponge.ply").string());
  EXPECT_EQ(json["world"]["objects"][0]["fixed"], false);
  EXPECT_FALSE(json["world"]["objects"][0].contains("mass"));
  EXPECT_EQ(json["world"]["objects"][4]["fixed"], true);
  EXPECT_EQ(json["world"]["objects"][5]["density"], 7850.0);
  EXPECT_EQ(json["world"]["objects"][6]["mass"], 0.3);
  EXPECT_EQ(json["events"][0]["after_node"]["count"], 1);
  EXPECT_EQ(json["expect"], nlohmann::json({{"goal", "fail"}}));
  EXPECT_EQ(json["limits"]["transitions"], 1000);
}

}  // namespace
}  // namespace roboflow::scenario
