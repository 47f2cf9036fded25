#include "roboflow/nav/geometry2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace roboflow::nav {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 <= 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// True when some edge normal of `a` separates the two polygons strictly.
bool HasSeparatingAxis(const ConvexPolygon& a, const ConvexPolygon& b) {
  const size_t n = a.vertices.size();
  if (n < 2) return false;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = a.vertices[i];
    const Eigen::Vector2d& q = a.vertices[(i + 1) % n];
    const Eigen::Vector2d normal(q.y() - p.y(), p.x() - q.x());  // outward for CCW
    if (normal.squaredNorm() == 0.0) continue;
    double max_a = -std::numeric_limits<double>::infinity();
    for (const auto& v : a.vertices) max_a = std::max(max_a, normal.dot(v));
    double min_b = std::numeric_limits<double>::infinity();
    for (const auto& v : b.vertices) min_b = std::min(min_b, normal.dot(v));
    if (min_b > max_a) return true;
    if (n == 2) {
      // A segment has two normals; test the opposite one too.
      double min_a = std::numeric_limits<double>::infinity();
      for (const auto& v : a.vertices) min_a = std::min(min_a, normal.dot(v));
      double max_b = -std::numeric_limits<double>::infinity();
      for (const auto& v : b.vertices) max_b = std::max(max_b, normal.dot(v));
      if (max_b < min_a) return true;
      break;
    }
  }
  return false;
}

bool Overlap(const ConvexPolygon& a, const ConvexPolygon& b) {
  if (a.vertices.size() == 1 && b.vertices.size() == 1) return a.vertices[0] == b.vertices[0];
  if (a.vertices.size() == 1 || b.vertices.size() == 1) {
    // A point against a polygon or segment: its distance decides below.
    const ConvexPolygon& point = a.vertices.size() == 1 ? a : b;
    const ConvexPolygon& other = a.vertices.size() == 1 ? b : a;
    if (other.vertices.size() < 3) return false;
    const size_t n = other.vertices.size();
    for (size_t i = 0; i < n; ++i) {
      if (Cross(other.vertices[i], other.vertices[(i + 1) % n], point.vertices[0]) < 0.0) return false;
    }
    return true;
  }
  return !HasSeparatingAxis(a, b) && !HasSeparatingAxis(b, a);
}

}  // namespace

std::string Describe(const Pose2d& pose) {
  return fmt::format("({:.3f}, {:.3f}, {:.3f})", pose.x, pose.y, pose.yaw);
}

double WrapAngle(double angle) {
  double wrapped = std::fmod(angle + M_PI, kTwoPi);
  if (wrapped <= 0.0) wrapped += kTwoPi;
  return wrapped - M_PI;
}

double UnwrapNear(double angle, double reference) { return reference + WrapAngle(angle - reference); }

Eigen::Vector2d ConvexPolygon::BoundCentre() const { return Bounds().center(); }

double ConvexPolygon::BoundRadius(const Eigen::Vector2d& centre) const {
  double radius = 0.0;
  for (const auto& v : vertices) radius = std::max(radius, (v - centre).norm());
  return radius;
}

Eigen::AlignedBox2d ConvexPolygon::Bounds() const {
  Eigen::AlignedBox2d box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

ConvexPolygon ConvexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  ConvexPolygon hull;
  if (points.size() < 3) {
    hull.vertices = points;
    return hull;
  }
  std::vector<Eigen::Vector2d> chain(2 * points.size());
  size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && Cross(chain[k - 2], chain[k - 1], p) <= 0.0) --k;
    chain[k++] = p;
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(chain[k - 2], chain[k - 1], points[i]) <= 0.0) --k;
    chain[k++] = points[i];
  }
  chain.resize(k - 1);
  hull.vertices = std::move(chain);
  return hull;
}

ConvexPolygon AxisAlignedBox(double x0, double y0, double x1, double y1) {
  return ConvexPolygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

double ConvexDistance(const ConvexPolygon& a, const ConvexPolygon& b) {
  if (a.vertices.empty() || b.vertices.empty()) return std::numeric_limits<double>::infinity();
  if (Overlap(a, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  auto vertex_edge = [&best](const ConvexPolygon& points, const ConvexPolygon& edges) {
    const size_t n = edges.vertices.size();
    for (const auto& p : points.vertices) {
      if (n == 1) {
        best = std::min(best, (p - edges.vertices[0]).norm());
        continue;
      }
      for (size_t i = 0; i < n; ++i) {
        best = std::min(best, PointSegmentDistance(p, edges.vertices[i], edges.vertices[(i + 1) % n]));
      }
    }
  };
  vertex_edge(a, b);
  vertex_edge(b, a);
  return best;
}

bool Separated(const ConvexPolygon& a, const ConvexPolygon& b, double margin) {
  if (a.vertices.size() < 3 || b.vertices.size() < 3) return !(ConvexDistance(a, b) < margin);
  // The distance between convex shapes is at least the gap along any axis;
  // over the edge normals the largest gap is positive exactly when they are
  // apart.
  double best_gap = -std::numeric_limits<double>::infinity();
  auto axes = [&best_gap](const ConvexPolygon& p, const ConvexPolygon& q) {
    const size_t n = p.vertices.size();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& u = p.vertices[i];
      const Eigen::Vector2d& w = p.vertices[(i + 1) % n];
      Eigen::Vector2d normal(w.y() - u.y(), u.x() - w.x());
      const double length = normal.norm();
      if (length == 0.0) continue;
      normal /= length;
      double max_p = -std::numeric_limits<double>::infinity();
      for (const auto& v : p.vertices) max_p = std::max(max_p, normal.dot(v));
      double min_q = std::numeric_limits<double>::infinity();
      for (const auto& v : q.vertices) min_q = std::min(min_q, normal.dot(v));
      best_gap = std::max(best_gap, min_q - max_p);
    }
  };
  axes(a, b);
  if (best_gap >= margin) return true;
  axes(b, a);
  if (best_gap >= margin) return true;
  if (best_gap <= 0.0) return margin <= 0.0;  // overlapping or touching: distance 0
  return !(ConvexDistance(a, b) < margin);
}

double Footprint::CircumscribedRadius() const {
  const double x = std::max(std::abs(min_x), std::abs(max_x));
  const double y = std::max(std::abs(min_y), std::abs(max_y));
  return std::hypot(x, y);
}

double Footprint::InscribedRadius() const { return std::max(0.0, std::min({-min_x, max_x, -min_y, max_y})); }

ConvexPolygon Footprint::At(const Pose2d& X_MB) const {
  const double c = std::cos(X_MB.yaw);
  const double s = std::sin(X_MB.yaw);
  const Eigen::Vector2d p_MB(X_MB.x, X_MB.y);
  auto corner = [&](double x, double y) {
    return Eigen::Vector2d(p_MB + Eigen::Vector2d(c * x - s * y, s * x + c * y));
  };
  return ConvexPolygon{
      {corner(min_x, min_y), corner(max_x, min_y), corner(max_x, max_y), corner(min_x, max_y)}};
}

double Footprint::SymmetryPeriod() const {
  constexpr double kTolerance = 1e-9;
  const bool centred = std::abs(min_x + max_x) < kTolerance && std::abs(min_y + max_y) < kTolerance;
  if (!centred) return kTwoPi;
  if (std::abs((max_x - min_x) - (max_y - min_y)) < kTolerance) return M_PI / 2.0;
  return M_PI;
}

}  // namespace roboflow::nav
