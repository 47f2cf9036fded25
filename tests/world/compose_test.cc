#include "roboflow/world/compose.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "mesh_files.h"
#include "roboflow/world/builders.h"
#include "roboflow/world/marker.h"
#include "world_test_util.h"

namespace roboflow::world {
namespace {

using testing::ComposeErrors;
using testing::ComposeOrFail;
using testing::kTabletop;
using testing::Simulate;
using testing::SurfaceTop;

TEST(ComposeTest, ObjectsRestOnTheirSurfaces) {
  ComposedWorld world = ComposeOrFail(kTabletop, true);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  Simulate(m, data.get(), 1.5);
  for (const char* name : {"b1", "bin", "c1", "bottle"}) {
    const ObjectEntry* object = world.index.FindObject(name);
    ASSERT_NE(object, nullptr) << name;
    EXPECT_EQ(object->support, "table_1");
    const auto pose = *GetObjectPose(world, data.get(), name);
    const double expected = SurfaceTop(world, "table_1") + object->geometry.size[2] / 2;
    EXPECT_NEAR(pose.p_W[2], expected, 0.002) << name;
    EXPECT_NEAR(pose.p_W[0], object->p_W[0], 0.002) << name;
    EXPECT_NEAR(pose.p_W[1], object->p_W[1], 0.002) << name;
  }
  // `at` is in the table's frame: b1 at (-0.10, 0.05) of a table turned 0.2 rad.
  const ObjectEntry* b1 = world.index.FindObject("b1");
  EXPECT_NEAR(b1->p_W[0], 0.75 + std::cos(0.2) * -0.10 - std::sin(0.2) * 0.05, 1e-9);
  EXPECT_NEAR(b1->p_W[1], 0.0 + std::sin(0.2) * -0.10 + std::cos(0.2) * 0.05, 1e-9);
  EXPECT_NEAR(b1->yaw, 0.5, 1e-12);
}

TEST(ComposeTest, RobotStartsInTheScenarioPoseAndHoldsIt) {
  ComposedWorld world = ComposeOrFail(kTabletop, true);
  const mjModel* m = world.model.get();
  ASSERT_TRUE(world.robot.has_value());
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  auto qpos = [&](const char* joint) {
    return data->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, joint)]];
  };
  EXPECT_DOUBLE_EQ(qpos("base_x"), -0.3);
  EXPECT_DOUBLE_EQ(qpos("torso_lift_joint"), 0.2);
  EXPECT_DOUBLE_EQ(qpos("head_tilt_joint"), 0.6);
  EXPECT_DOUBLE_EQ(qpos("l_shoulder_pan_joint"), 0.4);  // S8 untucked
  EXPECT_DOUBLE_EQ(qpos("r_elbow_flex_joint"), -2.05);
  EXPECT_DOUBLE_EQ(data->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "r_elbow_flex_joint")], -2.05);
  EXPECT_DOUBLE_EQ(data->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "r_gripper")], 0.09);
  EXPECT_GT(world.robot_body_count, 10);
  Simulate(m, data.get(), 1.0);
  EXPECT_NEAR(qpos("base_x"), -0.3, 1e-3);
  // The torso's servo sags ~1 cm under the arms' weight (pr2.xml's kp).
  EXPECT_NEAR(qpos("torso_lift_joint"), 0.2, 0.02);
  EXPECT_NEAR(qpos("r_shoulder_lift_joint"), 1.0, 0.05);
}

