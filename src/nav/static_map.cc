#include "roboflow/nav/static_map.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "roboflow/nav/robot_base.h"

namespace roboflow::nav {
namespace {

// Round shapes are bounded by regular polygons circumscribed about them.
constexpr int kRoundSides = 16;
// Cells are shrunk by this much before the overlap test so that a shape whose
// edge lies exactly on a cell boundary does not mark the neighbouring cell.
constexpr double kCellShrink = 1e-7;

std::string GeomLabel(const mjModel* model, int geom) {
  if (const char* name = mj_id2name(model, mjOBJ_GEOM, geom); name != nullptr && name[0] != '\0') {
    return fmt::format("geom '{}'", name);
  }
  const int body = model->geom_bodyid[geom];
  const char* body_name = mj_id2name(model, mjOBJ_BODY, body);
  return fmt::format("geom #{} of body '{}'", geom, body_name != nullptr ? body_name : "world");
}

void AddHorizontalPolygon(std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& centre,
                          double radius) {
  const double r = radius / std::cos(M_PI / kRoundSides);
  for (int i = 0; i < kRoundSides; ++i) {
    const double a = 2.0 * M_PI * i / kRoundSides;
    points.emplace_back(centre + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0));
  }
  points.emplace_back(centre + Eigen::Vector3d(0, 0, radius));
  points.emplace_back(centre - Eigen::Vector3d(0, 0, radius));
}

}  // namespace

std::vector<Eigen::Vector3d> GeomBoundPoints(const mjModel* model, const mjData* data, int geom) {
  const Eigen::Vector3d p_WG(data->geom_xpos[3 * geom], data->geom_xpos[3 * geom + 1],
                             data->geom_xpos[3 * geom + 2]);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WG(data->geom_xmat + 9 * geom);
  const mjtNum* size = model->geom_size + 3 * geom;
  std::vector<Eigen::Vector3d> points;
  auto corners = [&](double hx, double hy, double hz) {
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d p_G((i & 1) ? hx : -hx, (i & 2) ? hy : -hy, (i & 4) ? hz : -hz);
      points.emplace_back(p_WG + R_WG * p_G);
    }
  };
  switch (model->geom_type[geom]) {
    case mjGEOM_BOX:
      corners(size[0], size[1], size[2]);
      break;
    case mjGEOM_ELLIPSOID:
      corners(size[0], size[1], size[2]);
      break;
    case mjGEOM_SPHERE:
      AddHorizontalPolygon(points, p_WG, size[0]);
      break;
    case mjGEOM_CAPSULE: {
      const Eigen::Vector3d half = R_WG.col(2) * size[1];
      AddHorizontalPolygon(points, p_WG + half, size[0]);
      AddHorizontalPolygon(points, p_WG - half, size[0]);
      break;
    }
    case mjGEOM_CYLINDER: {
      const double r = size[0] / std::cos(M_PI / kRoundSides);
      for (int end = -1; end <= 1; end += 2) {
        const Eigen::Vector3d centre = p_WG + R_WG.col(2) * (end * size[1]);
        for (int i = 0; i < kRoundSides; ++i) {
          const double a = 2.0 * M_PI * i / kRoundSides;
          points.emplace_back(centre + r * (std::cos(a) * R_WG.col(0) + std::sin(a) * R_WG.col(1)));
        }
      }
      break;
    }
    case mjGEOM_MESH: {
      const int mesh = model->geom_dataid[geom];
      const float* vertices = model->mesh_vert + 3 * model->mesh_vertadr[mesh];
      for (int i = 0; i < model->mesh_vertnum[mesh]; ++i) {
        const Eigen::Vector3d p_G(vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]);
        points.emplace_back(p_WG + R_WG * p_G);
      }
      break;
    }
    default:
      throw NavConfigError(fmt::format(
          "{} has a type the navigation map cannot project (plane or height field)", GeomLabel(model, geom)));
  }
  return points;
}

