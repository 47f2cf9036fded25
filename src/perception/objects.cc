#include "roboflow/perception/objects.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

namespace roboflow::perception {
namespace {

constexpr int kNone = -1;

// Union-find over pixel indices in caller-owned storage (only the entries
// of candidate pixels are initialised and used), path halving, union by
// index: the smaller index becomes the root, so a set's root is its first
// pixel in scan order and labels do not depend on visiting order.
class DisjointSets {
 public:
  explicit DisjointSets(std::vector<int>& parent) : parent_(parent) {}
  void MakeSet(int i) { parent_[static_cast<std::size_t>(i)] = i; }
  int Find(int i) {
    while (parent_[static_cast<std::size_t>(i)] != i) {
      int& p = parent_[static_cast<std::size_t>(i)];
      p = parent_[static_cast<std::size_t>(p)];
      i = p;
    }
    return i;
  }
  void Union(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    parent_[static_cast<std::size_t>(a)] = b;
  }

 private:
  std::vector<int>& parent_;
};

// The support's footprint as half-planes (inward unit normal, offset), so a
// point's inside distance is a handful of multiply-adds.
struct HalfPlanes {
  std::vector<Eigen::Vector2d> normals;
  std::vector<double> offsets;

  explicit HalfPlanes(const std::vector<Eigen::Vector2d>& hull) {
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const Eigen::Vector2d edge = hull[(i + 1) % hull.size()] - hull[i];
      const double length = edge.norm();
      if (length <= 1e-12) continue;
      const Eigen::Vector2d inward(-edge.y() / length, edge.x() / length);
      normals.push_back(inward);
      offsets.push_back(inward.dot(hull[i]));
    }
  }
  double Inside(const Eigen::Vector2d& p) const {
    double inside = normals.size() < 3 ? -std::numeric_limits<double>::infinity()
                                       : std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < normals.size(); ++i)
      inside = std::min(inside, normals[i].dot(p) - offsets[i]);
    return inside;
  }
};

struct Colour {
  float r = 0, g = 0, b = 0;  // chromaticity
  int intensity = 0;          // r + g + b, 0..765
};

Colour ColourAt(const render::RgbImage& rgb, std::size_t i) {
  const std::uint8_t* p = &rgb.pixels[3 * i];
  Colour c;
  c.intensity = p[0] + p[1] + p[2];
  if (c.intensity > 0) {
    const float s = 1.0f / static_cast<float>(c.intensity);
    c.r = p[0] * s;
    c.g = p[1] * s;
    c.b = p[2] * s;
  }
  return c;
}

bool SimilarColour(const Colour& a, const Colour& b, const ObjectParams& params) {
  if (a.intensity < params.dark_intensity && b.intensity < params.dark_intensity) return true;
  const float step = static_cast<float>(params.max_chroma_step);
  return std::abs(a.r - b.r) < step && std::abs(a.g - b.g) < step && std::abs(a.b - b.b) < step;
}

// Everything gathered about one connected component.
struct Cluster {
  std::vector<int> pixels;
  double min_height = std::numeric_limits<double>::infinity();
  double max_height = -std::numeric_limits<double>::infinity();
  std::array<int, 4> box{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), -1, -1};
  std::array<double, 3> rgb_sum{};
  int occluded_pixels = 0;
  int side_face_hidden_pixels = 0;  // occluded below the top (side_face_occlusion_keeps_outline)
  int boundary_pixels = 0;
  std::vector<int> boundary;  // its pixels with a 4-neighbour outside it, in scan order
  bool border = false;
};

struct Circle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

