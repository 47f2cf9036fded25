#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "roboflow/nav/collision.h"
#include "roboflow/nav/cspace.h"
#include "roboflow/nav/geometry2d.h"

namespace roboflow::nav {

struct PlannerOptions {
  // Edge costs are travel times at these speeds, so turning on the spot and
  // driving are weighed the way the follower will execute them.
  double max_speed = 1.0;     // m/s
  double max_yaw_rate = 2.0;  // rad/s
  // Near the start and the goal the path may come this close to obstacles
  // (the configuration space keeps its full clearance elsewhere).
  double approach_clearance = 0.01;
  double approach_radius = 0.3;
  // Grid states within this many heading buckets of the start / goal heading
  // may serve as the first / last state of the grid path.
  int approach_buckets = 2;
  // Extra cost per heading change, as a fraction of the turn's time: keeps
  // the heading from wandering where turning while driving would be free.
  double rotation_penalty = 0.1;
  // Weighted A*: f = g + w h. Above 1 the search trades optimality (within a
  // factor w of the best time) for far fewer expansions on the heading
  // plateau; the shortcut pass straightens what it gives up.
  double heuristic_weight = 1.5;
  int max_expansions = 4'000'000;
};

// Poses in order; yaw is unwrapped (continuous), so consecutive waypoints say
// which way and how far the base turns between them.
struct Path {
  std::vector<Pose2d> waypoints;

  double Length() const;  // translation only, m
  bool empty() const { return waypoints.empty(); }
};

enum class PlanStatus { kFound, kNoPath };

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::string reason;    // why there is no path; empty when found
  Path path;             // smoothed: what the follower drives
  Path grid_path;        // before smoothing
  MarginPolicy margins;  // the clearances the path was checked with
  // The first segment leaves a start pose closer to an obstacle than the
  // margins allow (CollisionChecker::EscapeFree checked it, not SegmentFree).
  bool escapes_start = false;
  std::int64_t expansions = 0;
};

// Global planner: A* over (cell, heading bucket) of a ConfigurationSpace,
// 8-connected moves that may turn by one bucket, plus turning on the spot;
// cost = time. Heuristic: the larger of a 2-D Dijkstra distance to the goal
// over cells free for some heading (divided by max_speed) and the remaining
// turn (divided by max_yaw_rate), admissible because both relax the problem.
// Start and goal are continuous poses joined to nearby grid states by
// straight segments checked exactly. The grid path is then shortcut: each
// waypoint is joined to the furthest later one the exact checker accepts.
// Deterministic: ties break on state index. Keeps its search buffers between
// calls (replanning reuses them).
class Planner {
 public:
  explicit Planner(PlannerOptions options = {});

  PlanResult Plan(const ConfigurationSpace& cspace, const CollisionChecker& checker, const Pose2d& start,
                  const Pose2d& goal);

  const PlannerOptions& options() const { return options_; }

 private:
  double MoveTime(double distance, double turn) const;
  std::vector<Pose2d> Shortcut(const std::vector<Pose2d>& raw, const CollisionChecker& checker,
                               const MarginPolicy& margins) const;

  struct FreeDeleter {
    void operator()(void* memory) const;
  };
  PlannerOptions options_;
  // One entry per state (cells x buckets, millions). A search touches few of
  // them, so they are not initialised: g and parent are only read for states
  // whose stamp says this generation has seen them, and the stamps come from
  // calloc, whose zero pages the system maps lazily (a vector would write
  // every byte up front, which costs more than a whole search).
  std::unique_ptr<float[], FreeDeleter> g_;
  std::unique_ptr<std::int32_t[], FreeDeleter> parent_;
  std::unique_ptr<std::uint32_t[], FreeDeleter> stamp_;  // 2 * generation: seen, + 1: closed
  int num_states_ = 0;
  std::uint32_t generation_ = 0;
  std::vector<float> heuristic_;  // per cell, metres
};

}  // namespace roboflow::nav