TEST(ComposeTest, ReservedItemsWaitOffStageUntilTheirEvent) {
  const scenario::Scenario scenario = testing::ParseScenarioOrFail(kTabletop);
  ComposeResult composed = ComposeWorld(scenario);
  ASSERT_TRUE(composed.world) << composed.diagnostics.FormatAll();
  const ComposedWorld& world = *composed.world;
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  const ObjectEntry* c4 = world.index.FindObject("c4");
  ASSERT_NE(c4, nullptr);
  EXPECT_TRUE(c4->reserved);
  EXPECT_TRUE(IsOffStage(world, data.get(), "c4"));
  EXPECT_FALSE(IsOffStage(world, data.get(), "c1"));
  const auto parked = *GetObjectPose(world, data.get(), "c4");
  EXPECT_GT(std::hypot(parked.p_W[0], parked.p_W[1]), 100.0);
  // The parking lot does not stretch the stage (clip planes, free camera).
  EXPECT_LT(m->stat.extent, 10.0);
  const FurnitureEntry* cart = world.index.FindFurniture("cart");
  ASSERT_NE(cart, nullptr);
  EXPECT_TRUE(cart->reserved);
  ASSERT_GE(cart->mocap_id, 0);
  EXPECT_GT(data->mocap_pos[3 * cart->mocap_id], 50.0);
  Simulate(m, data.get(), 0.5);
  EXPECT_TRUE(IsOffStage(world, data.get(), "c4"));  // parked objects stay parked

  // The events, in order: c4 onto table_2, b1 moved to table_2, the cart in.
  ASSERT_EQ(scenario.events.size(), 3u);
  for (const scenario::Event& event : scenario.events) {
    const ChangeResult result = ApplyEventAction(world, data.get(), event.action);
    EXPECT_TRUE(result.ok()) << result.message;
  }
  mj_forward(m, data.get());
  EXPECT_FALSE(IsOffStage(world, data.get(), "c4"));
  EXPECT_NEAR(data->mocap_pos[3 * cart->mocap_id], 1.0, 1e-12);
  EXPECT_NEAR(data->mocap_pos[3 * cart->mocap_id + 1], -1.5, 1e-12);
  Simulate(m, data.get(), 1.0);
  const SurfaceEntry* table_2 = world.index.FindSurface("table_2");
  const auto check_on_table_2 = [&](const char* name, std::array<double, 2> at) {
    const auto pose = *GetObjectPose(world, data.get(), name);
    const std::array<double, 2> xy = Transform(table_2->geometry.frame, at);
    EXPECT_NEAR(pose.p_W[0], xy[0], 0.002) << name;
    EXPECT_NEAR(pose.p_W[1], xy[1], 0.002) << name;
    EXPECT_NEAR(pose.p_W[2], 0.70 + world.index.FindObject(name)->geometry.size[2] / 2, 0.002) << name;
  };
  check_on_table_2("c4", {0.1, -0.2});
  check_on_table_2("b1", {-0.1, 0.1});
}

TEST(ComposeTest, SameScenarioGivesTheSameModelText) {
  ComposedWorld first = ComposeOrFail(kTabletop, true);
  ComposedWorld second = ComposeOrFail(kTabletop, true);
  EXPECT_EQ(first.mjcf, second.mjcf);
  ASSERT_EQ(first.files.size(), second.files.size());
  for (size_t i = 0; i < first.files.size(); ++i)
    EXPECT_EQ(first.files[i].contents, second.files[i].contents);
}

TEST(ComposeTest, ObjectInsideAnOpenBoxStandsOnItsFloor) {
  ComposedWorld world = ComposeOrFail(R"(roboflow_scenario: 1
name: nested
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
    - {type: cup, name: c1, surface: table_1, at: [0.0, -0.3], radius: 0.04, height: 0.10, color: white}
)",
                                      false);
  const ObjectEntry* cup = world.index.FindObject("c1");
  EXPECT_EQ(cup->support, "bin");
  const double floor = 0.74 + world.index.FindObject("bin")->geometry.inner_floor;
  EXPECT_NEAR(cup->p_W[2], floor + 0.05, 1e-9);
  core::DataPtr data = core::MakeData(world.model.get());
  ResetToInitialState(world, data.get());
  Simulate(world.model.get(), data.get(), 1.0);
  EXPECT_NEAR(GetObjectPose(world, data.get(), "c1")->p_W[2], floor + 0.05, 0.002);
}

TEST(ComposeTest, MeshesFromPlyAndDaeLoad) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "roboflow_world_mesh_test";
  std::filesystem::create_directories(folder);
  testing::WriteText(folder / "sponge.ply",
                     testing::ToPly(testing::MakeBox({0.10, 0.07, 0.04}, {0.3, 0.3, 0})));
  testing::WriteText(folder / "tower.dae", testing::ToDae(testing::MakeBox({0.05, 0.05, 0.12}, {0, 0, 0})));
  const std::string yaml = R"(roboflow_scenario: 1
