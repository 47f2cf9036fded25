#pragma once

#include "roboflow/nav/laser.h"
#include "roboflow/nav/occupancy_grid.h"
#include "roboflow/nav/static_map.h"

namespace roboflow::nav {

struct LocalLayerOptions {
  // A return within this many cells (Chebyshev) of an occupied static cell is
  // the known furniture, not a new obstacle.
  int explain_cells = 1;
  // Beams that pass through a marked cell clear it: obstacles that moved away
  // stop blocking the robot. The last `keep_cells` cells before a return are
  // left alone (a beam grazing an obstacle's edge must not erase it).
  bool clear_free_space = true;
  int keep_cells = 2;
};

// What the laser saw that the static map does not have: a grid over the same
// cells as the static map, 1 where a return was not explained by the map.
class LocalObstacleLayer {
 public:
  explicit LocalObstacleLayer(const StaticMap& map, LocalLayerOptions options = {});

  // Adds one scan. Returns the number of cells newly marked.
  int Integrate(const LaserScan& scan);
  void Clear();

  const OccupancyGrid& grid() const { return grid_; }
  int marked() const { return marked_; }

 private:
  bool Explained(const Cell& cell) const;

  const StaticMap* map_;
  LocalLayerOptions options_;
  OccupancyGrid grid_;
  int marked_ = 0;
};

}  // namespace roboflow::nav
