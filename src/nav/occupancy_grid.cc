#include "roboflow/nav/occupancy_grid.h"

#include <algorithm>
#include <cmath>

namespace roboflow::nav {

Cell GridSpec::CellOf(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor((p.x() - origin_x) / resolution)),
          static_cast<int>(std::floor((p.y() - origin_y) / resolution))};
}

Eigen::Vector2d GridSpec::CellCentre(const Cell& cell) const {
  return {origin_x + (cell.ix + 0.5) * resolution, origin_y + (cell.iy + 0.5) * resolution};
}

int OccupancyGrid::OccupiedCount() const {
  return static_cast<int>(std::count_if(cells_.begin(), cells_.end(), [](std::uint8_t c) { return c != 0; }));
}

std::vector<Cell> OccupancyGrid::OccupiedCells() const {
  std::vector<Cell> occupied;
  for (int i = 0; i < spec_.size(); ++i) {
    if (cells_[i] != 0) occupied.push_back(spec_.CellAt(i));
  }
  return occupied;
}

}  // namespace roboflow::nav