name: meshes
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: mesh, name: sponge, file: sponge.ply, surface: table_1, at: [0.1, 0.0], scale: 1.0, color: yellow}
    - {type: mesh, name: tower, file: tower.dae, surface: table_1, at: [-0.1, 0.2], scale: 1.0, color: purple}
)";
  const auto loaded = scenario::ParseScenario(yaml, folder / "meshes.scenario.yaml");
  ASSERT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
  ComposeOptions options;
  options.include_robot = false;
  ComposeResult composed = ComposeWorld(*loaded.scenario, options);
  ASSERT_TRUE(composed.world) << composed.diagnostics.FormatAll();
  const ComposedWorld& world = *composed.world;
  EXPECT_NEAR(world.index.FindObject("sponge")->geometry.size[0], 0.10, 1e-6);
  EXPECT_NEAR(world.index.FindObject("tower")->geometry.size[2], 0.12, 1e-6);
  core::DataPtr data = core::MakeData(world.model.get());
  ResetToInitialState(world, data.get());
  Simulate(world.model.get(), data.get(), 1.5);
  EXPECT_NEAR(GetObjectPose(world, data.get(), "sponge")->p_W[2], 0.74 + 0.02, 0.002);
  EXPECT_NEAR(GetObjectPose(world, data.get(), "tower")->p_W[2], 0.74 + 0.06, 0.002);
  std::filesystem::remove_all(folder);
}

constexpr const char* kDrawerScenario = R"(roboflow_scenario: 1
name: drawers
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [0.0, 1.5], yaw: -1.5708, size: [0.5, 0.45, 0.75], drawers: 2}
  objects:
    - {type: marker, name: m7, id: 7, size: 0.06, attach: cabinet.drawer_1}
)";

TEST(ComposeTest, DrawerFrontsCarryDecodableMarkers) {
  ComposedWorld world = ComposeOrFail(kDrawerScenario, false);
  const DrawerEntry* first = world.index.FindDrawer("cabinet.drawer_1");
  const DrawerEntry* second = world.index.FindDrawer("cabinet.drawer_2");
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(first->marker_id, 7);   // the scenario's marker
  EXPECT_EQ(second->marker_id, 0);  // the lowest free id
  const MarkerEntry* m7 = world.index.FindMarker("m7");
  ASSERT_NE(m7, nullptr);
  EXPECT_EQ(m7->attached_to, "cabinet.drawer_1");
  EXPECT_EQ(m7->body_id, first->body_id);  // moves with the drawer
  ASSERT_NE(world.index.FindMarker("cabinet.drawer_2.marker"), nullptr);
  for (int id : {7, 0}) {
    const std::string file = "marker_" + std::to_string(id) + ".png";
    const auto it = std::find_if(world.files.begin(), world.files.end(),
                                 [&](const core::VirtualFile& f) { return f.name == file; });
    ASSERT_NE(it, world.files.end()) << file;
    const cv::Mat texture = DecodeImage(it->contents);
    ASSERT_FALSE(texture.empty());
    cv::Mat framed;
    cv::copyMakeBorder(texture, framed, 40, 40, 40, 40, cv::BORDER_CONSTANT, cv::Scalar(128));
    EXPECT_EQ(DetectMarkerIds(framed), std::vector<int>{id});
  }
}

TEST(ComposeTest, ExampleScenariosCompose) {
  const std::filesystem::path folder = std::filesystem::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "examples";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().string().find(".scenario.yaml") == std::string::npos) continue;
    const auto loaded = scenario::LoadScenario(entry.path());
    ASSERT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
    const ComposeResult composed = ComposeWorld(scenario::ApplyRandomization(*loaded.scenario, 1));
    EXPECT_TRUE(composed.world) << entry.path() << "\n" << composed.diagnostics.FormatAll();
    ++count;
  }
  EXPECT_GE(count, 3);
}