// Whether the footprint points of a cluster's side walls lie on a circle:
// algebraic (Kasa) least-squares fit, accepted when the points hug it and
// cover a wide enough arc. A round object's far half is hidden from the
// camera behind its top (a bottle's shoulder and neck), but the visible near
// half pins down the whole circle.
std::optional<Circle> FitRound(const std::vector<Eigen::Vector2d>& points, const ObjectParams& params) {
  if (static_cast<int>(points.size()) < params.round_min_points) return std::nullopt;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(points.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Index r = static_cast<Eigen::Index>(i);
    A(r, 0) = points[i].x();
    A(r, 1) = points[i].y();
    A(r, 2) = 1.0;
    b(r) = -points[i].squaredNorm();
  }
  const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
  Circle circle;
  circle.centre = Eigen::Vector2d(-x(0) / 2, -x(1) / 2);
  const double r2 = circle.centre.squaredNorm() - x(2);
  if (!(r2 > 0)) return std::nullopt;
  circle.radius = std::sqrt(r2);
  if (2 * circle.radius < params.min_side || 2 * circle.radius > params.max_side) return std::nullopt;
  double squared = 0.0;
  std::vector<double> angles;
  angles.reserve(points.size());
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d d = p - circle.centre;
    const double e = d.norm() - circle.radius;
    squared += e * e;
    angles.push_back(std::atan2(d.y(), d.x()));
  }
  const double rms = std::sqrt(squared / static_cast<double>(points.size()));
  if (rms > std::max(params.round_max_rms, params.round_max_rms_ratio * circle.radius)) return std::nullopt;
  std::sort(angles.begin(), angles.end());
  double largest_gap = 2 * std::numbers::pi - (angles.back() - angles.front());
  for (std::size_t i = 1; i < angles.size(); ++i)
    largest_gap = std::max(largest_gap, angles[i] - angles[i - 1]);
  if (2 * std::numbers::pi - largest_gap < params.round_min_arc_deg * std::numbers::pi / 180.0)
    return std::nullopt;
  return circle;
}

}  // namespace

Eigen::Isometry3d LandmarkFrame(const Eigen::Vector3d& p_B, const Eigen::Vector2d& long_axis_B,
                                const std::array<double, 3>& dims, double symmetry_ratio) {
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  X_BL.translation() = p_B;
  const bool symmetric = dims[1] > 0 && dims[0] / dims[1] > symmetry_ratio;
  if (symmetric || long_axis_B.norm() <= 0) return X_BL;
  Eigen::Vector2d x = long_axis_B.normalized();
  const double away = x.dot(p_B.head<2>());
  // Away from the robot; an object exactly abeam of the long axis (the base
  // origin on the box's short centre line) takes the +y-pointing choice.
  if (away < 0 || (away == 0 && (x.y() < 0 || (x.y() == 0 && x.x() < 0)))) x = -x;
  Eigen::Matrix3d R;
  R << x.x(), -x.y(), 0, x.y(), x.x(), 0, 0, 0, 1;
  X_BL.linear() = R;
  return X_BL;
}

