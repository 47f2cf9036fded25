#include "roboflow/nav/planner.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <new>
#include <queue>

#include <fmt/format.h>

namespace roboflow::nav {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
// Straight moves tried for leaving a start that is too close to something
// (nearest grid states first: the ring of cells around it, each heading).
constexpr int kMaxEscapeTries = 48;

struct QueueEntry {
  float f;
  float h;
  std::int32_t state;
  // std::priority_queue pops the largest: order so the smallest f comes out
  // first, then the smallest h (deeper states), then the smallest index.
  bool operator<(const QueueEntry& other) const {
    if (f != other.f) return f > other.f;
    if (h != other.h) return h > other.h;
    return state > other.state;
  }
};

struct Neighbour {
  int dx;
  int dy;
  double distance;
};

int BucketDistance(int a, int b, int buckets) {
  const int d = std::abs(a - b) % buckets;
  return std::min(d, buckets - d);
}

}  // namespace

double Path::Length() const {
  double length = 0.0;
  for (size_t i = 1; i < waypoints.size(); ++i) {
    length += (waypoints[i].position() - waypoints[i - 1].position()).norm();
  }
  return length;
}

Planner::Planner(PlannerOptions options) : options_(options) {}

void Planner::FreeDeleter::operator()(void* memory) const { std::free(memory); }

double Planner::MoveTime(double distance, double turn) const {
  return std::max(distance / options_.max_speed, std::abs(turn) / options_.max_yaw_rate);
}