TEST(ComposeTest, TrashCanIsHollow) {
  ComposedWorld world = ComposeOrFail(R"(roboflow_scenario: 1
name: trash
world:
  furniture:
    - {type: trash_can, name: trash, pos: [1.0, -1.0], yaw: 0.3, size: [0.35, 0.35, 0.5]}
  objects:
    - {type: block, name: b1, pos: [1.02, -0.98, 0.7], size: [0.05, 0.05, 0.05]}
)",
                                      false);
  core::DataPtr data = core::MakeData(world.model.get());
  ResetToInitialState(world, data.get());
  Simulate(world.model.get(), data.get(), 2.0);
  const auto block = *GetObjectPose(world, data.get(), "b1");
  EXPECT_NEAR(block.p_W[2], 0.01 + 0.025, 0.002);  // on the can's floor
  EXPECT_LT(std::hypot(block.p_W[0] - 1.0, block.p_W[1] + 1.0), 0.15);
  // Its floor is a surface for events.
  EXPECT_TRUE(MoveObject(world, data.get(), "b1", scenario::OnSurface{"trash", {0.05, -0.05}, {}}, 0.0).ok());
}

TEST(ComposeTest, ContactBuffersAreSizedToTheScene) {
  std::string yaml = R"(roboflow_scenario: 1
name: many
world:
  furniture:
    - {type: table, name: table_1, pos: [0.0, 0.0], size: [2.0, 2.0, 0.74]}
  objects:
)";
  for (int i = 0; i < 64; ++i) {
    yaml += fmt::format(
        "    - {{type: block, name: b{}, surface: table_1, at: [{}, {}], size: [0.05, 0.05, 0.05]}}\n", i,
        -0.8 + 0.2 * (i % 8), -0.8 + 0.2 * (i / 8));
  }
  ComposedWorld world = ComposeOrFail(yaml, false);
  // The robot's 100, 16 for the table, 16 per block.
  EXPECT_EQ(world.model->nconmax, 100 + 16 + 64 * 16);
  // 4 rows per contact (condim is at most 4), plus the robot's joint and
  // tendon limits and friction losses and its equalities.
  EXPECT_GT(world.model->njmax, 4 * world.model->nconmax);
  EXPECT_LT(world.model->njmax, 4 * world.model->nconmax + 200);
  // A tabletop's buffers are a fraction of pr2.xml's busy-table 800 / 2400
  // (~70 MB per mjData): MuJoCo 2.2 keeps an njmax x njmax matrix.
  const ComposedWorld five = ComposeOrFail(R"(roboflow_scenario: 1
name: five_blocks
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.18, 0.22], size: [0.05, 0.05, 0.05]}
    - {type: block, name: b2, surface: table_1, at: [-0.15, 0.02], size: [0.05, 0.05, 0.05]}
    - {type: block, name: b3, surface: table_1, at: [-0.06, 0.14], size: [0.05, 0.05, 0.05]}
    - {type: block, name: b4, surface: table_1, at: [0.08, -0.04], size: [0.05, 0.05, 0.05]}
    - {type: block, name: b5, surface: table_1, at: [0.03, 0.05], size: [0.05, 0.05, 0.05]}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12]}
)",
                                           true);
  EXPECT_EQ(five.model->nconmax, 100 + 16 + 5 * 16 + 24);
  EXPECT_LT(five.model->njmax, 1000);
}

TEST(ComposeTest, FreeMarkerCardLiesOnItsSurface) {
  ComposedWorld world = ComposeOrFail(R"(roboflow_scenario: 1
name: card
world:
  furniture:
    - {type: table, name: table_1, pos: [0.8, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: marker, name: m3, id: 3, size: 0.06, surface: table_1, at: [0.0, 0.1], yaw: 0.4}
)",
                                      false);
  const MarkerEntry* marker = world.index.FindMarker("m3");
  ASSERT_NE(marker, nullptr);
  EXPECT_EQ(marker->attached_to, "");
  EXPECT_EQ(marker->body_id, world.index.FindObject("m3")->body_id);
  core::DataPtr data = core::MakeData(world.model.get());
  ResetToInitialState(world, data.get());
  Simulate(world.model.get(), data.get(), 1.0);
  EXPECT_NEAR(GetObjectPose(world, data.get(), "m3")->p_W[2], 0.74 + 0.002, 0.001);
}

