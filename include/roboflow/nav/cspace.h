#pragma once

#include <cstdint>
#include <vector>

#include "roboflow/nav/geometry2d.h"
#include "roboflow/nav/occupancy_grid.h"

namespace roboflow::nav {

struct CSpaceOptions {
  // Headings the planner distinguishes, evenly spaced over a full turn; a
  // multiple of 4 so that a square footprint's layers repeat exactly.
  int yaw_buckets = 64;
  // Distance the footprint keeps from every occupied cell.
  double clearance = 0.05;
};

// The planar configuration space (x, y, heading bucket) of a rectangular
// footprint over an occupancy grid: the grid dilated by the footprint turned
// to each bucket's heading. A state counts as free when the footprint, placed
// at the cell centre with any heading inside the bucket and inflated by the
// clearance plus half a cell diagonal, overlaps no occupied cell. The half
// diagonal makes every straight move between neighbouring free states free
// all along (an intermediate footprint lies within half a step of one of the
// two end footprints), so grid paths are collision-free as driven, not only
// at their vertices.
class ConfigurationSpace {
 public:
  ConfigurationSpace(const GridSpec& spec, const Footprint& footprint, const CSpaceOptions& options = {});

  // Recomputes every layer from `occupied` (same spec as the constructor's).
  void Rebuild(const OccupancyGrid& occupied);

  bool Free(const Cell& cell, int bucket) const {
    return spec_.Contains(cell) && layers_[bucket % distinct_][spec_.Index(cell)] == 0;
  }
  // Free for at least one heading: the relaxation the planner's heuristic uses.
  bool FreeForSomeHeading(const Cell& cell) const {
    return spec_.Contains(cell) && some_heading_free_[spec_.Index(cell)] != 0;
  }

  int buckets() const { return buckets_; }
  double bucket_width() const { return bucket_width_; }
  double BucketYaw(int bucket) const { return bucket * bucket_width_; }
  // The bucket whose heading is nearest `yaw`.
  int BucketOf(double yaw) const;
  const GridSpec& spec() const { return spec_; }
  const Footprint& footprint() const { return footprint_; }
  double clearance() const { return clearance_; }
  // Number of cells of the kernel of `bucket` (tests and docs).
  int KernelSize(int bucket) const;

 private:
  GridSpec spec_;
  Footprint footprint_;
  double clearance_;
  int buckets_;
  int distinct_;  // layers that differ: buckets over the footprint's symmetry period
  double bucket_width_;
  int kernel_radius_;
  std::vector<std::vector<std::uint8_t>> kernels_;  // (2r+1)^2, row = dy, column = dx
  std::vector<std::vector<std::uint8_t>> layers_;   // per distinct bucket, 1 = blocked
  std::vector<std::uint8_t> some_heading_free_;
};

}  // namespace roboflow::nav
