// Perception on worlds composed by roboflow::world from the project's
// scenario files: the objects, furniture and marker textures as a run sees
// them, with the robot in the scenario's initial pose.

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/core/paths.h"
#include "roboflow/perception/matching.h"
#include "roboflow/perception/perception.h"
#include "roboflow/perception/sensor_noise.h"
#include "roboflow/render/offscreen_renderer.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"
#include "scene.h"

namespace roboflow::perception::testing {
namespace {

using ::testing::IsEmpty;

struct WorldShot {
  world::ComposedWorld world;
  core::DataPtr data;
  Eigen::Isometry3d X_WB;
  render::RgbdFrame rgbd;
  Perception perception;
};

WorldShot ShootScenarioFile(const std::filesystem::path& path, const Eigen::Vector3d& p_WTarget,
                            const PerceptionParams& base_params = {}) {
  const auto loaded = scenario::LoadScenario(path);
  if (!loaded.scenario) throw std::runtime_error("cannot load " + path.string());
  auto composed = world::ComposeWorld(*loaded.scenario);
  if (!composed.world) throw std::runtime_error("cannot compose " + path.string());
  WorldShot shot{std::move(*composed.world), nullptr, Eigen::Isometry3d::Identity(), {}, {}};
  shot.data = core::MakeData(shot.world.model.get());
  world::ResetToInitialState(shot.world, shot.data.get());
  shot.X_WB = BasePose(*shot.world.model, *shot.data);
  AimHead(*shot.world.model, *shot.data, p_WTarget);
  render::OffscreenRenderer renderer(*shot.world.model);
  shot.rgbd = renderer.Render(*shot.data, render::NamedCamera{"head_camera"}, {640, 480});
  // As a run sees it: through the Kinect model, seeded from the scenario.
  KinectNoise(loaded.scenario->seed).Apply(shot.rgbd);
  PerceptionParams params = base_params;
  for (const world::MarkerEntry& marker : shot.world.index.markers)
    params.markers.side_by_id[marker.id] = marker.size;
  shot.perception = Perceive(shot.rgbd, shot.X_WB, params);
  return shot;
}

WorldShot ShootScenario(const std::string& relative, const Eigen::Vector3d& p_WTarget,
                        const PerceptionParams& params = {}) {
  return ShootScenarioFile(core::DataDir() / "scenarios" / relative, p_WTarget, params);
}

// The object's centre in the base frame, from the simulator.
Eigen::Vector3d TrueCentre_B(const WorldShot& shot, const std::string& name) {
  const auto pose = world::GetObjectPose(shot.world, shot.data.get(), name);
  if (!pose) throw std::runtime_error("no object " + name);
  return shot.X_WB.inverse() * Eigen::Vector3d(pose->p_W[0], pose->p_W[1], pose->p_W[2]);
}

// The perceived object nearest a point, or -1 when none is within `radius`.
int NearestObject(const Perception& perception, const Eigen::Vector3d& p_B, double radius) {
  int found = -1;
  double best = radius;
  for (std::size_t i = 0; i < perception.objects.size(); ++i) {
    const double d = (perception.objects[i].X_BL.translation() - p_B).norm();
    if (d < best) {
      best = d;
      found = static_cast<int>(i);
    }
  }
  return found;
}

TEST(WorldPerceptionTest, ThreeBlocksAndTheBinOfTheScenarioAreFoundWhereTheSimulatorHasThem) {
  WorldShot shot = ShootScenario("blocks_in_box/three_blocks.scenario.yaml", {0.72, -0.12, 0.74});
  ASSERT_EQ(shot.perception.status, PerceptionStatus::kOk) << shot.perception.message;
  std::vector<bool> used(shot.perception.objects.size(), false);
  for (const world::ObjectEntry& object : shot.world.index.objects) {
    SCOPED_TRACE(object.name);
    const auto pose = world::GetObjectPose(shot.world, shot.data.get(), object.name);
    ASSERT_TRUE(pose.has_value());
    const Eigen::Vector3d p_B =
        shot.X_WB.inverse() * Eigen::Vector3d(pose->p_W[0], pose->p_W[1], pose->p_W[2]);
    int found = -1;
    for (std::size_t i = 0; i < shot.perception.objects.size(); ++i) {
      if ((shot.perception.objects[i].X_BL.translation() - p_B).norm() < 0.015) found = static_cast<int>(i);
    }
    ASSERT_GE(found, 0);
    used[static_cast<std::size_t>(found)] = true;
    const auto& size = object.geometry.size;
    const std::array<double, 3> truth = SortedDims({size[0], size[1], size[2]});
    const PerceivedObject& seen = shot.perception.objects[static_cast<std::size_t>(found)];
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(seen.dims[k], truth[k], 0.015);
    EXPECT_TRUE(seen.complete());
  }
  // This test does not mask the robot's body (a run does, with its
  // self-filter): through the Kinect model the untucked right arm, 0.47 m
  // ahead, can come out as an object above the table's near edge. Only
  // such a one is allowed.
  std::string extras;
  for (std::size_t i = 0; i < used.size(); ++i) {
    const PerceivedObject& o = shot.perception.objects[i];
    if (!used[i] && o.X_BL.translation().x() < 0.55) used[i] = true;
    if (!used[i])
      extras +=
          fmt::format(" {:.3f}x{:.3f}x{:.3f} at ({:.3f}, {:.3f}, {:.3f})", o.dims[0], o.dims[1], o.dims[2],
                      o.X_BL.translation().x(), o.X_BL.translation().y(), o.X_BL.translation().z());
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0) << "phantom objects:" << extras;
  // The demonstration's landmarks (three 5 cm blocks and the bin) match.
  const auto assignment =
      MatchLandmarks({{"block", ObjectDims{{0.05, 0.05, 0.05}}}, {"box", ObjectDims{{0.22, 0.30, 0.12}}}},
                     shot.perception.objects, shot.perception.markers);
  EXPECT_EQ(assignment.status, MatchStatus::kMatched);
}

TEST(WorldPerceptionTest, TheDrawerMarkerOfTheScenarioHasItsIdAndPose) {
  WorldShot shot = ShootScenario("examples/drawer.scenario.yaml", {0.8, 0.0, 0.55});
  const world::MarkerEntry* entry = nullptr;
  for (const world::MarkerEntry& marker : shot.world.index.markers) {
    if (marker.id == 7) entry = &marker;
  }
  ASSERT_NE(entry, nullptr);
  // The marker geom's +z face carries the texture: image right +x, up +y.
  const int g = entry->geom_id;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    X_WG.translation()(r) = shot.data->geom_xpos[3 * g + r];
    for (int c = 0; c < 3; ++c) X_WG.linear()(r, c) = shot.data->geom_xmat[9 * g + 3 * r + c];
  }
  const double half_thickness = shot.world.model->geom_size[3 * g + 2];
  const Eigen::Isometry3d X_WM = X_WG * Eigen::Translation3d(0, 0, half_thickness);
  const auto it = std::find_if(shot.perception.markers.begin(), shot.perception.markers.end(),
                               [](const PerceivedMarker& m) { return m.id == 7; });
  ASSERT_NE(it, shot.perception.markers.end());
  const Eigen::Isometry3d X_BM = shot.X_WB.inverse() * X_WM;
  EXPECT_LT((it->X_BM.translation() - X_BM.translation()).norm(), 0.01);
  EXPECT_LT(Eigen::AngleAxisd(it->X_BM.linear().transpose() * X_BM.linear()).angle() * 180 / std::numbers::pi,
            3.0);
  EXPECT_EQ(it->source, PoseSource::kDepthPlane);
  EXPECT_DOUBLE_EQ(it->side, 0.06);
}

// The perceived objects of two perceptions are the same (order, boxes,
// flags, pixel labels).
void ExpectSameObjects(const Perception& a, const Perception& b) {
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    SCOPED_TRACE(i);
    const PerceivedObject &x = a.objects[i], &y = b.objects[i];
    EXPECT_EQ(x.dims, y.dims);
    EXPECT_TRUE(x.X_BL.isApprox(y.X_BL, 0.0));
    EXPECT_EQ(x.pixel_count, y.pixel_count);
    EXPECT_EQ(x.complete(), y.complete());
    EXPECT_EQ(x.on_support, y.on_support);
    EXPECT_EQ(x.support, 0);
    EXPECT_EQ(y.support, 0);
  }
  EXPECT_EQ(a.object_labels, b.object_labels);
}