// ------------------------------------------------------------ errors

// A sweep's friction and mass scales act on the objects (those on stage and
// those an event brings in) and on nothing else: furniture, the floor and
// the robot keep their friction and masses.
TEST(ComposeTest, SweepScalesObjectFrictionAndMassOnly) {
  const scenario::Scenario scenario = testing::ParseScenarioOrFail(kTabletop);
  const ComposeResult plain = ComposeWorld(scenario);
  ComposeOptions options;
  options.friction_scale = 0.5;
  options.mass_scale = 3.0;
  const ComposeResult scaled = ComposeWorld(scenario, options);
  ASSERT_TRUE(plain.world && scaled.world) << plain.diagnostics.FormatAll() << scaled.diagnostics.FormatAll();
  const mjModel* a = plain.world->model.get();
  const mjModel* b = scaled.world->model.get();
  ASSERT_EQ(a->ngeom, b->ngeom);
  ASSERT_EQ(a->nbody, b->nbody);
  const std::set<std::string> objects = {"b1", "bin", "c1", "bottle", "c4"};
  auto is_object = [&](int body) {
    const char* root = mj_id2name(a, mjOBJ_BODY, a->body_rootid[body]);
    return root != nullptr && objects.contains(root);
  };
  int scaled_geoms = 0, kept_geoms = 0;
  for (int g = 0; g < a->ngeom; ++g) {
    const bool collides = a->geom_contype[g] != 0 || a->geom_conaffinity[g] != 0;
    const bool object = is_object(a->geom_bodyid[g]);
    for (int k = 0; k < 3; ++k) {
      const double before = a->geom_friction[3 * g + k], after = b->geom_friction[3 * g + k];
      if (object && collides) {
        EXPECT_DOUBLE_EQ(after, 0.5 * before)
            << "geom " << g << " of " << mj_id2name(a, mjOBJ_BODY, a->geom_bodyid[g]);
      } else {
        EXPECT_EQ(after, before) << "geom " << g;
      }
    }
    (object && collides ? scaled_geoms : kept_geoms) += 1;
  }
  EXPECT_GT(scaled_geoms, 30);  // the cups' wall segments among them
  EXPECT_GT(kept_geoms, 30);    // the robot's, the tables', the floor
  int scaled_bodies = 0;
  for (int body = 1; body < a->nbody; ++body) {
    if (is_object(body)) {
      EXPECT_NEAR(b->body_mass[body], 3.0 * a->body_mass[body], 1e-12 * a->body_mass[body])
          << mj_id2name(a, mjOBJ_BODY, body);
      EXPECT_NEAR(b->body_inertia[3 * body], 3.0 * a->body_inertia[3 * body],
                  1e-9 * a->body_inertia[3 * body]);
      scaled_bodies += a->body_mass[body] > 0.0;
    } else {
      EXPECT_EQ(b->body_mass[body], a->body_mass[body]) << mj_id2name(a, mjOBJ_BODY, body);
    }
  }
  EXPECT_GE(scaled_bodies, 5);
  // The block's MJCF: 0.8 sliding friction halved, 75 g tripled.
  const int block = mj_name2id(b, mjOBJ_BODY, "b1");
  EXPECT_NEAR(b->body_mass[block], 3.0 * kBlockDensity * 0.05 * 0.05 * 0.05, 1e-12);
  EXPECT_EQ(b->geom_friction[3 * b->body_geomadr[block]], 0.5 * kObjectFriction);
}

TEST(ComposeErrorTest, BadSweepScales) {
  const scenario::Scenario scenario = testing::ParseScenarioOrFail(kTabletop);
  ComposeOptions options;
  options.mass_scale = 0.0;
  const ComposeResult result = ComposeWorld(scenario, options);
  EXPECT_FALSE(result.world.has_value());
  EXPECT_EQ(
      result.diagnostics.FormatAll(),
      "test.scenario.yaml: error[world]: friction scale 1 and mass scale 0: need friction >= 0 and mass > "
      "0, both finite\n");
}

