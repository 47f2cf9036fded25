// Fixed, heavy and dense objects (scenario keys fixed, mass, density): what
// the solver does with them, checked against the simulated world.
#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "mesh_files.h"
#include "roboflow/test_support/temp_dir.h"
#include "roboflow/world/builders.h"
#include "roboflow/world/changes.h"
#include "roboflow/world/compose.h"
#include "world_test_util.h"

namespace roboflow::world {
namespace {

using testing::ComposeOrFail;
using testing::Simulate;

constexpr const char* kHeader = R"(roboflow_scenario: 1
name: dynamics
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
)";

std::string Scene(const std::string& objects, const std::string& tail = "") {
  return std::string(kHeader) + objects + tail;
}

double Distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

TEST(FixedObjectTest, HangsWhereItIsPutAndCarriesWhatRestsOnIt) {
  // A fixed block in mid-air (nothing under it) and a free block dropped
  // onto it from 1 cm: gravity does not move the fixed one, contact with it
  // holds the free one up.
  ComposedWorld world = ComposeOrFail(
      Scene("    - {type: block, name: shelf, pos: [0.0, 1.0, 0.90], size: [0.20, 0.20, 0.02], fixed: true}\n"
            "    - {type: block, name: load, pos: [0.0, 1.0, 0.93], size: [0.05, 0.05, 0.05], mass: 2.0}\n"
            "    - {type: block, name: free, pos: [0.5, 1.0, 0.90], size: [0.20, 0.20, 0.02]}\n"),
      false);
  const ObjectEntry& shelf = *world.index.FindObject("shelf");
  EXPECT_TRUE(shelf.fixed);
  EXPECT_EQ(shelf.joint_id, -1);
  EXPECT_GE(shelf.mocap_id, 0);
  EXPECT_FALSE(world.index.FindObject("load")->fixed);
  core::DataPtr data = core::MakeData(world.model.get());
  ResetToInitialState(world, data.get());
  const ObjectPose shelf_before = *GetObjectPose(world, data.get(), "shelf");
  EXPECT_NEAR(shelf_before.p_W[2], 0.91, 1e-12);
  Simulate(world.model.get(), data.get(), 1.0);
  const ObjectPose shelf_after = *GetObjectPose(world, data.get(), "shelf");
  EXPECT_EQ(shelf_after.p_W, shelf_before.p_W);
  EXPECT_EQ(shelf_after.q_W, shelf_before.q_W);
  // The pose read is the one MuJoCo computed for the body (where it is
  // drawn and collides).
  EXPECT_NEAR(data->xpos[3 * shelf.body_id + 2], 0.91, 1e-12);
  // The load rests on the shelf's top (0.92) by its half height, 2 kg
  // pressing a few tenths of a millimetre into the contact at most.
  EXPECT_NEAR(GetObjectPose(world, data.get(), "load")->p_W[2], 0.92 + 0.025, 0.002);
  // The same block not fixed fell to the floor (from 0.90 to its half height).
  EXPECT_NEAR(GetObjectPose(world, data.get(), "free")->p_W[2], 0.01, 0.002);
}

TEST(FixedObjectTest, APushDoesNotMoveItAFreeTwinIsPushedAway) {
  // A heavy free block slides into a fixed one and into a free one at
  // 1 m/s: the fixed block stays put to the micrometre, the free one moves.
  ComposedWorld world = ComposeOrFail(
      Scene("    - {type: block, name: wall, surface: table_1, at: [0.0, -0.3], size: [0.05, 0.05, 0.10], "
            "fixed: true}\n"
            "    - {type: block, name: ram, surface: table_1, at: [-0.07, -0.3], size: [0.06, 0.06, 0.06], "
            "mass: "
            "3.0}\n"
            "    - {type: block, name: twin, surface: table_1, at: [0.0, 0.3], size: [0.05, 0.05, 0.10]}\n"
            "    - {type: block, name: ram_2, surface: table_1, at: [-0.07, 0.3], size: [0.06, 0.06, 0.06], "
            "mass: "
            "3.0}\n"),
      false);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  for (const char* ram : {"ram", "ram_2"}) data->qvel[world.index.FindObject(ram)->dof_adr] = 1.5;  // +x
  const ObjectPose wall_before = *GetObjectPose(world, data.get(), "wall");
  const ObjectPose twin_before = *GetObjectPose(world, data.get(), "twin");
  Simulate(m, data.get(), 0.5);
  EXPECT_LT(Distance(GetObjectPose(world, data.get(), "wall")->p_W, wall_before.p_W), 1e-6);
  EXPECT_GT(Distance(GetObjectPose(world, data.get(), "twin")->p_W, twin_before.p_W), 0.02);
  // The ram stopped at the wall: its near face at the wall's (0.03 + 0.025).
  EXPECT_LT(GetObjectPose(world, data.get(), "ram")->p_W[0], wall_before.p_W[0] - 0.055 + 0.002);
}

TEST(FixedObjectTest, EventsStillPlaceAndMoveIt) {
  const std::string text = Scene(
      "    - {type: block, name: post, surface: table_1, at: [0.0, -0.3], size: [0.05, 0.05, 0.10], "
      "fixed: true}\n",
      "events:\n"
      "  - {at_time: 1.0, place: {type: block, name: late, surface: table_1, at: [0.1, 0.2], size: [0.05, "
      "0.05, 0.05], fixed: true}}\n");
  const scenario::Scenario scenario = testing::ParseScenarioOrFail(text);
  ComposedWorld world = ComposeOrFail(text, false);
  core::DataPtr data = core::MakeData(world.model.get());
  ResetToInitialState(world, data.get());
  EXPECT_TRUE(IsOffStage(world, data.get(), "late"));
  const ChangeResult moved =
      MoveObject(world, data.get(), "post", scenario::OnSurface{"table_1", {0.1, -0.1}, {}}, 0.5);
  ASSERT_TRUE(moved.ok()) << moved.message;
  const ObjectPose post = *GetObjectPose(world, data.get(), "post");
  EXPECT_NEAR(post.p_W[0], 0.85, 1e-9);
  EXPECT_NEAR(post.p_W[1], -0.1, 1e-9);
  EXPECT_NEAR(post.p_W[2], 0.74 + 0.05, 1e-9);
  EXPECT_NEAR(2 * std::atan2(post.q_W[3], post.q_W[0]), 0.5, 1e-9);
  // The reserved one comes in by its place event and then stands still.
  const auto& place = std::get<scenario::PlaceAction>(scenario.events.at(0).action);
  ASSERT_TRUE(ApplyEventAction(world, data.get(), place).ok());
  EXPECT_FALSE(IsOffStage(world, data.get(), "late"));
  const ObjectPose late = *GetObjectPose(world, data.get(), "late");
  Simulate(world.model.get(), data.get(), 0.5);
  EXPECT_EQ(GetObjectPose(world, data.get(), "late")->p_W, late.p_W);
  EXPECT_EQ(GetObjectPose(world, data.get(), "post")->p_W, post.p_W);
}

// Each object type given a mass weighs exactly that, with its parts' shares
// and so its centre of mass and inertia axes unchanged.
TEST(MassTest, TheWholeObjectWeighsTheGivenMassWithTheSameCentreOfMass) {
  const test_support::TempDir folder;
  testing::WriteText(folder.path() / "sponge.ply",
                     testing::ToPly(testing::MakeBox({0.10, 0.07, 0.04}, {0.0, 0.0, 0.0})));
  const std::string objects =
      "    - {type: block, name: block, surface: table_1, at: [0.0, -0.45], size: [0.05, 0.05, 0.05]MASS}\n"
      "    - {type: box, name: bin, surface: table_1, at: [0.0, -0.2], size: [0.2, 0.2, 0.1]MASS}\n"
      "    - {type: cup, name: cup, surface: table_1, at: [0.0, 0.05], radius: 0.04, height: 0.1MASS}\n"
      "    - {type: bottle, name: bottle, surface: table_1, at: [0.0, 0.2], radius: 0.03, height: 0.2MASS}\n"
      "    - {type: mesh, name: sponge, file: sponge.ply, surface: table_1, at: [0.0, 0.4]MASS}\n";
  auto compose = [&](const std::string& mass) {
    std::string text = Scene(objects);
    for (size_t at = text.find("MASS"); at != std::string::npos; at = text.find("MASS")) {
      text.replace(at, 4, mass);
    }
    const auto loaded = scenario::ParseScenario(text, folder.path() / "mass.scenario.yaml");
    EXPECT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
    ComposeOptions options;
    options.include_robot = false;
    ComposeResult result = ComposeWorld(*loaded.scenario, options);
    EXPECT_TRUE(result.world) << result.diagnostics.FormatAll();
    return std::move(*result.world);
  };
  const ComposedWorld standard = compose("");
  const ComposedWorld heavy = compose(", mass: 1.25");
  for (const char* name : {"block", "bin", "cup", "bottle", "sponge"}) {
    SCOPED_TRACE(name);
    const int standard_body = standard.index.FindObject(name)->body_id;
    const int heavy_body = heavy.index.FindObject(name)->body_id;
    const double standard_mass = standard.model->body_mass[standard_body];
    EXPECT_NEAR(heavy.model->body_mass[heavy_body], 1.25, 1e-9);
    EXPECT_LT(standard_mass, 1.0);  // so the override did something
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(heavy.model->body_ipos[3 * heavy_body + i],
                  standard.model->body_ipos[3 * standard_body + i], 1e-9);
      // Inertia scales with the mass (same shape).
      EXPECT_NEAR(heavy.model->body_inertia[3 * heavy_body + i],
                  standard.model->body_inertia[3 * standard_body + i] * 1.25 / standard_mass, 1e-9);
    }
  }
}

