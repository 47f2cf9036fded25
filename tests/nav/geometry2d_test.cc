#include "roboflow/nav/geometry2d.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace roboflow::nav {
namespace {

TEST(WrapAngleTest, WrapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.0), 0.0);
  EXPECT_NEAR(WrapAngle(3.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(2.0 * M_PI + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(UnwrapNear(0.1, 4.0 * M_PI), 4.0 * M_PI + 0.1, 1e-12);
  EXPECT_NEAR(UnwrapNear(-3.0, 3.0), 2.0 * M_PI - 3.0, 1e-12);
}

TEST(ConvexHullTest, DropsInteriorAndCollinearPointsCounterClockwise) {
  const ConvexPolygon hull =
      ConvexHull({{0, 0}, {1, 0}, {0.5, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.2, 0.7}, {1, 1}});
  ASSERT_EQ(hull.vertices.size(), 4u);
  double area = 0.0;
  for (size_t i = 0; i < hull.vertices.size(); ++i) {
    const auto& a = hull.vertices[i];
    const auto& b = hull.vertices[(i + 1) % hull.vertices.size()];
    area += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(0.5 * area, 1.0, 1e-12);  // positive: counter-clockwise
}

TEST(ConvexDistanceTest, GapOverlapAndRotation) {
  const ConvexPolygon a = AxisAlignedBox(0, 0, 1, 1);
  EXPECT_DOUBLE_EQ(ConvexDistance(a, AxisAlignedBox(1.5, 0, 2, 1)), 0.5);
  EXPECT_DOUBLE_EQ(ConvexDistance(a, AxisAlignedBox(0.5, 0.5, 2, 2)), 0.0);
  EXPECT_DOUBLE_EQ(ConvexDistance(a, AxisAlignedBox(2, 2, 3, 3)), std::sqrt(2.0));
  // A diamond whose left tip is 0.25 right of the square.
  const ConvexPolygon diamond{{{1.25, 0.5}, {1.75, 0.0}, {2.25, 0.5}, {1.75, 1.0}}};
  EXPECT_NEAR(ConvexDistance(a, diamond), 0.25, 1e-12);
  // A point inside and outside.
  EXPECT_DOUBLE_EQ(ConvexDistance(a, ConvexPolygon{{{0.5, 0.5}}}), 0.0);
  EXPECT_DOUBLE_EQ(ConvexDistance(a, ConvexPolygon{{{0.5, 1.5}}}), 0.5);
}

// The fast test agrees with the exact distance on random rectangles.
TEST(ConvexDistanceTest, SeparatedAgreesWithTheDistance) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Footprint box{-0.3, 0.3, -0.2, 0.2};
  int near = 0;
  for (int i = 0; i < 2000; ++i) {
    const ConvexPolygon a = box.At({u(rng), u(rng), 3.0 * u(rng)});
    const ConvexPolygon b = box.At({u(rng) + 0.5, u(rng), 3.0 * u(rng)});
    const double margin = 0.1 * (u(rng) + 1.0);
    const double distance = ConvexDistance(a, b);
    EXPECT_EQ(Separated(a, b, margin), !(distance < margin)) << i;
    near += distance > 0.0 && distance < margin;
  }
  EXPECT_GT(near, 20);  // the exact fallback was exercised
}

TEST(FootprintTest, Pr2SquareRadiiAndPlacement) {
  const Footprint pr2;
  EXPECT_DOUBLE_EQ(pr2.InscribedRadius(), 0.334);
  EXPECT_NEAR(pr2.CircumscribedRadius(), 0.334 * std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(pr2.SymmetryPeriod(), M_PI / 2.0);
  EXPECT_DOUBLE_EQ((Footprint{-0.5, 0.5, -0.3, 0.3}.SymmetryPeriod()), M_PI);
  EXPECT_DOUBLE_EQ((Footprint{-0.2, 0.5, -0.3, 0.3}.SymmetryPeriod()), 2.0 * M_PI);
  const ConvexPolygon turned = pr2.At({1.0, 2.0, M_PI / 4.0});
  const Eigen::AlignedBox2d box = turned.Bounds();
  EXPECT_NEAR(box.max().x(), 1.0 + pr2.CircumscribedRadius(), 1e-12);
  EXPECT_NEAR(box.min().y(), 2.0 - pr2.CircumscribedRadius(), 1e-12);
}

}  // namespace
}  // namespace roboflow::nav