TEST(ComposeErrorTest, ObjectTooLargeForItsSurface) {
  const std::string errors = ComposeErrors(R"(roboflow_scenario: 1
name: big
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: slab, surface: table_1, at: [0.1, 0.0], size: [0.5, 0.3, 0.05]}
)");
  EXPECT_EQ(errors,
            "test.scenario.yaml:7:42: error[world]: 'slab' (0.5 x 0.3 x 0.05 m) does not fit on 'table_1' at "
            "[0.1, 0]: "
            "it reaches 0.05 m past the edge of the surface (0.6 x 1.2 m)\n");
}

TEST(ComposeErrorTest, OverlappingObjects) {
  const std::string errors = ComposeErrors(R"(roboflow_scenario: 1
name: overlap
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [0.0, 0.0], size: [0.05, 0.05, 0.05]}
    - {type: block, name: b2, surface: table_1, at: [0.03, 0.0], size: [0.05, 0.05, 0.05]}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12]}
    - {type: block, name: b3, surface: table_1, at: [0.1, -0.35], size: [0.05, 0.05, 0.05]}
)");
  EXPECT_NE(errors.find("test.scenario.yaml:8:7: error[world]: 'b2' overlaps 'b1'\n"), std::string::npos)
      << errors;
  EXPECT_NE(
      errors.find("test.scenario.yaml:10:7: error[world]: 'b3' overlaps 'bin' (it would have to fit inside "
                  "its walls to stand in it)"),
      std::string::npos)
      << errors;
}

TEST(ComposeErrorTest, BadMarkersAndNames) {
  const std::string errors = ComposeErrors(R"(roboflow_scenario: 1
name: markers
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [0.0, 1.5], size: [0.5, 0.45, 0.75], drawers: 2}
    - {type: table, name: base_link, pos: [2.0, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: marker, name: m1, id: 3, size: 0.2, attach: cabinet.drawer_1}
    - {type: marker, name: m2, id: 4, size: 0.05, attach: cabinet.drawer_2}
    - {type: marker, name: m3, id: 5, size: 0.05, attach: cabinet.drawer_2}
)");
  EXPECT_NE(
      errors.find("test.scenario.yaml:6:7: error[world]: the name 'base_link' is taken by the robot model"),
      std::string::npos)
      << errors;
  EXPECT_NE(errors.find(
                "test.scenario.yaml:8:7: error[world]: marker 'm1' of size 0.2 m needs a 0.267 m square with "
                "its white margin, but 'cabinet.drawer_1' has room for 0.099 m"),
            std::string::npos)
      << errors;
  EXPECT_NE(
      errors.find(
          "test.scenario.yaml:10:7: error[world]: marker 'm3' is the second marker on 'cabinet.drawer_2'; "
          "one marker per part"),
      std::string::npos)
      << errors;
}

TEST(ComposeErrorTest, ItemsStartingInsideEachOther) {
  const std::string errors = ComposeErrors(R"(roboflow_scenario: 1
name: crowded
robot: {base: [0.0, 0.0, 0.0], arms: tucked}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.2, 0.0], size: [0.6, 1.2, 0.74]}
    - {type: obstacle, name: crate, pos: [2.0, 0.0], size: [0.4, 0.4, 0.4]}
  objects:
    - {type: block, name: b1, pos: [2.0, 0.0, 0.35], size: [0.05, 0.05, 0.05]}
)");
  EXPECT_NE(errors.find("test.scenario.yaml:3:8: error[world]: the robot starts "), std::string::npos)
      << errors;
  EXPECT_NE(errors.find(" mm inside 'table_1' (at "), std::string::npos) << errors;
  EXPECT_NE(
      errors.find("test.scenario.yaml:9:7: error[world]: 'b1' starts 25 mm inside 'crate': move one of them"),
      std::string::npos)
      << errors;
}

