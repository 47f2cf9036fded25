#include "roboflow/nav/local_layer.h"

#include <algorithm>
#include <cmath>

namespace roboflow::nav {

LocalObstacleLayer::LocalObstacleLayer(const StaticMap& map, LocalLayerOptions options)
    : map_(&map), options_(options), grid_(map.grid.spec()) {}

void LocalObstacleLayer::Clear() {
  std::fill(grid_.cells().begin(), grid_.cells().end(), 0);
  marked_ = 0;
}

bool LocalObstacleLayer::Explained(const Cell& cell) const {
  const int r = options_.explain_cells;
  const GridSpec& spec = map_->grid.spec();
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const Cell c{cell.ix + dx, cell.iy + dy};
      if (spec.Contains(c) && map_->grid.At(c) != 0) return true;
    }
  }
  return false;
}

int LocalObstacleLayer::Integrate(const LaserScan& scan) {
  const GridSpec& spec = grid_.spec();
  const int n = static_cast<int>(scan.ranges.size());
  const Eigen::Vector2d origin = scan.p_WS.head<2>();

  if (options_.clear_free_space && marked_ > 0) {
    // Walk each beam in half-cell steps and clear marked cells it crossed.
    const double step = 0.5 * spec.resolution;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d dir3 = scan.Direction(i);
      const double horizontal = dir3.head<2>().norm();
      if (horizontal < 1e-9) continue;
      const Eigen::Vector2d dir = dir3.head<2>() / horizontal;
      const double reach = (scan.Valid(i) ? scan.ranges[i] : 0.0) * horizontal;
      const double stop = reach - options_.keep_cells * spec.resolution;
      for (double s = 0.0; s < stop; s += step) {
        const Cell cell = spec.CellOf(origin + s * dir);
        if (!spec.Contains(cell)) break;
        if (grid_.At(cell) != 0) {
          grid_.Set(cell, 0);
          --marked_;
        }
      }
    }
  }

  int added = 0;
  for (int i = 0; i < n; ++i) {
    if (!scan.Valid(i)) continue;
    const Eigen::Vector3d hit = scan.HitPoint(i);
    const Cell cell = spec.CellOf(hit.head<2>());
    if (!spec.Contains(cell) || grid_.At(cell) != 0 || Explained(cell)) continue;
    grid_.Set(cell, 1);
    ++marked_;
    ++added;
  }
  return added;
}

}  // namespace roboflow::nav