ObjectSegmentation SegmentObjects(const OrganizedCloud& cloud, const render::RgbImage& rgb,
                                  const SupportSurface& surface, const ObjectParams& params,
                                  SegmentationWorkspace* workspace,
                                  const std::vector<const SupportSurface*>& higher) {
  if (rgb.width != cloud.width || rgb.height != cloud.height ||
      rgb.pixels.size() != static_cast<std::size_t>(cloud.width) * cloud.height * 3) {
    throw std::invalid_argument(fmt::format("colour image {}x{} does not match the depth image {}x{}",
                                            rgb.width, rgb.height, cloud.width, cloud.height));
  }
  const int w = cloud.width, h = cloud.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  const HalfPlanes footprint(surface.hull_B);
  const HalfPlanes& support_footprint = footprint;  // where the clusters' own footprints shadow the name
  const Eigen::Vector3d& up = surface.normal_B;
  struct Higher {
    const SupportSurface* surface;
    HalfPlanes footprint;
  };
  std::vector<Higher> above_supports;
  for (const SupportSurface* other : higher) {
    if (other != nullptr && other->hull_B.size() >= 3)
      above_supports.push_back({other, HalfPlanes(other->hull_B)});
  }
  // Whether a point belongs to a higher support: at or above its plane (by
  // more than noise below it) and over its footprint.
  constexpr double kOnHigherTolerance = 0.008;
  auto on_higher = [&](const Eigen::Vector3d& p) {
    for (const Higher& other : above_supports) {
      const double above = other.surface->HeightAbove(p);
      if (above < -kOnHigherTolerance) continue;
      const Eigen::Vector3d on_plane = p - above * other.surface->normal_B;
      if (other.footprint.Inside(on_plane.head<2>()) >= -params.hull_margin) return true;
    }
    return false;
  };

  // Heights above the support of every pixel with a surface (NaN: none), and
  // the candidates: valid points within the height band over the support.
  // The image-sized buffers live in the workspace, reused across frames.
  SegmentationWorkspace local;
  SegmentationWorkspace& ws = workspace != nullptr ? *workspace : local;
  ws.height.assign(n, std::numeric_limits<float>::quiet_NaN());
  ws.candidate.assign(n, 0);
  ws.parent.resize(n);
  ws.cluster_of.assign(n, kNone);
  const std::vector<float>& height = ws.height;
  const std::vector<std::uint8_t>& candidate = ws.candidate;
  std::vector<int>& cluster_of = ws.cluster_of;
  DisjointSets sets(ws.parent);
  // Heights in float (points are float; millimetres at table range are far
  // above float resolution), the footprint test in double for the few points
  // inside the band.
  const Eigen::Vector3f up_f = up.cast<float>();
  const float offset_f = static_cast<float>(surface.offset);
  const float band_low = static_cast<float>(params.min_height),
              band_high = static_cast<float>(params.max_height);
  for (std::size_t i = 0; i < n; ++i) {
    if (cloud.depth[i] <= 0.0f) continue;
    const float above_f = up_f.dot(cloud.p_B[i]) - offset_f;
    ws.height[i] = above_f;
    if (!cloud.valid[i] || above_f <= band_low || above_f > band_high) continue;
    const Eigen::Vector3d p = cloud.p_B[i].cast<double>();
    const Eigen::Vector3d on_plane = p - surface.HeightAbove(p) * up;
    if (footprint.Inside(on_plane.head<2>()) >= -params.hull_margin && !on_higher(p)) {
      ws.candidate[i] = 1;
      sets.MakeSet(static_cast<int>(i));
    }
  }

  // Connected components: 4-neighbours on one continuous surface with one
  // colour. Neighbours that are continuous but differ in colour are two
  // objects in contact (recorded, for objects standing on others).
  std::vector<std::pair<int, int>> contacts;
  auto continuous = [&](std::size_t a, std::size_t b) {
    const float limit = static_cast<float>(params.continuity_abs +
                                           params.continuity_rel * static_cast<double>(cloud.depth[a]));
    return (cloud.p_B[a] - cloud.p_B[b]).squaredNorm() < limit * limit;
  };
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = cloud.Index(u, v);
      if (!candidate[i]) continue;
      const Colour colour = ColourAt(rgb, i);
      const std::size_t neighbours[2] = {u + 1 < w ? i + 1 : i,
                                         v + 1 < h ? i + static_cast<std::size_t>(w) : i};
      for (std::size_t j : neighbours) {
        if (j == i || !candidate[j] || !continuous(i, j)) continue;
        if (SimilarColour(colour, ColourAt(rgb, j), params)) {
          sets.Union(static_cast<int>(i), static_cast<int>(j));
        } else {
          contacts.emplace_back(static_cast<int>(i), static_cast<int>(j));
        }
      }
    }
  }

  // Gather the components. Scanning in index order meets every set's root
  // (its smallest index) before its other pixels.
  std::vector<Cluster> clusters;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = cloud.Index(u, v);
      if (!candidate[i]) continue;
      const int root = sets.Find(static_cast<int>(i));
      int id;
      if (root == static_cast<int>(i)) {
        id = static_cast<int>(clusters.size());
        clusters.emplace_back();
      } else {
        id = cluster_of[static_cast<std::size_t>(root)];
      }
      cluster_of[i] = id;
      Cluster& c = clusters[static_cast<std::size_t>(id)];
      c.pixels.push_back(static_cast<int>(i));
      c.min_height = std::min(c.min_height, static_cast<double>(height[i]));
      c.max_height = std::max(c.max_height, static_cast<double>(height[i]));
      c.box = {std::min(c.box[0], u), std::min(c.box[1], v), std::max(c.box[2], u), std::max(c.box[3], v)};
      for (int k = 0; k < 3; ++k) {
        c.rgb_sum[static_cast<std::size_t>(k)] += rgb.pixels[3 * i + static_cast<std::size_t>(k)];
      }
      if (u < params.border_margin || v < params.border_margin || u >= w - params.border_margin ||
          v >= h - params.border_margin) {
        c.border = true;
      }
    }
  }

  // Occlusion: a pixel of the cluster next to a nearer surface that stands
  // above the support (another object, the robot, anything masked out) and
  // is not the cluster itself. Which clusters occlude which is kept: an
  // object whose bottom is hidden stands behind its occluder.
  // One per occluded pixel.
  struct Occlusion {
    int cluster = kNone;   // the occluded one
    int occluder = kNone;  // the cluster in front, kNone: not an object
    int pixel = 0;         // the occluded pixel
  };
  std::vector<Occlusion> occlusions;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = cloud.Index(u, v);
      const int id = cluster_of[i];
      if (id == kNone) continue;
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      bool boundary = false, occluded = false, side_face = false;
      Cluster& cluster = clusters[static_cast<std::size_t>(id)];
      // Below the top by the margin: on a side face (a box's top face is
      // what gives its outline from above).
      const bool below_top = params.side_face_occlusion_keeps_outline &&
                             height[i] < static_cast<float>(cluster.max_height - params.side_face_margin);
      for (int k = 0; k < 4; ++k) {
        const int nu = u + du[k], nv = v + dv[k];
        if (nu < 0 || nv < 0 || nu >= w || nv >= h) continue;
        const std::size_t j = cloud.Index(nu, nv);
        if (cluster_of[j] == id) continue;
        boundary = true;
        if (cloud.depth[j] <= 0.0f) continue;
        if (cloud.depth[j] < cloud.depth[i] - static_cast<float>(params.occlusion_depth_step) &&
            !(height[j] <= static_cast<float>(params.min_height))) {
          if (below_top && cluster_of[j] == kNone) {
            side_face = true;
            continue;
          }
          if (!occluded) occlusions.push_back({id, cluster_of[j], static_cast<int>(i)});
          occluded = true;
        }
      }
      cluster.side_face_hidden_pixels += (side_face && !occluded) ? 1 : 0;
      cluster.boundary_pixels += boundary ? 1 : 0;
      if (boundary) cluster.boundary.push_back(static_cast<int>(i));
      cluster.occluded_pixels += occluded ? 1 : 0;
    }
  }

  // The footprint rectangle of every cluster that is big enough.
  struct Fitted {
    int cluster = kNone;
    Eigen::Vector2d centre_xy = Eigen::Vector2d::Zero();
    Eigen::Vector2d long_axis = Eigen::Vector2d::UnitX();  // unit
    double long_side = 0.0, short_side = 0.0;
    double bottom = 0.0;                   // height of the box's bottom above the support
    std::vector<int> touching, occluders;  // fitted indices
    bool Covers(const Eigen::Vector2d& p, double margin) const {
      const Eigen::Vector2d d = p - centre_xy;
      const Eigen::Vector2d across(-long_axis.y(), long_axis.x());
      return std::abs(d.dot(long_axis)) <= long_side / 2 + margin &&
             std::abs(d.dot(across)) <= short_side / 2 + margin;
    }
  };
  std::vector<Fitted> fitted;
  std::vector<int> fitted_of_cluster(clusters.size(), kNone);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const Cluster& cluster = clusters[c];
    if (static_cast<int>(cluster.pixels.size()) < params.min_pixels) continue;
    if (cluster.max_height >= params.max_height - 0.005) continue;  // reaches the band's top: structure
    // Footprint: every point dropped onto the support plane, relative to the
    // first one so that float keeps its precision.
    const Eigen::Vector3d p0 = cloud.p_B[static_cast<std::size_t>(cluster.pixels.front())].cast<double>();
    const double low = cluster.min_height, top = cluster.max_height;
    std::vector<cv::Point2f> footprint;
    std::vector<Eigen::Vector2d> side_points;  // footprints of the lower side walls
    footprint.reserve(cluster.pixels.size() + static_cast<std::size_t>(params.round_samples));
    const double side_low = low + params.round_band[0] * (top - low);
    const double side_high = low + params.round_band[1] * (top - low);
    for (int i : cluster.pixels) {
      const Eigen::Vector3d p = cloud.p_B[static_cast<std::size_t>(i)].cast<double>();
      const double above = surface.HeightAbove(p);
      const Eigen::Vector3d on_plane = p - above * up - p0;
      footprint.emplace_back(static_cast<float>(on_plane.x()), static_cast<float>(on_plane.y()));
      if (above >= side_low && above <= side_high) side_points.push_back(on_plane.head<2>());
    }
    if (const auto circle = FitRound(side_points, params)) {
      for (int k = 0; k < params.round_samples; ++k) {
        const double a = 2 * std::numbers::pi * k / params.round_samples;
        footprint.emplace_back(static_cast<float>(circle->centre.x() + circle->radius * std::cos(a)),
                               static_cast<float>(circle->centre.y() + circle->radius * std::sin(a)));
      }
    }
    const cv::RotatedRect rect = cv::minAreaRect(footprint);
    cv::Point2f corners[4];
    rect.points(corners);
    const Eigen::Vector2d e1(corners[1].x - corners[0].x, corners[1].y - corners[0].y);
    const Eigen::Vector2d e2(corners[2].x - corners[1].x, corners[2].y - corners[1].y);
    Fitted f;
    f.cluster = static_cast<int>(c);
    f.long_side = std::max(e1.norm(), e2.norm());
    f.short_side = std::min(e1.norm(), e2.norm());
    // Slivers (a face seen edge-on that the continuity test cut off its
    // object) have no width; real objects have both sides.
    if (f.long_side < params.min_side || f.long_side > params.max_side ||
        f.short_side < params.min_short_side) {
      continue;
    }
    const Eigen::Vector2d long_axis = e1.norm() >= e2.norm() ? e1 : e2;
    f.long_axis = long_axis.normalized();
    if (params.max_span_fraction > 0 && surface.hull_B.size() >= 3) {
      // The support's own walls span it (a drawer's sides and back).
      double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
      for (const Eigen::Vector2d& corner : surface.hull_B) {
        lowest = std::min(lowest, corner.dot(f.long_axis));
        highest = std::max(highest, corner.dot(f.long_axis));
      }
      if (f.long_side >= params.max_span_fraction * (highest - lowest)) continue;
      // ... or stand at its edge, over none of it (a wall's face seen at
      // the edge of the floor it bounds).
      if (support_footprint.Inside(Eigen::Vector2d(p0.x() + rect.center.x, p0.y() + rect.center.y)) < 0)
        continue;
    }
    f.centre_xy = Eigen::Vector2d(p0.x() + rect.center.x, p0.y() + rect.center.y);
    fitted_of_cluster[c] = static_cast<int>(fitted.size());
    fitted.push_back(std::move(f));
  }
  auto link = [&](const std::vector<std::pair<int, int>>& pairs, bool symmetric, auto member) {
    for (const auto& [a, b] : pairs) {
      const int fa = fitted_of_cluster[static_cast<std::size_t>(a)],
                fb = fitted_of_cluster[static_cast<std::size_t>(b)];
      if (fa == kNone || fb == kNone || fa == fb) continue;
      (fitted[static_cast<std::size_t>(fa)].*member).push_back(fb);
      if (symmetric) (fitted[static_cast<std::size_t>(fb)].*member).push_back(fa);
    }
    for (Fitted& f : fitted) {
      auto& list = f.*member;
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  };
  std::vector<std::pair<int, int>> contact_clusters;
  for (const auto& [a, b] : contacts) {
    contact_clusters.emplace_back(cluster_of[static_cast<std::size_t>(a)],
                                  cluster_of[static_cast<std::size_t>(b)]);
  }
  link(contact_clusters, true, &Fitted::touching);
  std::vector<std::pair<int, int>> occluding_objects;
  for (const Occlusion& o : occlusions) {
    if (o.occluder != kNone) occluding_objects.emplace_back(o.cluster, o.occluder);
  }
  link(occluding_objects, false, &Fitted::occluders);

  // Where each object's bottom is. Its lowest visible point near the
  // support: it stands there. Otherwise, if it lies over an object it
  // touches or that hides part of it, with its lowest point at or above that
  // object's top: it is stacked on it, bottom at its lowest point. Otherwise,
  // if something nearer hides or touches it: it stands on the support behind
  // it, bottom hidden (occluded). Otherwise it floats (the robot's own
  // gripper over the table, say) and is dropped; so are objects stacked on
  // dropped ones.
  enum class Base { kUnknown, kSupport, kStacked, kHidden, kDropped };
  std::vector<Base> base(fitted.size(), Base::kUnknown);
  std::vector<int> under(fitted.size(), kNone);
  for (std::size_t f = 0; f < fitted.size(); ++f) {
    const Cluster& cluster = clusters[static_cast<std::size_t>(fitted[f].cluster)];
    if (cluster.min_height <= params.max_support_gap) {
      base[f] = Base::kSupport;
      continue;
    }
    std::vector<int> neighbours = fitted[f].touching;
    neighbours.insert(neighbours.end(), fitted[f].occluders.begin(), fitted[f].occluders.end());
    std::sort(neighbours.begin(), neighbours.end());
    for (int g : neighbours) {
      const Cluster& below = clusters[static_cast<std::size_t>(fitted[static_cast<std::size_t>(g)].cluster)];
      if (fitted[static_cast<std::size_t>(g)].Covers(fitted[f].centre_xy, params.hull_margin) &&
          cluster.min_height >= below.max_height - params.max_support_gap) {
        base[f] = Base::kStacked;
        under[f] = g;
        break;
      }
    }
    if (base[f] == Base::kUnknown) {
      base[f] = (!neighbours.empty() || cluster.occluded_pixels > 0 || cluster.side_face_hidden_pixels > 0)
                    ? Base::kHidden
                    : Base::kDropped;
    }
  }
  // Stacks resolve bottom-up; a cycle or a dropped object underneath drops.
  for (std::size_t f = 0; f < fitted.size(); ++f) {
    std::size_t g = f;
    std::size_t steps = 0;
    while (base[g] == Base::kStacked && steps++ <= fitted.size()) g = static_cast<std::size_t>(under[g]);
    if (base[g] == Base::kDropped || base[g] == Base::kStacked) base[f] = Base::kDropped;
  }

  // Occluded: a side of the box was not seen, only the outline of
  // something nearer in front of the object. Each side of the footprint
  // rectangle is checked: of the object's boundary pixels near that side, if
  // at least occlusion_min_pixels and half are occluded, the side is where
  // the view was cut, and the object may go on behind (a tall block
  // hiding the end of a long one). A hand in front of a bin's corner hides
  // part of two sides that the rest of the walls still show. Occluders
  // stacked on the object or touching it do not count: they hide it only
  // inside the extent their contact bounds (an object standing behind one
  // it touches has its bottom hidden and is kHidden instead).
  std::vector<std::vector<int>> occluded_pixels(fitted.size());  // in scan order
  for (const Occlusion& o : occlusions) {
    const int fa = fitted_of_cluster[static_cast<std::size_t>(o.cluster)];
    if (fa == kNone) continue;
    const int fb = o.occluder == kNone ? kNone : fitted_of_cluster[static_cast<std::size_t>(o.occluder)];
    if (fb != kNone) {
      if (base[static_cast<std::size_t>(fb)] == Base::kStacked && under[static_cast<std::size_t>(fb)] == fa)
        continue;
      const std::vector<int>& touching = fitted[static_cast<std::size_t>(fa)].touching;
      if (std::binary_search(touching.begin(), touching.end(), fb)) continue;
    }
    occluded_pixels[static_cast<std::size_t>(fa)].push_back(o.pixel);
  }
  std::vector<std::uint8_t> cut_side(fitted.size(), 0);
  for (std::size_t f = 0; f < fitted.size(); ++f) {
    const std::vector<int>& hidden = occluded_pixels[f];
    if (static_cast<int>(hidden.size()) < params.occlusion_min_pixels) continue;
    const Fitted& fit = fitted[f];
    const Eigen::Vector2d across(-fit.long_axis.y(), fit.long_axis.x());
    // Sides: +long, -long, +across, -across.
    std::array<int, 4> near{}, near_hidden{};
    std::size_t next_hidden = 0;
    for (int i : clusters[static_cast<std::size_t>(fit.cluster)].boundary) {
      while (next_hidden < hidden.size() && hidden[next_hidden] < i) ++next_hidden;
      const bool is_hidden = next_hidden < hidden.size() && hidden[next_hidden] == i;
      const Eigen::Vector3d p = cloud.p_B[static_cast<std::size_t>(i)].cast<double>();
      const Eigen::Vector2d d = (p - surface.HeightAbove(p) * up).head<2>() - fit.centre_xy;
      const double along = d.dot(fit.long_axis), side = d.dot(across);
      const double distances[4] = {std::abs(along - fit.long_side / 2), std::abs(along + fit.long_side / 2),
                                   std::abs(side - fit.short_side / 2), std::abs(side + fit.short_side / 2)};
      for (std::size_t k = 0; k < 4; ++k) {
        if (distances[k] > params.occlusion_side_band) continue;
        ++near[k];
        near_hidden[k] += is_hidden ? 1 : 0;
      }
    }
    for (std::size_t k = 0; k < 4; ++k) {
      if (near_hidden[k] >= params.occlusion_min_pixels && 2 * near_hidden[k] >= near[k]) cut_side[f] = 1;
    }
  }

  std::vector<PerceivedObject> objects(fitted.size());
  struct Placed {
    int fitted = kNone;
    double distance = 0.0;
    double bearing = 0.0;
  };
  std::vector<Placed> placed;
  for (std::size_t f = 0; f < fitted.size(); ++f) {
    if (base[f] == Base::kDropped) continue;
    const Fitted& fit = fitted[f];
    const Cluster& cluster = clusters[static_cast<std::size_t>(fit.cluster)];
    PerceivedObject& object = objects[f];
    const double bottom = base[f] == Base::kStacked ? cluster.min_height : 0.0;
    const double top = cluster.max_height;
    object.on_support = base[f] != Base::kStacked;
    object.dims = {fit.short_side, fit.long_side, top - bottom};
    // Centre: the rectangle's centre on the plane, raised along the normal
    // to half-way between bottom and top.
    const double plane_z =
        (surface.offset - up.x() * fit.centre_xy.x() - up.y() * fit.centre_xy.y()) / up.z();
    const Eigen::Vector3d centre =
        Eigen::Vector3d(fit.centre_xy.x(), fit.centre_xy.y(), plane_z) + 0.5 * (top + bottom) * up;
    object.X_BL = LandmarkFrame(centre, fit.long_axis, object.dims, params.symmetry_ratio);
    object.symmetric = object.dims[1] > 0 && object.dims[0] / object.dims[1] > params.symmetry_ratio;
    const double count = static_cast<double>(cluster.pixels.size());
    object.mean_rgb = {cluster.rgb_sum[0] / count / 255.0, cluster.rgb_sum[1] / count / 255.0,
                       cluster.rgb_sum[2] / count / 255.0};
    object.pixel_count = static_cast<int>(cluster.pixels.size());
    object.image_box = cluster.box;
    object.cut_by_border = cluster.border;
    object.occluded_fraction = cluster.boundary_pixels > 0 ? static_cast<double>(occluded_pixels[f].size()) /
                                                                 static_cast<double>(cluster.boundary_pixels)
                                                           : 0.0;
    // A bottom hidden only behind a rim lower than the object's top
    // (side_face_occlusion_keeps_outline) leaves the box whole: it stands on
    // the support, whose height is known, and its top face gave the outline.
    const bool hidden_by_rim_only = base[f] == Base::kHidden && fit.touching.empty() &&
                                    fit.occluders.empty() && cluster.occluded_pixels == 0;
    object.occluded = (base[f] == Base::kHidden && !hidden_by_rim_only) || cut_side[f] != 0;
    // With that rule, any part of its top hidden (by another object or the
    // furniture above, a cabinet's top over a drawer) leaves the box unsure.
    if (params.side_face_occlusion_keeps_outline &&
        static_cast<int>(occluded_pixels[f].size()) >= params.occlusion_min_pixels) {
      object.occluded = true;
    }
    object.support_height = surface.height;
    placed.push_back({static_cast<int>(f), centre.head<2>().norm(), std::atan2(centre.y(), centre.x())});
  }
  std::sort(placed.begin(), placed.end(), [](const Placed& a, const Placed& b) {
    if (a.distance != b.distance) return a.distance < b.distance;
    if (a.bearing != b.bearing) return a.bearing < b.bearing;
    return a.fitted < b.fitted;
  });

  ObjectSegmentation result;
  result.labels.assign(n, kNone);
  for (const Placed& p : placed) {
    const int index = static_cast<int>(result.objects.size());
    result.objects.push_back(objects[static_cast<std::size_t>(p.fitted)]);
    const Cluster& cluster =
        clusters[static_cast<std::size_t>(fitted[static_cast<std::size_t>(p.fitted)].cluster)];
    for (int i : cluster.pixels) result.labels[static_cast<std::size_t>(i)] = index;
  }
  return result;
}

}  // namespace roboflow::perception
