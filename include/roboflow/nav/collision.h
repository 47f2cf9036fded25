#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "roboflow/nav/geometry2d.h"
#include "roboflow/nav/occupancy_grid.h"
#include "roboflow/nav/static_map.h"

namespace roboflow::nav {

// How far the footprint must stay from obstacles along a path: `clearance` in
// general, smaller approach margins within `approach_radius` of the path's
// start and goal, so the robot can leave from and arrive at poses close to
// furniture (a table it works at) while keeping its full clearance in between.
struct MarginPolicy {
  double clearance = 0.05;
  double start_approach = 0.01;
  double goal_approach = 0.01;
  double approach_radius = 0.0;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();

  double At(const Eigen::Vector2d& p) const {
    if ((p - goal).norm() < approach_radius) return std::min(goal_approach, clearance);
    if ((p - start).norm() < approach_radius) return std::min(start_approach, clearance);
    return clearance;
  }
  double Max() const { return std::max({clearance, start_approach, goal_approach}); }
  static MarginPolicy Uniform(double margin) { return {margin, margin, margin, 0.0, {}, {}}; }
};

// Exact footprint checks against the static map's convex shapes and the cells
// of a local obstacle layer (what the laser saw that the map does not have).
// The footprint must also stay inside the map. Holds references: the map and
// the layer must outlive the checker.
class CollisionChecker {
 public:
  CollisionChecker(const StaticMap& map, const Footprint& footprint, const OccupancyGrid* local = nullptr);

  // The footprint at X_MB keeps at least `margin` from every obstacle.
  bool PoseFree(const Pose2d& X_MB, double margin) const;
  // The straight move from a to b (position and yaw interpolated linearly,
  // yaw taken as given, not wrapped) keeps the margin the policy asks for at
  // every point: poses are sampled so that no footprint point moves more than
  // `kSampleStep` between samples, and each sample is checked with half a
  // step more margin.
  bool SegmentFree(const Pose2d& a, const Pose2d& b, const MarginPolicy& margins) const;
  // Leaving a start pose closer to an obstacle than any margin allows (the
  // base stopped against a cart the laser saw): the straight move from a to
  // b never comes closer to anything than the footprint is at a (sampled
  // every kEscapeStep, so it may dip by at most half a step between
  // samples), stays inside the map, and once it has the margin the policy
  // asks for it keeps it. Needs a clearance above zero at a.
  bool EscapeFree(const Pose2d& a, const Pose2d& b, const MarginPolicy& margins) const;
  // Only the local layer (new laser obstacles), for checking a path that was
  // already checked against the static map.
  bool SegmentFreeOfLocal(const Pose2d& a, const Pose2d& b, const MarginPolicy& margins) const;
  // Smallest distance from the footprint at X_MB to any obstacle (infinity
  // when there is none), and what that obstacle is.
  double Clearance(const Pose2d& X_MB, std::string* nearest = nullptr) const;

  // The footprint at X_MB lies within the map (outside counts as occupied).
  bool FootprintInsideMap(const Pose2d& X_MB) const { return InsideMap(footprint_.At(X_MB), 0.0); }

  // Call after the local layer changed (the checker caches whether it is empty).
  void LocalChanged();

  const Footprint& footprint() const { return footprint_; }
  const StaticMap& map() const { return *map_; }

  static constexpr double kSampleStep = 0.01;
  static constexpr double kEscapeStep = 0.002;

 private:
  bool Free(const ConvexPolygon& shape, double margin, const std::vector<int>& candidates, bool with_static,
            bool with_local) const;
  bool Segment(const Pose2d& a, const Pose2d& b, const MarginPolicy& margins, bool with_static) const;
  bool InsideMap(const ConvexPolygon& shape, double margin) const;

  const StaticMap* map_;
  Footprint footprint_;
  const OccupancyGrid* local_;
  bool local_nonempty_ = false;
  std::vector<Eigen::Vector2d> centres_;  // bounding circles of the static shapes
  std::vector<double> radii_;
};

}  // namespace roboflow::nav