// Table scenes: the further supports add nothing and change nothing; what
// the default suite's programs perceive on tables stays as it was.
TEST(WorldPerceptionTest, TableScenesGiveTheSameObjectsWithFurtherSupports) {
  PerceptionParams only_surface;
  only_surface.further_supports = false;
  struct Case {
    const char* scenario;
    Eigen::Vector3d target;
  };
  for (const Case& c : {Case{"blocks_in_box/three_blocks.scenario.yaml", {0.72, -0.12, 0.74}},
                        Case{"cups_in_box/two_cups.scenario.yaml", {0.75, 0.0, 0.74}},
                        Case{"examples/drawer.scenario.yaml", {0.8, 0.0, 0.55}}}) {
    SCOPED_TRACE(c.scenario);
    const WorldShot with = ShootScenario(c.scenario, c.target);
    const WorldShot without = ShootScenario(c.scenario, c.target, only_surface);
    ASSERT_EQ(with.perception.status, PerceptionStatus::kOk) << with.perception.message;
    ExpectSameObjects(with.perception, without.perception);
    ASSERT_FALSE(with.perception.supports.empty());
    EXPECT_EQ(with.perception.supports[0].height, with.perception.surface->height);
    ASSERT_EQ(without.perception.supports.size(), 1u);
  }
}

