#include "roboflow/perception/objects.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/perception/perception.h"
#include "roboflow/render/offscreen_renderer.h"
#include "scene.h"
#include "truth.h"

namespace roboflow::perception::testing {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

constexpr double kCentreTolerance = 0.015;
constexpr double kDimsTolerance = 0.015;
constexpr double kYawToleranceDeg = 5.0;

struct Shape {
  ObjectKind kind;
  Eigen::Vector3d size;
  const char* label;
};

// Blocks of three sizes, a hollow cup, a bottle and two open boxes.
const Shape kShapes[] = {
    {ObjectKind::kBlock, {0.04, 0.04, 0.04}, "small block"},
    {ObjectKind::kBlock, {0.05, 0.08, 0.05}, "medium block"},
    {ObjectKind::kBlock, {0.07, 0.14, 0.06}, "large block"},
    {ObjectKind::kCup, {0.08, 0.08, 0.10}, "cup"},
    {ObjectKind::kBottle, {0.066, 0.066, 0.22}, "bottle"},
    {ObjectKind::kOpenBox, {0.16, 0.24, 0.09}, "small open box"},
    {ObjectKind::kCup, {0.07, 0.07, 0.09}, "small cup"},
    {ObjectKind::kOpenBox, {0.22, 0.30, 0.12}, "open box"},
};
const char* kColours[] = {"0.8 0.1 0.1 1",    "0.1 0.7 0.15 1", "0.1 0.2 0.85 1", "0.9 0.8 0.1 1",
                          "0.92 0.92 0.92 1", "0.9 0.45 0.1 1", "0.6 0.2 0.7 1"};

// Everything a test needs from one rendered head-camera frame.
struct Frame {
  Loaded loaded;
  Eigen::Isometry3d X_WB;
  render::RgbdFrame rgbd;
  Perception perception;
};

// The base pose and the head aimed at p_BTarget (base frame).
Frame Shoot(const Scene& scene, const Eigen::Vector3d& p_BTarget, const PerceptionParams& params = {}) {
  Frame frame{Load(scene), Eigen::Isometry3d::Identity(), {}, {}};
  frame.X_WB = BasePose(*frame.loaded.model, *frame.loaded.data);
  AimHead(*frame.loaded.model, *frame.loaded.data, frame.X_WB * p_BTarget);
  render::OffscreenRenderer renderer(*frame.loaded.model);
  frame.rgbd = renderer.Render(*frame.loaded.data, render::NamedCamera{"head_camera"}, {640, 480});
  frame.perception = Perceive(frame.rgbd, frame.X_WB, params);
  return frame;
}

Eigen::Vector2d ToWorld(const Scene& scene, const Eigen::Vector2d& p_B) {
  const double c = std::cos(scene.base[2]), s = std::sin(scene.base[2]);
  return {scene.base[0] + c * p_B.x() - s * p_B.y(), scene.base[1] + s * p_B.x() + c * p_B.y()};
}

// A table whose near edge is 0.40 m in front of the base origin (the base
// is 0.67 m long), in the base's heading.
void PlaceTable(Scene& scene, double height, double length = 1.4, double width = 1.8) {
  scene.table.size = {length, width, height};
  scene.table.xy_W = ToWorld(scene, {0.40 + length / 2, 0.0});
  // Tables are axis-aligned in W; keep the base's yaw small so the table
  // still covers the row.
}

SceneObject MakeObject(const Shape& shape, const std::string& name, const Scene& scene,
                       const Eigen::Vector2d& p_B, double yaw_B, const char* rgba) {
  SceneObject object;
  object.kind = shape.kind;
  object.name = name;
  object.size = shape.size;
  object.xy_W = ToWorld(scene, p_B);
  object.yaw = yaw_B + scene.base[2];
  object.rgba = rgba;
  return object;
}

struct Stats {
  std::vector<double> values;
  void Add(double v) { values.push_back(v); }
  double Mean() const {
    double sum = 0;
    for (double v : values) sum += v;
    return values.empty() ? 0 : sum / static_cast<double>(values.size());
  }
  double Max() const { return values.empty() ? 0 : *std::max_element(values.begin(), values.end()); }
};

// 11 scenes, one row of objects each at a horizontal distance from the head
// camera between 0.40 m and 1.40 m, yaws and colours drawn from a seeded
// generator, the base at a different pose each time.
TEST(ObjectAccuracyTest, BoxesOfBlocksCupsBottlesAndOpenBoxesMatchTheSimulatorWithinCentimetreAndAHalf) {
  std::mt19937_64 rng(20150526);
  std::uniform_real_distribution<double> yaw_draw(0.0, std::numbers::pi);
  std::uniform_real_distribution<double> jitter(-0.015, 0.015);
  Stats centre, dims, yaw, distance;
  int placements = 0, shape_index = 0;
  const double rows[] = {0.40, 0.50, 0.60, 0.70, 0.80, 0.90, 1.00, 1.10, 1.20, 1.30, 1.40};
  for (std::size_t r = 0; r < std::size(rows); ++r) {
    Scene scene;
    scene.base = {0.2 * static_cast<double>(r % 3) - 0.2, 0.1 * static_cast<double>(r % 4) - 0.15,
                  0.05 * (static_cast<double>(r % 5) - 2.0)};
    // Near rows stand on a high table, so the nearest objects are ~0.6 m
    // from the camera (the camera is ~1.5 m up).
    const double table_height = rows[r] < 0.65 ? 1.0 : 0.75;
    PlaceTable(scene, table_height);
    const double camera_x = 0.05;  // head camera ahead of the base origin, torso down
    const double row_x = camera_x + rows[r];
    // Objects spread across ~70 % of the horizontal field of view.
    const double half_width = 0.70 * rows[r] * std::tan(28.5 * std::numbers::pi / 180.0);
    std::vector<Shape> shapes;
    double width_sum = 0;
    while (true) {
      const Shape& shape = kShapes[static_cast<std::size_t>(shape_index) % std::size(kShapes)];
      const double diagonal = std::hypot(shape.size.x(), shape.size.y());
      if (width_sum + diagonal + 0.06 * static_cast<double>(shapes.size()) > 2 * half_width + 0.1 &&
          !shapes.empty()) {
        break;
      }
      shapes.push_back(shape);
      width_sum += diagonal;
      ++shape_index;
      if (shapes.size() == 4) break;
    }
    const double gap =
        (2 * half_width - width_sum) / std::max<double>(1.0, static_cast<double>(shapes.size()) - 1);
    double y = half_width;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const double diagonal = std::hypot(shapes[i].size.x(), shapes[i].size.y());
      const double centre_y = shapes.size() == 1 ? 0.0 : y - diagonal / 2;
      y -= diagonal + gap;
      scene.objects.push_back(MakeObject(shapes[i], fmt::format("object_{}_{}", r, i), scene,
                                         {row_x + jitter(rng), centre_y + jitter(rng)}, yaw_draw(rng),
                                         kColours[(r + i) % std::size(kColours)]));
      scene.objects.back().bottom_z = table_height;
    }
    const Frame frame = Shoot(scene, {row_x, 0.0, table_height});
    if (std::getenv("PERCEPTION_DEBUG")) {
      render::WritePng(frame.rgbd.rgb, fmt::format("/tmp/perc/row_{}.png", r));
      for (const auto& o : frame.perception.objects) {
        std::printf(
            "row %zu: dims %.3f %.3f %.3f at %.3f %.3f %.3f cut %d occ %d sup %d px %d box %d %d %d %d\n", r,
            o.dims[0], o.dims[1], o.dims[2], o.X_BL.translation().x(), o.X_BL.translation().y(),
            o.X_BL.translation().z(), o.cut_by_border, o.occluded, o.on_support, o.pixel_count,
            o.image_box[0], o.image_box[1], o.image_box[2], o.image_box[3]);
      }
    }
    ASSERT_EQ(frame.perception.status, PerceptionStatus::kOk) << frame.perception.message;
    const std::vector<TrueObject> truth = TrueObjects(scene, frame.loaded);
    const Comparison comparison = Compare(truth, frame.perception.objects);
    EXPECT_THAT(comparison.missed, IsEmpty()) << "row " << rows[r];
    EXPECT_THAT(comparison.phantoms, IsEmpty()) << "row " << rows[r];
    for (const ObjectError& e : comparison.errors) {
      const std::size_t index = static_cast<std::size_t>(&e - comparison.errors.data());
      SCOPED_TRACE(fmt::format("{} ({}) at {:.2f} m", e.name, shapes[index].label, e.distance));
      EXPECT_LT(e.centre, kCentreTolerance);
      EXPECT_LT(e.dims, kDimsTolerance);
      if (!e.symmetric) {
        EXPECT_LT(e.yaw_deg, kYawToleranceDeg);
      }
      centre.Add(e.centre);
      dims.Add(e.dims);
      if (!e.symmetric) yaw.Add(e.yaw_deg);
      distance.Add(e.distance);
      ++placements;
    }
    for (const PerceivedObject& object : frame.perception.objects) {
      EXPECT_TRUE(object.complete()) << "row " << rows[r];
    }
  }
  EXPECT_GE(placements, 30);
  EXPECT_LT(*std::min_element(distance.values.begin(), distance.values.end()), 0.70);
  EXPECT_GT(distance.Max(), 1.45);
  std::printf(
      "object accuracy over %d placements, %.2f-%.2f m from the camera: centre error mean %.1f mm max %.1f "
      "mm; "
      "dims error mean %.1f mm max %.1f mm; yaw error (non-symmetric, %zu) mean %.2f deg max %.2f deg\n",
      placements, *std::min_element(distance.values.begin(), distance.values.end()), distance.Max(),
      1000 * centre.Mean(), 1000 * centre.Max(), 1000 * dims.Mean(), 1000 * dims.Max(), yaw.values.size(),
      yaw.Mean(), yaw.Max());
}

}  // namespace
}  // namespace roboflow::perception::testing
