#include "roboflow/perception/support_surface.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include <Eigen/Dense>

#include <opencv2/imgproc.hpp>

#include "roboflow/core/random.h"

namespace roboflow::perception {
namespace {

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
};

// Whether pixel (u, v) lies on a locally horizontal surface: the normal of
// the triangle it spans with its neighbours `step` pixels right and down is
// within the tilt limit of B's +z, and the three points are on one surface.
bool LocallyHorizontal(const OrganizedCloud& cloud, int u, int v, int step, double min_cos_tilt) {
  if (u + step >= cloud.width || v + step >= cloud.height) return false;
  if (!cloud.Valid(u, v) || !cloud.Valid(u + step, v) || !cloud.Valid(u, v + step)) return false;
  const Eigen::Vector3f& p0 = cloud.At(u, v);
  const Eigen::Vector3f a = cloud.At(u + step, v) - p0;
  const Eigen::Vector3f b = cloud.At(u, v + step) - p0;
  // Neighbours farther apart than a few centimetres straddle a depth edge.
  constexpr float kMaxSpan = 0.05f;
  if (a.squaredNorm() > kMaxSpan * kMaxSpan || b.squaredNorm() > kMaxSpan * kMaxSpan) return false;
  const Eigen::Vector3f n = a.cross(b);
  const float norm = n.norm();
  if (norm <= 0.0f) return false;
  return std::abs(n.z()) / norm >= min_cos_tilt;
}

std::optional<Plane> PlaneThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c, double min_cos_tilt) {
  Eigen::Vector3d n = (b - a).cross(c - a);
  const double norm = n.norm();
  if (norm < 1e-9) return std::nullopt;
  n /= norm;
  if (n.z() < 0) n = -n;
  if (n.z() < min_cos_tilt) return std::nullopt;
  return Plane{n, n.dot(a)};
}

// Least-squares plane (smallest principal axis) through the points.
Plane FitPlane(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : indices) mean += points[static_cast<std::size_t>(i)];
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    const Eigen::Vector3d d = points[static_cast<std::size_t>(i)] - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Vector3d n = solver.eigenvectors().col(0);  // eigenvalues ascending
  if (n.z() < 0) n = -n;
  return {n, n.dot(mean)};
}

std::vector<int> Inliers(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& candidates,
                         const Plane& plane, double tolerance) {
  std::vector<int> inliers;
  for (int i : candidates) {
    if (std::abs(plane.normal.dot(points[static_cast<std::size_t>(i)]) - plane.offset) < tolerance) {
      inliers.push_back(i);
    }
  }
  return inliers;
}

// The convex footprint of the chosen plane: the leftmost and rightmost
// locally horizontal inlier pixel of every image row. The image of a plane
// region is related to the region by a homography, so the hull of the row
// extremes is the hull of all inliers.
std::vector<Eigen::Vector2d> Footprint(const OrganizedCloud& cloud, const SupportSurface& surface,
                                       const SurfaceParams& params, double min_cos_tilt) {
  auto is_inlier = [&](int u, int v) {
    if (!cloud.Valid(u, v)) return false;
    if (std::abs(surface.HeightAbove(cloud.At(u, v).cast<double>())) >= params.inlier_distance) return false;
    return LocallyHorizontal(cloud, u, v, params.normal_step, min_cos_tilt);
  };
  std::vector<cv::Point2f> extremes;
  auto add = [&](int u, int v) {
    const Eigen::Vector3d p = cloud.At(u, v).cast<double>();
    const Eigen::Vector3d on_plane = p - surface.HeightAbove(p) * surface.normal_B;
    extremes.emplace_back(static_cast<float>(on_plane.x()), static_cast<float>(on_plane.y()));
  };
  for (int v = 0; v < cloud.height; ++v) {
    int left = -1;
    for (int u = 0; u < cloud.width; ++u) {
      if (is_inlier(u, v)) {
        left = u;
        break;
      }
    }
    if (left < 0) continue;
    add(left, v);
    for (int u = cloud.width - 1; u > left; --u) {
      if (is_inlier(u, v)) {
        add(u, v);
        break;
      }
    }
  }
  std::vector<Eigen::Vector2d> hull;
  if (extremes.size() < 3) return hull;
  std::vector<cv::Point2f> hull_points;
  cv::convexHull(extremes, hull_points, /*clockwise=*/false);
  for (const cv::Point2f& p : hull_points) hull.emplace_back(p.x, p.y);
  // Make the orientation counter-clockwise whatever OpenCV's convention.
  double twice_area = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  if (twice_area < 0) std::reverse(hull.begin(), hull.end());
  return hull;
}

}  // namespace

double SupportSurface::InsideDistance(const Eigen::Vector2d& xy_B) const {
  if (hull_B.size() < 3) return -std::numeric_limits<double>::infinity();
  double inside = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull_B.size(); ++i) {
    const Eigen::Vector2d& a = hull_B[i];
    const Eigen::Vector2d edge = hull_B[(i + 1) % hull_B.size()] - a;
    const double length = edge.norm();
    if (length <= 0) continue;
    const Eigen::Vector2d inward(-edge.y() / length, edge.x() / length);
    inside = std::min(inside, inward.dot(xy_B - a));
  }
  return inside;
}

