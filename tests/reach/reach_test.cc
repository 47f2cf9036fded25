#include "roboflow/reach/reach.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

namespace roboflow::reach {
namespace {

// The robot at the origin facing +x, a small table in front of it, and a
// thin wall 1.2 m high standing just before the table's near edge on its left
// part (y -0.05..0.25), between the robot and that part of the table.
constexpr const char* kScene = R"(roboflow_scenario: 1
name: reach_test
robot: {base: [0.0, 0.0, 0.0], torso: 0.2, arms: untucked, head: [0.0, 0.0]}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.7, 0.0], size: [0.4, 0.8, 0.74]}
    - {type: obstacle, name: wall, pos: [0.47, 0.1], size: [0.04, 0.3, 1.2]}
)";

world::ComposedWorld Compose(const char* yaml) {
  scenario::ScenarioLoadResult loaded = scenario::ParseScenario(yaml, "reach_test.scenario.yaml");
  if (!loaded.scenario) throw std::runtime_error(loaded.diagnostics.FormatAll());
  world::ComposeResult composed = world::ComposeWorld(*loaded.scenario);
  if (!composed.world) throw std::runtime_error(composed.diagnostics.FormatAll());
  return std::move(*composed.world);
}

class ReachTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { world_ = new world::ComposedWorld(Compose(kScene)); }
  static void TearDownTestSuite() {
    delete world_;
    world_ = nullptr;
  }
  static double TableTop() { return world_->index.FindSurface("table_1")->geometry.top_z; }
  static world::ComposedWorld* world_;
};
world::ComposedWorld* ReachTest::world_ = nullptr;