StaticMap BuildStaticMap(const mjModel* model, const mjData* data, const std::vector<bool>& robot_body,
                         const StaticMapOptions& options) {
  if (!(options.resolution > 0.0)) {
    throw NavConfigError(fmt::format("map resolution must be positive, got {}", options.resolution));
  }
  if (static_cast<int>(robot_body.size()) != model->nbody) {
    throw NavConfigError("the robot body mask does not match the model's bodies");
  }
  const int nbody = model->nbody;
  std::vector<bool> excluded(static_cast<size_t>(nbody), false);
  for (const std::string& name : options.exclude_bodies) {
    const int body = mj_name2id(model, mjOBJ_BODY, name.c_str());
    if (body <= 0) throw NavConfigError(fmt::format("excluded body '{}' is not in the model", name));
    excluded[body] = true;
  }
  // Classify bodies top-down (MuJoCo lists parents before children).
  std::vector<bool> movable(static_cast<size_t>(nbody), false);
  std::vector<bool> articulated(static_cast<size_t>(nbody), false);
  for (int body = 1; body < nbody; ++body) {
    const int parent = model->body_parentid[body];
    bool free_joint = false;
    for (int j = 0; j < model->body_jntnum[body]; ++j) {
      if (model->jnt_type[model->body_jntadr[body] + j] == mjJNT_FREE) free_joint = true;
    }
    movable[body] = movable[parent] || free_joint || model->body_mocapid[body] >= 0;
    articulated[body] = articulated[parent] || model->body_jntnum[body] > 0;
    excluded[body] = excluded[body] || excluded[parent];
  }

  std::vector<StaticObstacle> obstacles;
  for (int geom = 0; geom < model->ngeom; ++geom) {
    const int body = model->geom_bodyid[geom];
    if (robot_body[body] || movable[body] || excluded[body]) continue;
    if (articulated[body] && !options.include_articulated) continue;
    if (model->geom_contype[geom] == 0 && model->geom_conaffinity[geom] == 0) continue;
    const int type = model->geom_type[geom];
    if (type == mjGEOM_PLANE) {
      const mjtNum* R = data->geom_xmat + 9 * geom;
      const bool horizontal = std::abs(R[8]) > 1.0 - 1e-9;
      if (horizontal && data->geom_xpos[3 * geom + 2] <= options.floor_clearance) continue;
      throw NavConfigError(fmt::format(
          "{} is a plane that is not the floor (a horizontal plane at most {} m high); the navigation map "
          "cannot project it",
          GeomLabel(model, geom), options.floor_clearance));
    }
    const std::vector<Eigen::Vector3d> points = GeomBoundPoints(model, data, geom);
    StaticObstacle obstacle;
    obstacle.geom = geom;
    obstacle.name = GeomLabel(model, geom);
    obstacle.z_min = mjMAXVAL;
    obstacle.z_max = -mjMAXVAL;
    std::vector<Eigen::Vector2d> projected;
    projected.reserve(points.size());
    for (const auto& p : points) {
      obstacle.z_min = std::min(obstacle.z_min, p.z());
      obstacle.z_max = std::max(obstacle.z_max, p.z());
      projected.emplace_back(p.x(), p.y());
    }
    if (obstacle.z_max < options.floor_clearance || obstacle.z_min > options.robot_height) continue;
    obstacle.shape = ConvexHull(std::move(projected));
    obstacles.push_back(std::move(obstacle));
  }

  Eigen::AlignedBox2d bounds;
  if (options.bounds) {
    bounds = *options.bounds;
    if (bounds.isEmpty() || bounds.sizes().minCoeff() <= 0.0) {
      throw NavConfigError("map bounds must have positive width and height");
    }
  } else {
    for (const auto& obstacle : obstacles) bounds.extend(obstacle.shape.Bounds());
    for (int body = 1; body < nbody; ++body) {
      if (robot_body[body]) bounds.extend(Eigen::Vector2d(data->xpos[3 * body], data->xpos[3 * body + 1]));
    }
    for (const Eigen::Vector2d& point : options.cover) bounds.extend(point);
    if (bounds.isEmpty()) bounds.extend(Eigen::Vector2d::Zero());
    bounds.min().array() -= options.padding;
    bounds.max().array() += options.padding;
  }
  const double res = options.resolution;
  GridSpec spec;
  spec.resolution = res;
  spec.origin_x = std::floor(bounds.min().x() / res + 1e-9) * res;
  spec.origin_y = std::floor(bounds.min().y() / res + 1e-9) * res;
  spec.width = std::max(1, static_cast<int>(std::ceil((bounds.max().x() - spec.origin_x) / res - 1e-9)));
  spec.height = std::max(1, static_cast<int>(std::ceil((bounds.max().y() - spec.origin_y) / res - 1e-9)));
  StaticMap map = MakeStaticMap(spec, std::move(obstacles));
  map.robot_body = robot_body;
  return map;
}

StaticMap MakeStaticMap(const GridSpec& spec, std::vector<StaticObstacle> obstacles) {
  if (!(spec.resolution > 0.0) || spec.width <= 0 || spec.height <= 0) {
    throw NavConfigError("a map needs a positive resolution, width and height");
  }
  StaticMap map;
  map.obstacles = std::move(obstacles);
  map.grid = OccupancyGrid(spec);
  const double res = spec.resolution;
  for (const auto& obstacle : map.obstacles) {
    const Eigen::AlignedBox2d box = obstacle.shape.Bounds();
    const Cell lo = spec.CellOf(box.min());
    const Cell hi = spec.CellOf(box.max());
    for (int iy = std::max(0, lo.iy); iy <= std::min(spec.height - 1, hi.iy); ++iy) {
      for (int ix = std::max(0, lo.ix); ix <= std::min(spec.width - 1, hi.ix); ++ix) {
        const double x0 = spec.origin_x + ix * res;
        const double y0 = spec.origin_y + iy * res;
        const ConvexPolygon cell = AxisAlignedBox(x0 + kCellShrink, y0 + kCellShrink, x0 + res - kCellShrink,
                                                  y0 + res - kCellShrink);
        if (ConvexDistance(cell, obstacle.shape) == 0.0) map.grid.Set({ix, iy}, 1);
      }
    }
  }
  return map;
}

}  // namespace roboflow::nav