double SupportSurface::FootprintArea() const {
  double twice_area = 0.0;
  for (std::size_t i = 0; i < hull_B.size(); ++i) {
    const Eigen::Vector2d& a = hull_B[i];
    const Eigen::Vector2d& b = hull_B[(i + 1) % hull_B.size()];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  return std::abs(twice_area) / 2;
}

SurfaceSearch FindSupportSurface(const OrganizedCloud& cloud, const SurfaceParams& params) {
  const double min_cos_tilt = std::cos(params.max_tilt_deg * std::numbers::pi / 180.0);
  const int stride = std::max(1, params.sample_stride);

  // Samples on a regular grid, only where the surface is locally horizontal:
  // walls, object sides and the robot's vertical faces never enter RANSAC.
  std::vector<Eigen::Vector3d> samples;
  for (int v = stride / 2; v < cloud.height; v += stride) {
    for (int u = stride / 2; u < cloud.width; u += stride) {
      if (LocallyHorizontal(cloud, u, v, params.normal_step, min_cos_tilt)) {
        samples.push_back(cloud.At(u, v).cast<double>());
      }
    }
  }
  SurfaceSearch search;
  std::vector<int> remaining(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) remaining[i] = static_cast<int>(i);
  const int min_inliers =
      std::max(3, static_cast<int>(std::ceil(params.min_plane_fraction * samples.size())));
  std::mt19937_64 rng(params.seed);

  while (static_cast<int>(search.planes.size()) < params.max_planes &&
         static_cast<int>(remaining.size()) >= min_inliers) {
    std::optional<Plane> best;
    std::size_t best_count = 0;
    // Adaptive number of hypotheses: enough for a 99.9 % chance of drawing
    // three inliers of the best plane so far, capped by params.iterations.
    int needed = params.iterations;
    for (int iteration = 0; iteration < needed; ++iteration) {
      const std::size_t i = core::UniformIndex(rng, remaining.size());
      const std::size_t j = core::UniformIndex(rng, remaining.size());
      const std::size_t k = core::UniformIndex(rng, remaining.size());
      if (i == j || j == k || i == k) continue;
      const auto plane = PlaneThrough(samples[static_cast<std::size_t>(remaining[i])],
                                      samples[static_cast<std::size_t>(remaining[j])],
                                      samples[static_cast<std::size_t>(remaining[k])], min_cos_tilt);
      if (!plane) continue;
      std::size_t count = 0;
      for (int s : remaining) {
        if (std::abs(plane->normal.dot(samples[static_cast<std::size_t>(s)]) - plane->offset) <
            params.inlier_distance) {
          ++count;
        }
      }
      if (count > best_count) {
        best_count = count;
        best = plane;
        const double w = static_cast<double>(count) / static_cast<double>(remaining.size());
        const double miss = 1.0 - w * w * w;
        if (miss <= 0.0) {
          needed = iteration + 1;
        } else {
          needed =
              std::min(params.iterations, static_cast<int>(std::ceil(std::log(1e-3) / std::log(miss))) + 1);
        }
      }
    }
    if (!best || static_cast<int>(best_count) < min_inliers) break;
    // Refit to the inliers twice (the second pass picks up the points the
    // three-point hypothesis missed at the plane's far edges).
    std::vector<int> inliers = Inliers(samples, remaining, *best, params.inlier_distance);
    for (int pass = 0; pass < 2 && inliers.size() >= 3; ++pass) {
      const Plane refit = FitPlane(samples, inliers);
      if (refit.normal.z() < min_cos_tilt) break;
      best = refit;
      inliers = Inliers(samples, remaining, *best, params.inlier_distance);
    }
    if (static_cast<int>(inliers.size()) < min_inliers) break;
    SupportSurface plane;
    plane.normal_B = best->normal;
    plane.offset = best->offset;
    plane.inlier_samples = static_cast<int>(inliers.size());
    double height = 0.0;
    for (int i : inliers) height += samples[static_cast<std::size_t>(i)].z();
    plane.height = height / static_cast<double>(inliers.size());
    search.planes.push_back(std::move(plane));
    // Remove the inliers (both lists are sorted ascending).
    std::vector<int> rest;
    rest.reserve(remaining.size() - inliers.size());
    std::set_difference(remaining.begin(), remaining.end(), inliers.begin(), inliers.end(),
                        std::back_inserter(rest));
    remaining = std::move(rest);
  }

  for (std::size_t i = 0; i < search.planes.size(); ++i) {
    const SupportSurface& plane = search.planes[i];
    if (plane.height < params.min_height) continue;
    if (search.chosen < 0 ||
        plane.inlier_samples > search.planes[static_cast<std::size_t>(search.chosen)].inlier_samples) {
      search.chosen = static_cast<int>(i);
    }
  }
  if (search.chosen >= 0) {
    SupportSurface& chosen = search.planes[static_cast<std::size_t>(search.chosen)];
    chosen.hull_B = Footprint(cloud, chosen, params, min_cos_tilt);
    if (chosen.hull_B.size() < 3) search.chosen = -1;
  }
  if (search.chosen < 0) return search;
  // Further supports: the chosen plane stays what it always was (the
  // objects on it do not depend on what else is in view); every other plane
  // high enough, big enough and at a height of its own is a support too.
  std::vector<double> taken{search.planes[static_cast<std::size_t>(search.chosen)].height};
  for (std::size_t i = 0; i < search.planes.size(); ++i) {
    if (static_cast<int>(i) == search.chosen) continue;
    SupportSurface& plane = search.planes[i];
    if (plane.height < params.min_height) continue;
    const bool separate = std::all_of(taken.begin(), taken.end(), [&](double height) {
      return std::abs(height - plane.height) >= params.min_support_separation;
    });
    if (!separate) continue;
    plane.hull_B = Footprint(cloud, plane, params, min_cos_tilt);
    if (plane.hull_B.size() < 3 || plane.FootprintArea() < params.min_support_area) {
      plane.hull_B.clear();
      continue;
    }
    taken.push_back(plane.height);
    search.further.push_back(static_cast<int>(i));
  }
  return search;
}

}  // namespace roboflow::perception