PlanResult Planner::Plan(const ConfigurationSpace& cspace, const CollisionChecker& checker,
                         const Pose2d& start, const Pose2d& goal_in) {
  PlanResult result;
  const GridSpec& spec = cspace.spec();
  MarginPolicy& margins = result.margins;
  margins.clearance = cspace.clearance();
  margins.goal_approach = options_.approach_clearance;
  margins.approach_radius = options_.approach_radius;
  margins.start = start.position();
  margins.goal = goal_in.position();

  auto fail = [&result](std::string reason) {
    result.status = PlanStatus::kNoPath;
    result.reason = std::move(reason);
    return result;
  };

  std::string nearest;
  const double start_clearance = checker.Clearance(start, &nearest);
  if (!checker.PoseFree(start, 0.0) || start_clearance <= 0.0) {
    return fail(fmt::format("the start pose {} collides with {}", Describe(start),
                            nearest.empty() ? "the map boundary" : nearest));
  }
  // The robot may already stand closer to something than the approach
  // clearance (it was put there, or it stopped there): leaving must not make
  // that worse, so the start region uses half of what it has.
  margins.start_approach = std::min(options_.approach_clearance, 0.5 * start_clearance);

  if (!spec.Contains(spec.CellOf(goal_in.position()))) {
    return fail(fmt::format("the goal {} is outside the map [{:.2f}, {:.2f}] x [{:.2f}, {:.2f}]",
                            Describe(goal_in), spec.origin_x, spec.origin_x + spec.width * spec.resolution,
                            spec.origin_y, spec.origin_y + spec.height * spec.resolution));
  }
  if (!checker.FootprintInsideMap(goal_in)) {
    return fail(
        fmt::format("the robot's footprint at the goal {} reaches outside the map [{:.2f}, {:.2f}] x "
                    "[{:.2f}, {:.2f}]",
                    Describe(goal_in), spec.origin_x, spec.origin_x + spec.width * spec.resolution,
                    spec.origin_y, spec.origin_y + spec.height * spec.resolution));
  }
  if (!checker.PoseFree(goal_in, margins.goal_approach)) {
    checker.Clearance(goal_in, &nearest);
    return fail(fmt::format("the goal pose {} is within {} m of {}", Describe(goal_in), margins.goal_approach,
                            nearest.empty() ? "the map boundary" : nearest));
  }
  Pose2d goal = goal_in;
  goal.yaw = UnwrapNear(goal_in.yaw, start.yaw);

  if (checker.SegmentFree(start, goal, margins)) {
    result.status = PlanStatus::kFound;
    result.grid_path.waypoints = {start, goal};
    result.path = result.grid_path;
    return result;
  }

  const int buckets = cspace.buckets();
  const double bucket_width = cspace.bucket_width();
  const int num_states = spec.size() * buckets;
  if (num_states_ != num_states || generation_ >= std::numeric_limits<std::uint32_t>::max() / 2 - 1) {
    const size_t n = static_cast<size_t>(num_states);
    g_.reset(static_cast<float*>(std::malloc(n * sizeof(float))));
    parent_.reset(static_cast<std::int32_t*>(std::malloc(n * sizeof(std::int32_t))));
    stamp_.reset(static_cast<std::uint32_t*>(std::calloc(n, sizeof(std::uint32_t))));
    if (!g_ || !parent_ || !stamp_) throw std::bad_alloc();
    num_states_ = num_states;
    generation_ = 0;
  }
  ++generation_;
  const std::uint32_t seen = 2 * generation_;
  const std::uint32_t closed = seen + 1;
  auto state_of = [&](const Cell& cell, int bucket) { return spec.Index(cell) * buckets + bucket; };
  auto pose_of = [&](int state, double yaw_near) {
    const Cell cell = spec.CellAt(state / buckets);
    const Eigen::Vector2d p = spec.CellCentre(cell);
    return Pose2d{p.x(), p.y(), UnwrapNear(cspace.BucketYaw(state % buckets), yaw_near)};
  };
  // Grid states within the approach radius of `centre`, nearest first.
  auto nearby = [&](const Pose2d& centre) {
    std::vector<std::pair<double, int>> states;
    const int reach = static_cast<int>(std::ceil(options_.approach_radius / spec.resolution));
    const Cell c0 = spec.CellOf(centre.position());
    const int b0 = cspace.BucketOf(centre.yaw);
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const Cell cell{c0.ix + dx, c0.iy + dy};
        if (!spec.Contains(cell)) continue;
        const double distance = (spec.CellCentre(cell) - centre.position()).norm();
        if (distance > options_.approach_radius) continue;
        for (int db = -options_.approach_buckets; db <= options_.approach_buckets; ++db) {
          const int bucket = ((b0 + db) % buckets + buckets) % buckets;
          if (cspace.Free(cell, bucket)) states.emplace_back(distance, state_of(cell, bucket));
        }
      }
    }
    std::sort(states.begin(), states.end());
    return states;
  };

  // Goal side: grid states joined to the goal by an exact segment.
  std::map<int, double> terminal_time;
  for (const auto& [distance, state] : nearby(goal)) {
    const Pose2d from = pose_of(state, goal.yaw);
    if (checker.SegmentFree(from, goal, margins)) {
      terminal_time[state] = MoveTime(distance, goal.yaw - from.yaw);
    }
  }
  if (terminal_time.empty()) {
    return fail(fmt::format("no collision-free way to approach the goal {}", Describe(goal_in)));
  }

  // Heuristic: metres to the nearest goal-side state over cells free for
  // some heading (8-connected Dijkstra).
  heuristic_.assign(static_cast<size_t>(spec.size()), kInfinity);
  {
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    for (const auto& [state, time] : terminal_time) {
      const int cell = state / buckets;
      if (heuristic_[cell] > 0.0f) {
        heuristic_[cell] = 0.0f;
        open.emplace(0.0f, cell);
      }
    }
    static constexpr std::array<Neighbour, 8> kSteps = {{{1, 0, 1.0},
                                                         {-1, 0, 1.0},
                                                         {0, 1, 1.0},
                                                         {0, -1, 1.0},
                                                         {1, 1, M_SQRT2},
                                                         {1, -1, M_SQRT2},
                                                         {-1, 1, M_SQRT2},
                                                         {-1, -1, M_SQRT2}}};
    while (!open.empty()) {
      const auto [d, index] = open.top();
      open.pop();
      if (d > heuristic_[index]) continue;
      const Cell cell = spec.CellAt(index);
      for (const auto& step : kSteps) {
        const Cell next{cell.ix + step.dx, cell.iy + step.dy};
        if (!cspace.FreeForSomeHeading(next)) continue;
        const float nd = d + static_cast<float>(step.distance * spec.resolution);
        const int ni = spec.Index(next);
        if (nd < heuristic_[ni]) {
          heuristic_[ni] = nd;
          open.emplace(nd, ni);
        }
      }
    }
  }
  const int goal_bucket = cspace.BucketOf(goal.yaw);
  auto h_of = [&](int state) -> float {
    const float metres = heuristic_[state / buckets];
    if (metres == kInfinity) return kInfinity;
    const int turn =
        std::max(0, BucketDistance(state % buckets, goal_bucket, buckets) - options_.approach_buckets);
    return static_cast<float>(options_.heuristic_weight * MoveTime(metres, turn * bucket_width));
  };

  std::priority_queue<QueueEntry> open;
  const int virtual_goal = num_states;
  float goal_g = kInfinity;
  int goal_parent = -1;
  auto relax = [&](int state, float g, int parent) {
    if (stamp_[state] == closed) return;
    if (stamp_[state] != seen || g < g_[state]) {
      const float h = h_of(state);
      if (h == kInfinity) return;
      stamp_[state] = seen;
      g_[state] = g;
      parent_[state] = parent;
      open.push({g + h, h, state});
    }
  };
  bool can_leave = false;
  for (const auto& [distance, state] : nearby(start)) {
    const Pose2d to = pose_of(state, start.yaw);
    if (checker.SegmentFree(start, to, margins)) {
      can_leave = true;
      relax(state, static_cast<float>(MoveTime(distance, to.yaw - start.yaw)), -1);
    }
  }
  if (!can_leave) {
    // Too close to something to leave with any margin (the base stopped
    // against what the laser saw): leave along a straight move that never
    // comes closer to anything, nearest grid states first, as many as
    // kMaxEscapeTries (each is checked finely against every obstacle).
    int tries = 0;
    for (const auto& [distance, state] : nearby(start)) {
      if (++tries > kMaxEscapeTries) break;
      const Pose2d to = pose_of(state, start.yaw);
      if (checker.EscapeFree(start, to, margins)) {
        can_leave = true;
        result.escapes_start = true;
        relax(state, static_cast<float>(MoveTime(distance, to.yaw - start.yaw)), -1);
      }
    }
  }
  if (!can_leave) {
    return fail(fmt::format("no collision-free way to leave the start pose {}", Describe(start)));
  }

  static constexpr std::array<Neighbour, 8> kMoves = {{{1, 0, 1.0},
                                                       {-1, 0, 1.0},
                                                       {0, 1, 1.0},
                                                       {0, -1, 1.0},
                                                       {1, 1, M_SQRT2},
                                                       {1, -1, M_SQRT2},
                                                       {-1, 1, M_SQRT2},
                                                       {-1, -1, M_SQRT2}}};
  const double turn_time = bucket_width / options_.max_yaw_rate;
  const float penalty = static_cast<float>(options_.rotation_penalty * turn_time);
  bool found = false;
  while (!open.empty()) {
    const QueueEntry top = open.top();
    open.pop();
    if (top.state == virtual_goal) {
      found = true;
      break;
    }
    // A state's best entry pops first (same h, smaller g), so any later
    // entry for it is stale.
    if (stamp_[top.state] == closed) continue;
    stamp_[top.state] = closed;
    if (++result.expansions > options_.max_expansions) break;
    const float g = g_[top.state];
    if (auto it = terminal_time.find(top.state); it != terminal_time.end()) {
      const float total = g + static_cast<float>(it->second);
      if (total < goal_g) {
        goal_g = total;
        goal_parent = top.state;
        open.push({total, 0.0f, virtual_goal});
      }
    }
    const Cell cell = spec.CellAt(top.state / buckets);
    const int bucket = top.state % buckets;
    for (int db = -1; db <= 1; ++db) {
      const int next_bucket = (bucket + db + buckets) % buckets;
      if (db != 0 && cspace.Free(cell, next_bucket)) {
        relax(state_of(cell, next_bucket), g + static_cast<float>(turn_time) + penalty, top.state);
      }
      for (const auto& move : kMoves) {
        const Cell next{cell.ix + move.dx, cell.iy + move.dy};
        if (!cspace.Free(next, next_bucket)) continue;
        // Turning while moving: the footprint passes through both headings
        // at both ends of the move.
        if (db != 0 && (!cspace.Free(cell, next_bucket) || !cspace.Free(next, bucket))) continue;
        const float cost = static_cast<float>(MoveTime(move.distance * spec.resolution, db * bucket_width)) +
                           (db != 0 ? penalty : 0.0f);
        relax(state_of(next, next_bucket), g + cost, top.state);
      }
    }
  }
  if (!found) {
    if (result.expansions > options_.max_expansions) {
      return fail(fmt::format("the search for a path to {} gave up after {} states", Describe(goal_in),
                              options_.max_expansions));
    }
    return fail(fmt::format("no path from {} to {}: the goal is not reachable ({} states searched)",
                            Describe(start), Describe(goal_in), result.expansions));
  }

  std::vector<int> chain;
  for (int state = goal_parent; state >= 0; state = parent_[state]) chain.push_back(state);
  std::reverse(chain.begin(), chain.end());
  std::vector<Pose2d> raw = {start};
  for (int state : chain) raw.push_back(pose_of(state, raw.back().yaw));
  goal.yaw = UnwrapNear(goal_in.yaw, raw.back().yaw);
  raw.push_back(goal);
  result.grid_path.waypoints = raw;
  result.path.waypoints = Shortcut(raw, checker, margins);
  result.status = PlanStatus::kFound;
  return result;
}

