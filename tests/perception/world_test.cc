// Perception on worlds composed by roboflow::world from the project's
// scenario files: the objects, furniture and marker textures as a run sees
// them, with the robot in the scenario's initial pose.

#include <algorithm>
#include <cmath>
#include <cstdio>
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

WorldShot ShootScenario(const std::string& relative, const Eigen::Vector3d& p_WTarget) {
  const auto loaded = scenario::LoadScenario(core::DataDir() / "scenarios" / relative);
  if (!loaded.scenario) throw std::runtime_error("cannot load " + relative);
  auto composed = world::ComposeWorld(*loaded.scenario);
  if (!composed.world) throw std::runtime_error("cannot compose " + relative);
  WorldShot shot{std::move(*composed.world), nullptr, Eigen::Isometry3d::Identity(), {}, {}};
  shot.data = core::MakeData(shot.world.model.get());
  world::ResetToInitialState(shot.world, shot.data.get());
  shot.X_WB = BasePose(*shot.world.model, *shot.data);
  AimHead(*shot.world.model, *shot.data, p_WTarget);
  render::OffscreenRenderer renderer(*shot.world.model);
  shot.rgbd = renderer.Render(*shot.data, render::NamedCamera{"head_camera"}, {640, 480});
  // As a run sees it: through the Kinect model, seeded from the scenario.
  KinectNoise(loaded.scenario->seed).Apply(shot.rgbd);
  PerceptionParams params;
  for (const world::MarkerEntry& marker : shot.world.index.markers)
    params.markers.side_by_id[marker.id] = marker.size;
  shot.perception = Perceive(shot.rgbd, shot.X_WB, params);
  return shot;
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

}  // namespace
}  // namespace roboflow::perception::testing
