#pragma once

#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Geometry>

#include "roboflow/nav/geometry2d.h"
#include "roboflow/nav/occupancy_grid.h"

namespace roboflow::nav {

struct StaticMapOptions {
  double resolution = 0.05;  // m per cell
  // Geometry entirely below this height (rugs, the floor's own thickness) or
  // entirely above `robot_height` (a lamp, a high shelf) cannot touch the
  // robot and is left out.
  double floor_clearance = 0.02;
  double robot_height = 1.7;  // PR2 head top at full torso lift is 1.657 m
  // Map extent: `bounds` when given, else the static geometry and the robot
  // padded by `padding` on every side.
  std::optional<Eigen::AlignedBox2d> bounds;
  double padding = 1.0;
  // Points the map must cover too (without `bounds`), padded like the rest:
  // navigation goals in open space, away from all geometry.
  std::vector<Eigen::Vector2d> cover;
  // Bodies with joints that are not free (drawers, doors) at their current
  // configuration: furniture the robot must avoid too.
  bool include_articulated = true;
  // Bodies (and their subtrees) that never count as static, e.g. obstacles
  // parked off-stage until an event moves them in.
  std::vector<std::string> exclude_bodies;
};

// One static geom projected onto the floor.
struct StaticObstacle {
  ConvexPolygon shape;  // in M; contains the geom's projection
  int geom = -1;
  std::string name;  // "geom 'table_top'" or "geom #12 of body 'table'"
  double z_min = 0.0;
  double z_max = 0.0;
};

// What the robot knows about the world before it senses anything: the
// furniture and walls, as exact convex shapes and as a rasterised grid in
// which a cell is occupied when any shape overlaps its interior.
struct StaticMap {
  OccupancyGrid grid;
  std::vector<StaticObstacle> obstacles;
  std::vector<bool> robot_body;  // the robot bodies the map left out
};

// Builds the static map from geoms of bodies welded to the world (plus
// articulated furniture when enabled). Left out: the floor plane, visual-only
// geoms (contype = conaffinity = 0), the robot's bodies, free and mocap bodies
// and their subtrees, and geometry outside the height band. `data` must hold
// kinematics (mj_forward). Throws NavConfigError for geoms it cannot map (a
// plane other than the floor, a height field) and bad options.
StaticMap BuildStaticMap(const mjModel* model, const mjData* data, const std::vector<bool>& robot_body,
                         const StaticMapOptions& options = {});

// A static map over `spec` from given shapes (tests, benchmarks, maps that
// do not come from a model): each cell whose interior any shape overlaps is
// occupied.
StaticMap MakeStaticMap(const GridSpec& spec, std::vector<StaticObstacle> obstacles);

// A conservative 3-D point set whose convex hull contains geom `geom` at its
// pose in `data` (box corners, circumscribed polygons for round shapes, mesh
// vertices). Exposed for tests.
std::vector<Eigen::Vector3d> GeomBoundPoints(const mjModel* model, const mjData* data, int geom);

}  // namespace roboflow::nav