TEST(ComposeErrorTest, BadMeshIsLocated) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "roboflow_world_bad_mesh_test";
  std::filesystem::create_directories(folder);
  testing::WriteText(folder / "broken.ply", "ply\nformat ascii 1.0\nelement vertex 2\nend_header\n");
  const auto loaded = scenario::ParseScenario(R"(roboflow_scenario: 1
name: bad_mesh
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: mesh, name: junk, file: broken.ply, surface: table_1, at: [0.1, 0.0]}
)",
                                              folder / "bad.scenario.yaml");
  ASSERT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
  const ComposeResult composed = ComposeWorld(*loaded.scenario);
  EXPECT_FALSE(composed.world);
  const std::string errors = composed.diagnostics.FormatAll();
  EXPECT_NE(errors.find("bad.scenario.yaml:7:7: error[world]: mesh object 'junk': cannot read mesh"),
            std::string::npos)
      << errors;
  std::filesystem::remove_all(folder);
}

TEST(ComposeErrorTest, MissingRobotModel) {
  ComposeOptions options;
  options.robot_model = "/nonexistent/pr2.xml";
  const ComposeResult composed = ComposeWorld(testing::ParseScenarioOrFail(kTabletop), options);
  EXPECT_FALSE(composed.world);
  EXPECT_EQ(composed.diagnostics.FormatAll(),
            "test.scenario.yaml: error[world]: cannot read the robot model /nonexistent/pr2.xml\n");
}

// ------------------------------------------------------------ busy scene

TEST(ComposeTest, TwentyObjectsOnATableRunSixtySeconds) {
  std::string yaml = R"(roboflow_scenario: 1
name: busy
robot: {base: [0.0, 0.0, 0.0], torso: 0.3, arms: tucked}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.95, 0.0], size: [0.8, 1.6, 0.74]}
  objects:
)";
  int count = 0;
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 5; ++column) {
      const double x = -0.3 + 0.2 * row, y = -0.6 + 0.3 * column;
      const std::string at = fmt::format("surface: table_1, at: [{}, {}]", x, y);
      switch ((row + column) % 4) {
        case 0:
          yaml += fmt::format(
              "    - {{type: block, name: o{}, {}, yaw: 0.3, size: [0.05, 0.05, 0.05], color: red}}\n", count,
              at);
          break;
        case 1:
          yaml += fmt::format("    - {{type: cup, name: o{}, {}, radius: 0.04, height: 0.1, color: white}}\n",
                              count, at);
          break;
        case 2:
          yaml += fmt::format(
              "    - {{type: bottle, name: o{}, {}, radius: 0.033, height: 0.22, color: green}}\n", count,
              at);
          break;
        default:
          yaml += fmt::format("    - {{type: box, name: o{}, {}, size: [0.14, 0.16, 0.08], color: blue}}\n",
                              count, at);
      }
      ++count;
    }
  }
  ComposedWorld world = ComposeOrFail(yaml, true);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  const auto start = std::chrono::steady_clock::now();
  int max_contacts = 0, max_rows = 0;
  const int steps = static_cast<int>(60.0 / m->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    mj_step(m, data.get());
    max_contacts = std::max(max_contacts, data->ncon);
    max_rows = std::max(max_rows, data->nefc);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "[ measure ] 20 objects + PR2, 60 s simulated: %.2f s wall (%.0f steps/s), max %d contacts (nconmax "
      "%d), "
      "max %d rows (njmax %d)\n",
      wall, steps / wall, max_contacts, m->nconmax, max_rows, m->njmax);
  EXPECT_FALSE(core::DescribeDataWarnings(data.get()).has_value()) << *core::DescribeDataWarnings(data.get());
  // The scene-sized buffers leave at least twice what the scene used.
  EXPECT_LT(2 * max_contacts, m->nconmax);
  EXPECT_LT(2 * max_rows, m->njmax);
  for (const ObjectEntry& object : world.index.objects) {
    const auto pose = *GetObjectPose(world, data.get(), object.name);
    EXPECT_NEAR(pose.p_W[2], 0.74 + object.geometry.size[2] / 2, 0.003) << object.name;
    EXPECT_NEAR(pose.p_W[0], object.p_W[0], 0.005) << object.name;
    EXPECT_NEAR(pose.p_W[1], object.p_W[1], 0.005) << object.name;
  }
}

}  // namespace
}  // namespace roboflow::world