TEST_F(ReachTest, GraspPosesPointTheToolDownOrAlongTheReach) {
  const control::Pose X_WBase;  // identity
  const control::Pose top = GraspPose(X_WBase, {0.5, -0.5, 0.8}, Grasp::kTop);
  EXPECT_TRUE((top.q * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  // The fingers close horizontally, across the reach.
  EXPECT_NEAR((top.q * Eigen::Vector3d::UnitY()).z(), 0.0, 1e-12);
  const control::Pose side = GraspPose(X_WBase, {0.5, -0.5, 0.8}, Grasp::kSide);
  EXPECT_TRUE((side.q * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(1, -1, 0).normalized(), 1e-12));
  EXPECT_TRUE((side.q * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST_F(ReachTest, APointInFrontOfTheRightArmAtTableHeightIsReachableTopAndSide) {
  ReachChecker checker(*world_, control::Arm::kRight, {});
  const Eigen::Vector3d p_WTool(0.6, -0.25, TableTop() + 0.03);
  for (Grasp grasp : kGrasps) {
    const PointReach reach = checker.Check(p_WTool, grasp);
    EXPECT_EQ(reach.verdict, Verdict::kReachable) << GraspName(grasp) << ": " << reach.collision;
    EXPECT_TRUE(reach.ik.success);
    EXPECT_LT(reach.ik.position_error, 0.01);
    // The solution really puts the tool there (the solver's own forward
    // kinematics is independent of the check's verdict).
    const control::Pose X_WTool = GraspPose(checker.X_WBase(), p_WTool, grasp);
    control::IkSolver solver(world_->model.get(),
                             control::ResolveRobot(world_->model.get()).arm(control::Arm::kRight));
    core::DataPtr data = core::MakeData(world_->model.get());
    world::ResetToInitialState(*world_, data.get());
    const control::Pose X_WReached = solver.ForwardKinematics(data.get(), reach.ik.joints);
    EXPECT_LT((X_WReached.p - X_WTool.p).norm(), 0.01);
    EXPECT_LT(control::RotationAngle(X_WReached.q, X_WTool.q), 0.05);
  }
}

TEST_F(ReachTest, APointOneAndAHalfMetresAwayIsOutOfReach) {
  ReachChecker checker(*world_, control::Arm::kRight, {});
  for (Grasp grasp : kGrasps) {
    const PointReach reach = checker.Check({1.5, -0.2, TableTop() + 0.03}, grasp);
    EXPECT_EQ(reach.verdict, Verdict::kOutOfReach) << GraspName(grasp);
    EXPECT_FALSE(reach.ik.success);
    EXPECT_GT(reach.ik.position_error, 0.2);
  }
}

TEST_F(ReachTest, APointBehindTheTallWallCollidesAndIsReachableOnlyWithoutTheCollisionCheck) {
  // Just behind the wall, low: the left arm's IK reaches it through the wall.
  const Eigen::Vector3d p_WTool(0.56, 0.1, TableTop() + 0.03);
  ReachOptions no_collisions;
  no_collisions.check_collisions = false;
  ReachChecker blind(*world_, control::Arm::kLeft, no_collisions);
  EXPECT_EQ(blind.Check(p_WTool, Grasp::kSide).verdict, Verdict::kReachable);
  ReachChecker checker(*world_, control::Arm::kLeft, {});
  const PointReach reach = checker.Check(p_WTool, Grasp::kSide);
  EXPECT_EQ(reach.verdict, Verdict::kCollides);
  EXPECT_NE(reach.collision.find("vs wall"), std::string::npos) << reach.collision;
  EXPECT_EQ(reach.collision.rfind("l_", 0), 0u) << reach.collision;
}

TEST_F(ReachTest, TheMapCoversEverySurfaceAndItsSummariesCountItsCells) {
  ReachOptions options;
  options.grid = 0.1;
  const std::array<control::Arm, 1> arms = {control::Arm::kRight};
  const ReachMap map = ComputeReachMap(*world_, arms, options);
  ASSERT_EQ(map.surfaces.size(), 2u);  // the table and the wall's top
  const SurfaceReach& table = map.surfaces[0];
  EXPECT_EQ(table.grid.name, "table_1");
  EXPECT_EQ(table.grid.nx, 4);
  EXPECT_EQ(table.grid.ny, 8);
  const int n = table.grid.cell_count();
  EXPECT_EQ(map.points_checked, 2 * (n + map.surfaces[1].grid.cell_count()));
  for (Grasp grasp : kGrasps) {
    const GraspSummary summary = table.Summarize(grasp, map.X_WBase);
    int reachable = 0;
    for (int k = 0; k < n; ++k) reachable += table.arms[0].cells[k][grasp == Grasp::kTop ? 0 : 1].reachable();
    EXPECT_EQ(summary.reachable_cells, reachable);
    EXPECT_NEAR(summary.area, reachable * 0.01, 1e-9);
    EXPECT_NEAR(summary.fraction, static_cast<double>(reachable) / n, 1e-9);
    // Some of the table, not all of it (its far left corner is 1 m from
    // the right shoulder).
    EXPECT_GT(reachable, 0) << GraspName(grasp);
    EXPECT_LT(reachable, n) << GraspName(grasp);
    EXPECT_GE(summary.x[0], 0.5 - 1e-9);
    EXPECT_LE(summary.x[1], 0.9 + 1e-9);
  }
  // Each cell says what the single-point check says of its centre.
  ReachChecker checker(*world_, control::Arm::kRight, options);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d p = table.grid.CellCenter(k % table.grid.nx, k / table.grid.nx, options.height);
    EXPECT_EQ(table.arms[0].cells[k][0].verdict, checker.Check(p, Grasp::kTop).verdict) << k;
  }
}

TEST_F(ReachTest, ThePictureShowsEachCellInItsColourAndIsTheSameEveryTime) {
  ReachOptions options;
  options.grid = 0.1;
  const std::array<control::Arm, 1> arms = {control::Arm::kRight};
  const ReachMap map = ComputeReachMap(*world_, arms, options);
  const ReachPicture picture = DrawReachMap(*world_, map, {480, 360});
  ASSERT_EQ(picture.image.width, 480);
  ASSERT_EQ(picture.image.height, 360);
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "roboflow_reach_test_map.png";
  render::WritePng(picture.image, file);
  const cv::Mat bgr = cv::imread(file.string(), cv::IMREAD_COLOR);
  std::filesystem::remove(file);
  ASSERT_EQ(bgr.cols, 480);
  ASSERT_EQ(bgr.rows, 360);
  int both = 0, neither = 0;
  const SurfaceReach& table = map.surfaces[0];
  for (int j = 0; j < table.grid.ny; ++j) {
    for (int i = 0; i < table.grid.nx; ++i) {
      const int index = j * table.grid.nx + i;
      const bool top = table.Reachable(index, Grasp::kTop), side = table.Reachable(index, Grasp::kSide);
      const auto& color = top && side ? kColorBoth
                          : top       ? kColorTopOnly
                          : side      ? kColorSideOnly
                                      : kColorNeither;
      both += top && side;
      neither += !top && !side;
      const std::optional<Eigen::Vector3d> uv = picture.view.Project(table.grid.CellCenter(i, j, 0.0));
      ASSERT_TRUE(uv);
      const cv::Vec3b pixel =
          bgr.at<cv::Vec3b>(static_cast<int>(std::lround(uv->y())), static_cast<int>(std::lround(uv->x())));
      // At least kCellOpacity of the pixel is the cell's colour: each
      // channel within 0.4 * 255 of 0.6 * colour + 0.4 * (whatever is under it).
      for (int c = 0; c < 3; ++c) {
        const double expected_low = kCellOpacity * color[c];
        const double value = pixel[2 - c];
        EXPECT_GE(value, expected_low - 1.0) << "cell " << i << "," << j << " channel " << c;
        EXPECT_LE(value, expected_low + (1.0 - kCellOpacity) * 255.0 + 1.0)
            << "cell " << i << "," << j << " channel " << c;
      }
    }
  }
  EXPECT_GT(both, 0);
  EXPECT_GT(neither, 0);
  // Same map, same picture, pixel for pixel.
  const ReachPicture again = DrawReachMap(*world_, map, {480, 360});
  EXPECT_EQ(again.image.pixels, picture.image.pixels);
}

TEST_F(ReachTest, BadOptionsAreRefused) {
  ReachOptions options;
  options.grid = 0.0;
  const std::array<control::Arm, 1> arms = {control::Arm::kRight};
  EXPECT_THROW(ComputeReachMap(*world_, arms, options), std::invalid_argument);
  EXPECT_THROW(ComputeReachMap(*world_, std::span<const control::Arm>(), ReachOptions{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace roboflow::reach