// A cabinet with its top drawer open by `opening` m and a block on the
// drawer's floor at `at` (the floor's frame: x out of the front) with `yaw`,
// another on the cabinet top; written to a temporary scenario file.
std::filesystem::path DrawerScenario(double opening, const std::array<double, 2>& at, double yaw,
                                     const std::array<double, 3>& size,
                                     const std::string& on_top =
                                         "{type: block, name: on_top, surface: cabinet, "
                                         "at: [-0.12, 0.12], size: [0.05, 0.05, 0.05], "
                                         "color: blue}") {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     fmt::format("roboflow_perception_drawer_{}.scenario.yaml", getpid());
  std::ofstream out(path);
  out << fmt::format(R"(roboflow_scenario: 1
name: drawer_block
seed: 3
robot: {{base: [0.0, 0.0, 0.0], torso: 0.1, arms: tucked, head: [0.0, 0.6]}}
world:
  furniture:
    - {{type: cabinet, name: cabinet, pos: [1.05, 0.0], yaw: 3.14159265, size: [0.5, 0.45, 0.75],
       drawers: {{drawer_1: {}, drawer_2: 0}}}}
  objects:
    - {{type: block, name: in_drawer, surface: cabinet.drawer_1, at: [{}, {}], yaw: {}, size: [{}, {}, {}], color: red}}
    - {}
)",
                     opening, at[0], at[1], yaw, size[0], size[1], size[2], on_top);
  return path;
}

