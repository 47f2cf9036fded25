#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace roboflow::nav {

// Integer cell coordinates: ix along map x, iy along map y.
struct Cell {
  int ix = 0;
  int iy = 0;
  bool operator==(const Cell&) const = default;
};

// A regular grid over the floor. Cell (ix, iy) covers
// [origin_x + ix * resolution, origin_x + (ix + 1) * resolution) in x, the
// same in y.
struct GridSpec {
  double origin_x = 0.0;
  double origin_y = 0.0;
  double resolution = 0.05;
  int width = 0;   // cells along x
  int height = 0;  // cells along y

  bool Contains(const Cell& cell) const {
    return cell.ix >= 0 && cell.iy >= 0 && cell.ix < width && cell.iy < height;
  }
  int Index(const Cell& cell) const { return cell.iy * width + cell.ix; }
  Cell CellAt(int index) const { return {index % width, index / width}; }
  // The cell containing map point p (may lie outside the grid).
  Cell CellOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d CellCentre(const Cell& cell) const;
  int size() const { return width * height; }
};

// One byte per cell; 0 is free.
class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  explicit OccupancyGrid(GridSpec spec) : spec_(spec), cells_(static_cast<size_t>(spec.size()), 0) {}

  const GridSpec& spec() const { return spec_; }
  // Cells outside the grid count as occupied: the planner never leaves the map.
  bool Occupied(const Cell& cell) const { return !spec_.Contains(cell) || cells_[spec_.Index(cell)] != 0; }
  void Set(const Cell& cell, std::uint8_t value) { cells_[spec_.Index(cell)] = value; }
  std::uint8_t At(const Cell& cell) const { return cells_[spec_.Index(cell)]; }
  int OccupiedCount() const;
  // The occupied cells in index order (iy * width + ix).
  std::vector<Cell> OccupiedCells() const;

  std::vector<std::uint8_t>& cells() { return cells_; }
  const std::vector<std::uint8_t>& cells() const { return cells_; }

 private:
  GridSpec spec_;
  std::vector<std::uint8_t> cells_;
};

}  // namespace roboflow::nav
