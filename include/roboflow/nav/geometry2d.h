#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

// Planar geometry for the navigation stack. Everything lives in the map frame
// M, which is the MuJoCo world frame W projected onto the floor (x, y; yaw
// about +z).
namespace roboflow::nav {

// A planar pose: position (m) and heading (rad) of a frame in the map.
struct Pose2d {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Eigen::Vector2d position() const { return {x, y}; }
};

// "(x, y, yaw)" with millimetre / milliradian precision, for messages.
std::string Describe(const Pose2d& pose);

// Wraps an angle into (-pi, pi].
double WrapAngle(double angle);
// The angle `angle` shifted by a whole number of turns to lie within pi of
// `reference`: keeps a yaw sequence continuous.
double UnwrapNear(double angle, double reference);

// A convex polygon, vertices counter-clockwise, no repeated closing vertex.
// Also stands for degenerate hulls (one or two points).
struct ConvexPolygon {
  std::vector<Eigen::Vector2d> vertices;

  // Centre and radius of a circle that contains the polygon (cheap rejection).
  Eigen::Vector2d BoundCentre() const;
  double BoundRadius(const Eigen::Vector2d& centre) const;
  Eigen::AlignedBox2d Bounds() const;
};

// Convex hull of a point set (Andrew's monotone chain), counter-clockwise.
ConvexPolygon ConvexHull(std::vector<Eigen::Vector2d> points);

// The axis-aligned square [x0, x1] x [y0, y1] as a polygon.
ConvexPolygon AxisAlignedBox(double x0, double y0, double x1, double y1);

// Euclidean distance between two convex polygons; 0 when they overlap or
// touch. Exact: separating-axis overlap test, else the closest vertex-edge pair.
double ConvexDistance(const ConvexPolygon& a, const ConvexPolygon& b);

// Whether the two convex polygons are at least `margin` apart, i.e.
// !(ConvexDistance(a, b) < margin), answered from the separating axes alone
// when they settle it (the usual case for far-apart shapes).
bool Separated(const ConvexPolygon& a, const ConvexPolygon& b, double margin);

// The rectangle a robot base covers on the floor, in its own base frame B
// (x forward, y left), e.g. the PR2's 0.668 m square centred on
// base_footprint.
struct Footprint {
  double min_x = -0.334;
  double max_x = 0.334;
  double min_y = -0.334;
  double max_y = 0.334;

  // Radius of the circle about B's origin that contains the rectangle.
  double CircumscribedRadius() const;
  // Radius of the largest circle about B's origin inside the rectangle.
  double InscribedRadius() const;
  // The rectangle placed at X_MB, in the map frame.
  ConvexPolygon At(const Pose2d& X_MB) const;
  // Smallest yaw period of the shape about B's origin: pi/2 for a centred
  // square, pi for a centred rectangle, 2 pi otherwise. Configuration-space
  // layers repeat with it.
  double SymmetryPeriod() const;
};

}  // namespace roboflow::nav