// Issue 13 item 3: a block on an open drawer's floor is perceived from the
// rendered pixels, on the drawer floor's support, with its centre and dims
// within 1.5 cm of the simulator's, although the drawer's front hides its
// lower part; the block on the cabinet top stays on the support surface.
TEST(WorldPerceptionTest, BlocksInAnOpenDrawerAreFoundOnTheDrawerFloor) {
  struct Placement {
    double opening;
    double x_W;  // the block's centre: world x (the cabinet's front faces -x)
    double y;    // its offset across the drawer from the floor's centre
    double yaw;
    std::array<double, 3> size;
  };
  const std::array<double, 3> cube{0.05, 0.05, 0.05}, brick{0.04, 0.08, 0.06};
  // Where the camera sees the whole top face: behind the band the drawer's
  // front hides and in front of the one under the cabinet's top
  // (docs/perception.md).
  const Placement placements[] = {
      {0.20, 0.80, 0.00, 0.0, cube},  {0.20, 0.76, 0.12, 0.0, cube},   {0.20, 0.85, -0.12, 0.0, cube},
      {0.20, 0.80, -0.06, 0.5, cube}, {0.15, 0.82, 0.00, 0.3, cube},   {0.15, 0.84, 0.12, 0.0, brick},
      {0.25, 0.72, 0.00, 0.0, cube},  {0.25, 0.78, -0.12, 0.8, brick}, {0.25, 0.85, 0.10, 0.0, cube},
      {0.30, 0.66, 0.10, 0.0, cube},  {0.30, 0.75, -0.10, 1.2, brick}, {0.30, 0.84, 0.05, 0.0, cube},
  };
  for (const Placement& p : placements) {
    const std::string label = fmt::format("opening {:.2f} at x_W {:.2f} y {:.2f} yaw {:.1f} size {}x{}x{}",
                                          p.opening, p.x_W, p.y, p.yaw, p.size[0], p.size[1], p.size[2]);
    SCOPED_TRACE(label);
    // The drawer floor's centre in the world; the floor frame's x points
    // out of the front, toward the robot (-x).
    const double floor_x_W = 1.05 - (0.005 + p.opening);
    const std::filesystem::path path = DrawerScenario(p.opening, {floor_x_W - p.x_W, p.y}, p.yaw, p.size);
    // The head looks at the drawer floor's middle, as a look_at would.
    const WorldShot shot = ShootScenarioFile(path, {floor_x_W, 0.0, 0.55});
    std::filesystem::remove(path);
    ASSERT_EQ(shot.perception.status, PerceptionStatus::kOk) << shot.perception.message;
    // The support surface is the cabinet top; the drawer floor a further one.
    EXPECT_NEAR(shot.perception.surface->height, 0.75, 0.01);
    const Eigen::Vector3d truth_B = TrueCentre_B(shot, "in_drawer");
    const int found = NearestObject(shot.perception, truth_B, 0.05);
    ASSERT_GE(found, 0) << "no object near the drawer's block";
    const PerceivedObject& seen = shot.perception.objects[static_cast<std::size_t>(found)];
    const std::array<double, 3> truth_dims = SortedDims(p.size);
    const double centre_error = (seen.X_BL.translation() - truth_B).norm();
    double dims_error = 0.0;
    for (std::size_t k = 0; k < 3; ++k)
      dims_error = std::max(dims_error, std::abs(seen.dims[k] - truth_dims[k]));
    std::printf(
        "drawer placement %s: centre error %.4f m, dims error %.4f m, dims %.3f x %.3f x %.3f, support "
        "%d at %.3f m, %s\n",
        label.c_str(), centre_error, dims_error, seen.dims[0], seen.dims[1], seen.dims[2], seen.support,
        seen.support_height, seen.complete() ? "complete" : "incomplete");
    EXPECT_LT(centre_error, 0.015);
    EXPECT_LT(dims_error, 0.015);
    EXPECT_GT(seen.support, 0);
    ASSERT_LT(static_cast<std::size_t>(seen.support), shot.perception.supports.size());
    // The drawer floor's top: the floor box 1 cm thick, 1 cm above the front's bottom.
    EXPECT_NEAR(seen.support_height, truth_B.z() - p.size[2] / 2, 0.01);
    EXPECT_TRUE(seen.complete());
    // The cabinet-top block (whole or cut by the image's edge when the
    // head looks far down into the drawer) stays on the support surface;
    // nothing else is on the drawer's floor: its walls and the cabinet are
    // no objects.
    const double top_z_B = TrueCentre_B(shot, "on_top").z();
    int on_drawer = 0;
    for (const PerceivedObject& object : shot.perception.objects) {
      if (object.X_BL.translation().z() > top_z_B - 0.03) {
        EXPECT_EQ(object.support, 0);
      }
      on_drawer += object.support > 0 ? 1 : 0;
    }
    EXPECT_EQ(on_drawer, 1);
  }
}