TEST(MassTest, DensityGivesSolidObjectsTheirVolumesMass) {
  const test_support::TempDir folder;
  testing::WriteText(folder.path() / "brick.ply",
                     testing::ToPly(testing::MakeBox({0.10, 0.05, 0.04}, {0.0, 0.0, 0.0})));
  const auto loaded = scenario::ParseScenario(
      Scene("    - {type: block, name: steel, surface: table_1, at: [0.0, -0.3], size: [0.05, 0.04, 0.02], "
            "density: 7850}\n"
            "    - {type: mesh, name: brick, file: brick.ply, surface: table_1, at: [0.0, 0.3], density: "
            "1900}\n"),
      folder.path() / "density.scenario.yaml");
  ASSERT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
  ComposeOptions options;
  options.include_robot = false;
  ComposeResult result = ComposeWorld(*loaded.scenario, options);
  ASSERT_TRUE(result.world) << result.diagnostics.FormatAll();
  const ComposedWorld& world = *result.world;
  EXPECT_NEAR(world.model->body_mass[world.index.FindObject("steel")->body_id], 7850 * 0.05 * 0.04 * 0.02,
              1e-9);
  EXPECT_NEAR(world.model->body_mass[world.index.FindObject("brick")->body_id], 1900 * 0.10 * 0.05 * 0.04,
              1e-6);
}

}  // namespace
}  // namespace roboflow::world
