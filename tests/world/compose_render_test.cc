// The fiducials of a composed world, seen through the renderer: rendered
// pixels of a drawer front decode back to the drawer's marker id.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "roboflow/render/offscreen_renderer.h"
#include "roboflow/world/compose.h"
#include "roboflow/world/marker.h"
#include "world_test_util.h"

namespace roboflow::world {
namespace {

TEST(ComposeRenderTest, DrawerMarkersDecodeFromRenderedPixels) {
  ComposedWorld world = testing::ComposeOrFail(R"(roboflow_scenario: 1
name: drawers
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [1.0, 0.5], yaw: 2.5, size: [0.5, 0.45, 0.75], drawers: 2}
  objects:
    - {type: marker, name: m7, id: 7, size: 0.06, attach: cabinet.drawer_1}
)",
                                               false);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  render::OffscreenRenderer renderer(*m, render::RenderPreset::kPerception);
  // A camera 0.8 m in front of the cabinet's front face, at drawer height.
  const double yaw = 2.5;
  const Eigen::Vector3d forward(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d front = Eigen::Vector3d(1.0, 0.5, 0.0) + 0.25 * forward;
  render::LookAtCamera camera;
  camera.p_WTarget = front + Eigen::Vector3d(0, 0, 0.45);
  camera.p_WEye = front + 0.8 * forward + Eigen::Vector3d(0, 0, 0.6);
  camera.fovy_deg = 45;
  auto detect = [&] {
    const render::RgbImage image = renderer.RenderRgb(*data, camera, {640, 480});
    cv::Mat gray;
    cv::cvtColor(image.AsMat(), gray, cv::COLOR_RGB2GRAY);
    return DetectMarkerIds(gray);
  };
  EXPECT_EQ(detect(), (std::vector<int>{0, 7}));
  // Opened 0.2 m, the top drawer's marker comes along and still reads.
  data->qpos[world.index.FindDrawer("cabinet.drawer_1")->qpos_adr] = 0.2;
  mj_forward(m, data.get());
  EXPECT_EQ(detect(), (std::vector<int>{0, 7}));
}

}  // namespace
}  // namespace roboflow::world