std::vector<Pose2d> Planner::Shortcut(const std::vector<Pose2d>& raw, const CollisionChecker& checker,
                                      const MarginPolicy& margins) const {
  // Drop vertices inside straight runs first (same step, same turn): they
  // cannot change the result and make the search below cheaper.
  std::vector<Pose2d> points = {raw.front()};
  for (size_t i = 1; i + 1 < raw.size(); ++i) {
    const Pose2d& a = points.back();
    const Pose2d& b = raw[i];
    const Pose2d& c = raw[i + 1];
    const Eigen::Vector2d ab = b.position() - a.position();
    const Eigen::Vector2d bc = c.position() - b.position();
    const double cross = ab.x() * bc.y() - ab.y() * bc.x();
    const bool collinear = std::abs(cross) < 1e-12 && ab.dot(bc) > 0.0;
    const bool same_turn_rate = std::abs((b.yaw - a.yaw) * bc.norm() - (c.yaw - b.yaw) * ab.norm()) < 1e-9;
    if (!(collinear && same_turn_rate)) points.push_back(b);
  }
  points.push_back(raw.back());

  // Greedy shortcut: from each kept waypoint, jump to the furthest later one
  // reachable in a straight line (doubling, then bisection; validity is close
  // to monotone along a path, and every accepted jump is checked).
  std::vector<Pose2d> smooth = {points.front()};
  size_t i = 0;
  while (i + 1 < points.size()) {
    size_t good = i + 1;
    size_t step = 1;
    size_t bad = points.size();
    while (good + step < points.size()) {
      const size_t j = good + step;
      if (checker.SegmentFree(points[i], points[j], margins)) {
        good = j;
        step *= 2;
      } else {
        bad = j;
        break;
      }
    }
    while (bad - good > 1) {
      const size_t mid = good + (bad - good) / 2;
      if (checker.SegmentFree(points[i], points[mid], margins)) {
        good = mid;
      } else {
        bad = mid;
      }
    }
    smooth.push_back(points[good]);
    i = good;
  }
  return smooth;
}

}  // namespace roboflow::nav
