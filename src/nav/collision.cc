#include "roboflow/nav/collision.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace roboflow::nav {
namespace {

ConvexPolygon CellSquare(const GridSpec& spec, int ix, int iy) {
  const double x0 = spec.origin_x + ix * spec.resolution;
  const double y0 = spec.origin_y + iy * spec.resolution;
  return AxisAlignedBox(x0, y0, x0 + spec.resolution, y0 + spec.resolution);
}

}  // namespace

CollisionChecker::CollisionChecker(const StaticMap& map, const Footprint& footprint,
                                   const OccupancyGrid* local)
    : map_(&map), footprint_(footprint), local_(local) {
  LocalChanged();
  for (const auto& obstacle : map.obstacles) {
    centres_.push_back(obstacle.shape.BoundCentre());
    radii_.push_back(obstacle.shape.BoundRadius(centres_.back()));
  }
}

bool CollisionChecker::InsideMap(const ConvexPolygon& shape, double margin) const {
  const GridSpec& spec = map_->grid.spec();
  const double x1 = spec.origin_x + spec.width * spec.resolution;
  const double y1 = spec.origin_y + spec.height * spec.resolution;
  for (const auto& v : shape.vertices) {
    if (v.x() - margin < spec.origin_x || v.y() - margin < spec.origin_y || v.x() + margin > x1 ||
        v.y() + margin > y1) {
      return false;
    }
  }
  return true;
}

bool CollisionChecker::Free(const ConvexPolygon& shape, double margin, const std::vector<int>& candidates,
                            bool with_static, bool with_local) const {
  if (with_static) {
    if (!InsideMap(shape, 0.0)) return false;
    const Eigen::Vector2d centre = shape.BoundCentre();
    const double reach = shape.BoundRadius(centre) + margin;
    for (int i : candidates) {
      if ((centres_[i] - centre).norm() > radii_[i] + reach) continue;
      if (!Separated(shape, map_->obstacles[i].shape, margin)) return false;
    }
  }
  if (with_local && local_nonempty_) {
    const GridSpec& spec = local_->spec();
    Eigen::AlignedBox2d box = shape.Bounds();
    box.min().array() -= margin;
    box.max().array() += margin;
    const Cell lo = spec.CellOf(box.min());
    const Cell hi = spec.CellOf(box.max());
    for (int iy = std::max(0, lo.iy); iy <= std::min(spec.height - 1, hi.iy); ++iy) {
      for (int ix = std::max(0, lo.ix); ix <= std::min(spec.width - 1, hi.ix); ++ix) {
        if (local_->At({ix, iy}) == 0) continue;
        if (!Separated(shape, CellSquare(spec, ix, iy), margin)) return false;
      }
    }
  }
  return true;
}

void CollisionChecker::LocalChanged() { local_nonempty_ = local_ != nullptr && local_->OccupiedCount() > 0; }

bool CollisionChecker::PoseFree(const Pose2d& X_MB, double margin) const {
  const ConvexPolygon shape = footprint_.At(X_MB);
  std::vector<int> candidates;
  const Eigen::Vector2d p = X_MB.position();
  const double reach = footprint_.CircumscribedRadius() + margin;
  for (size_t i = 0; i < centres_.size(); ++i) {
    if ((centres_[i] - p).norm() <= radii_[i] + reach) candidates.push_back(static_cast<int>(i));
  }
  return Free(shape, margin, candidates, true, true);
}

bool CollisionChecker::Segment(const Pose2d& a, const Pose2d& b, const MarginPolicy& margins,
                               bool with_static) const {
  const Eigen::Vector2d pa = a.position();
  const Eigen::Vector2d pb = b.position();
  const double radius = footprint_.CircumscribedRadius();
  const double travel = std::max((pb - pa).norm(), radius * std::abs(b.yaw - a.yaw));
  const int steps = std::max(1, static_cast<int>(std::ceil(travel / kSampleStep)));
  const double slack = 0.5 * travel / steps;
  const double max_margin = margins.Max() + slack;
  std::vector<int> candidates;
  if (with_static) {
    const Eigen::Vector2d mid = 0.5 * (pa + pb);
    const double reach = 0.5 * (pb - pa).norm() + radius + max_margin;
    for (size_t i = 0; i < centres_.size(); ++i) {
      if ((centres_[i] - mid).norm() <= radii_[i] + reach) candidates.push_back(static_cast<int>(i));
    }
  }
  const bool with_local = local_nonempty_;
  if (!with_static && !with_local) return true;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const Pose2d pose{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.yaw + t * (b.yaw - a.yaw)};
    const double margin = margins.At(pose.position()) + slack;
    if (!Free(footprint_.At(pose), margin, candidates, with_static, with_local)) return false;
  }
  return true;
}

bool CollisionChecker::EscapeFree(const Pose2d& a, const Pose2d& b, const MarginPolicy& margins) const {
  const double start_clearance = Clearance(a);
  if (!(start_clearance > 0.0)) return false;
  const double radius = footprint_.CircumscribedRadius();
  const double travel = std::max((b.position() - a.position()).norm(), radius * std::abs(b.yaw - a.yaw));
  const int steps = std::max(1, static_cast<int>(std::ceil(travel / kEscapeStep)));
  const double slack = 0.5 * travel / steps;
  bool has_margin = false;
  for (int i = 1; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const Pose2d pose{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.yaw + t * (b.yaw - a.yaw)};
    if (!FootprintInsideMap(pose)) return false;
    const double clearance = Clearance(pose);
    if (clearance >= margins.At(pose.position()) + slack) {
      has_margin = true;
    } else if (has_margin || clearance < start_clearance) {
      return false;
    }
  }
  return true;
}

bool CollisionChecker::SegmentFree(const Pose2d& a, const Pose2d& b, const MarginPolicy& margins) const {
  return Segment(a, b, margins, true);
}

bool CollisionChecker::SegmentFreeOfLocal(const Pose2d& a, const Pose2d& b,
                                          const MarginPolicy& margins) const {
  return Segment(a, b, margins, false);
}

double CollisionChecker::Clearance(const Pose2d& X_MB, std::string* nearest) const {
  const ConvexPolygon shape = footprint_.At(X_MB);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& obstacle : map_->obstacles) {
    const double d = ConvexDistance(shape, obstacle.shape);
    if (d < best) {
      best = d;
      if (nearest != nullptr) *nearest = obstacle.name;
    }
  }
  if (local_ != nullptr) {
    for (const Cell& cell : local_->OccupiedCells()) {
      const double d = ConvexDistance(shape, CellSquare(local_->spec(), cell.ix, cell.iy));
      if (d < best) {
        best = d;
        if (nearest != nullptr) *nearest = "an obstacle seen by the laser";
      }
    }
  }
  return best;
}

}  // namespace roboflow::nav
