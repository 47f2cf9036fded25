#include "roboflow/scenario/scenario.h"

#include <gtest/gtest.h>

namespace roboflow::scenario {
namespace {

const std::filesystem::path kData = SCENARIO_TEST_DATA;

TEST(ScenarioModelTest, PartsOfACabinetAreItsDrawers) {
  Furniture cabinet;
  cabinet.spec = CabinetSpec{3, {}};
  EXPECT_EQ(PartsOf(cabinet), (std::vector<std::string>{"drawer_1", "drawer_2", "drawer_3"}));
  cabinet.spec = CabinetSpec{0, {}};
  EXPECT_TRUE(PartsOf(cabinet).empty());
  Furniture table;
  table.spec = TableSpec{};
  EXPECT_TRUE(PartsOf(table).empty());
  EXPECT_EQ(table.type(), FurnitureType::kTable);
}

TEST(ScenarioModelTest, NamedColors) {
  EXPECT_EQ(ColorByName("red"), (Rgb{0.85, 0.10, 0.10}));
  EXPECT_EQ(ColorByName("gray"), (Rgb{0.5, 0.5, 0.5}));
  EXPECT_FALSE(ColorByName("grey").has_value());
  for (std::string_view name :
       {"red", "green", "blue", "yellow", "white", "black", "orange", "purple", "gray"}) {
    EXPECT_TRUE(ColorByName(name).has_value()) << name;
  }
}

TEST(ScenarioModelTest, ArmPresetsAreThePr2TuckPoses) {
  const auto tucked = ArmJointPositions(ArmPreset::kTucked);
  EXPECT_EQ(tucked[0][3], -1.683386);  // left elbow_flex
  EXPECT_EQ(tucked[1][0], -0.023593);  // right shoulder_pan
  const auto untucked = ArmJointPositions(ArmPreset::kUntucked);
  EXPECT_EQ(untucked[0][0], 0.4);
  EXPECT_EQ(untucked[1][0], -0.4);
  ExplicitArms arms;
  arms.left[6] = 1.5;
  EXPECT_EQ(ArmJointPositions(arms)[0][6], 1.5);
}

TEST(ScenarioModelTest, LookupsAndReservedItems) {
  const Scenario scenario = *LoadScenario(kData / "three_blocks.scenario.yaml").scenario;
  ASSERT_NE(FindFurniture(scenario, "cabinet"), nullptr);
  EXPECT_EQ(FindFurniture(scenario, "b1"), nullptr);
  ASSERT_NE(FindObject(scenario, "bottle"), nullptr);
  EXPECT_EQ(FindObject(scenario, "bottle")->type(), ObjectType::kBottle);
  EXPECT_EQ(FindObject(scenario, "c4"), nullptr);  // placed by an event, not at the start
  ASSERT_NE(FindLocation(scenario, "trash"), nullptr);
  const std::vector<PlacedItem> reserved = ReservedItems(scenario);
  ASSERT_EQ(reserved.size(), 2u);
  EXPECT_EQ(std::get<Object>(reserved[0]).name, "c4");
  EXPECT_EQ(std::get<Furniture>(reserved[1]).name, "cart");
  EXPECT_EQ(FurnitureTypeName(FurnitureType::kTrashCan), "trash_can");
  EXPECT_EQ(ObjectTypeName(ObjectType::kMarker), "marker");
}

TEST(ScenarioModelTest, ItemsKeepTheirLocations) {
  const Scenario scenario = *LoadScenario(kData / "three_blocks.scenario.yaml").scenario;
  const std::string file = (kData / "three_blocks.scenario.yaml").string();
  const Object& bin = *FindObject(scenario, "bin");
  EXPECT_EQ(bin.location.file, file);
  EXPECT_EQ(bin.location.line, 19);
  EXPECT_EQ(bin.location.column, 7);
  EXPECT_EQ(std::get<OnSurface>(bin.placement).location.column, 39);  // the surface name
  EXPECT_EQ(std::get<Attached>(FindObject(scenario, "m7")->placement).location.line, 23);
  EXPECT_EQ(scenario.goal[2].location.line, 36);
  EXPECT_EQ(std::get<MoveAction>(scenario.events[1].action).object_location.column, 62);
}

}  // namespace
}  // namespace roboflow::scenario