// A 22x30 cm bin covering most of the cabinet top: the open drawer's floor
// is then the biggest plane in view and the support surface, the cabinet top
// over it a further support. The block in the drawer and the bin are found
// on their own supports; the drawer's walls and the cabinet's top are no
// objects.
TEST(WorldPerceptionTest, ADrawerFloorBiggerInViewThanTheCabinetTopUnderIt) {
  const double opening = 0.25, floor_x_W = 1.05 - (0.005 + opening);
  const std::filesystem::path path =
      DrawerScenario(opening, {floor_x_W - 0.72, 0.0}, 0.0, {0.05, 0.05, 0.05},
                     "{type: box, name: on_top, surface: cabinet, at: [0.12, 0.0], size: [0.22, 0.30, 0.12], "
                     "color: blue}");
  const WorldShot shot = ShootScenarioFile(path, {floor_x_W, 0.0, 0.55});
  std::filesystem::remove(path);
  ASSERT_EQ(shot.perception.status, PerceptionStatus::kOk) << shot.perception.message;
  EXPECT_NEAR(shot.perception.surface->height, 0.532, 0.01);
  ASSERT_EQ(shot.perception.objects.size(), 2u);
  const int block = NearestObject(shot.perception, TrueCentre_B(shot, "in_drawer"), 0.015);
  const int bin = NearestObject(shot.perception, TrueCentre_B(shot, "on_top"), 0.015);
  ASSERT_GE(block, 0);
  ASSERT_GE(bin, 0);
  const PerceivedObject &b = shot.perception.objects[static_cast<std::size_t>(block)],
                        &box = shot.perception.objects[static_cast<std::size_t>(bin)];
  EXPECT_NEAR(b.support_height, 0.532, 0.01);
  EXPECT_TRUE(b.complete());
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(b.dims[k], 0.05, 0.015);
  EXPECT_NEAR(box.support_height, 0.75, 0.01);
  EXPECT_GT(box.support, 0);
  EXPECT_NEAR(box.dims[0], 0.22, 0.015);
  EXPECT_NEAR(box.dims[1], 0.30, 0.015);
  EXPECT_NEAR(box.dims[2], 0.12, 0.015);
}

// Blocks where the camera cannot see all of the top face: in the band
// just behind the drawer's front, and far back under the cabinet's top.
// Either nothing is reported there or the object is flagged incomplete:
// never a whole-looking box of the visible part.
TEST(WorldPerceptionTest, BlocksHalfHiddenInADrawerAreNotReportedComplete) {
  struct Hidden {
    double opening, x_W, y;
  };
  const std::array<double, 3> cube{0.05, 0.05, 0.05};
  for (const Hidden& h : {Hidden{0.20, 0.66, 0.0}, Hidden{0.20, 0.69, 0.1}, Hidden{0.20, 0.93, 0.0},
                          Hidden{0.20, 0.95, -0.1}, Hidden{0.30, 0.93, 0.0}}) {
    SCOPED_TRACE(fmt::format("opening {:.2f} at x_W {:.2f} y {:.2f}", h.opening, h.x_W, h.y));
    const double floor_x_W = 1.05 - (0.005 + h.opening);
    const std::filesystem::path path = DrawerScenario(h.opening, {floor_x_W - h.x_W, h.y}, 0.0, cube);
    const WorldShot shot = ShootScenarioFile(path, {floor_x_W, 0.0, 0.55});
    std::filesystem::remove(path);
    ASSERT_EQ(shot.perception.status, PerceptionStatus::kOk) << shot.perception.message;
    const int found = NearestObject(shot.perception, TrueCentre_B(shot, "in_drawer"), 0.05);
    if (found >= 0) {
      const PerceivedObject& seen = shot.perception.objects[static_cast<std::size_t>(found)];
      std::printf("hidden placement: %.3f x %.3f x %.3f support %d %s\n", seen.dims[0], seen.dims[1],
                  seen.dims[2], seen.support, seen.complete() ? "complete" : "incomplete");
      EXPECT_FALSE(seen.complete());
    } else {
      std::printf("hidden placement: not found\n");
    }
  }
}

}  // namespace
}  // namespace roboflow::perception::testing
