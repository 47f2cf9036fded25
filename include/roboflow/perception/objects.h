#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "roboflow/perception/point_cloud.h"
#include "roboflow/perception/support_surface.h"
#include "roboflow/render/image.h"

namespace roboflow::perception {

struct ObjectParams {
  double min_height = 0.007;  // m above the support: lower points are the surface itself
  double max_height = 0.6;    // m above the support: higher points are not tabletop objects
  double hull_margin = 0.01;  // m outside the support's footprint still counted as on it
  // Neighbouring pixels belong to one surface when their points are closer
  // than continuity_abs + continuity_rel * depth (m) ...
  double continuity_abs = 0.008;
  double continuity_rel = 0.012;
  // ... and their chromaticities (r, g, b) / (r + g + b) differ by less than
  // max_chroma_step in every channel (both darker than dark_intensity = r + g
  // + b: not compared, chromaticity is noise there).
  double max_chroma_step = 0.06;
  int dark_intensity = 45;
  int min_pixels = 40;            // smaller clusters are dropped
  double min_side = 0.01;         // m: footprints with a shorter long side are dropped
  double min_short_side = 0.005;  // m: ... or a shorter short side (edge-on slivers)
  double max_side = 0.8;          // m: footprints with a longer side are structure, not objects
  // A cluster whose lowest point is within this of the support stands on it;
  // higher ones must rest on another cluster (touching in 3-D) or are dropped.
  double max_support_gap = 0.02;
  int border_margin = 1;  // pixels: a cluster this close to the image edge is cut_by_border
  // Occlusion: a boundary pixel of a cluster is occluded when its neighbour
  // is nearer by more than occlusion_depth_step and lies above the support
  // (another object, the robot). The object is occluded when, for one side
  // of its footprint rectangle, at least occlusion_min_pixels and half of
  // its boundary pixels within occlusion_side_band of that side are
  // occluded: that side is the outline of what is in front, not of the object.
  int occlusion_min_pixels = 3;
  double occlusion_side_band = 0.008;
  double occlusion_depth_step = 0.02;
  // Round objects: when the footprints of the points in the height band
  // round_band (fractions of the object's height) lie on a circle (at least
  // round_min_points, RMS distance below max(round_max_rms, round_max_rms_ratio
  // * radius), covering round_min_arc_deg), the footprint is completed with
  // round_samples points on that circle (docs/perception.md).
  std::array<double, 2> round_band{0.1, 0.5};
  int round_min_points = 30;
  double round_max_rms = 0.0015;
  double round_max_rms_ratio = 0.04;
  double round_min_arc_deg = 120.0;
  int round_samples = 72;
  double symmetry_ratio = 0.85;  // actions.md §2: min/max above this is symmetric about z
  // For further supports (a drawer's floor between its walls): a cluster
  // whose long side spans at least this fraction of the support's footprint
  // along it is the support's own wall or rim, not an object; 0: off.
  double max_span_fraction = 0.0;
  // For further supports: an occluded boundary pixel more than
  // side_face_margin below the object's top is on a side face behind a rim
  // in front (a drawer's front): the top face's edge above it is still the
  // outline, so that side is not cut and a bottom hidden only this way does
  // not make the object occluded; false: every occluded pixel counts.
  bool side_face_occlusion_keeps_outline = false;
  double side_face_margin = 0.01;
};

// One object standing on the support surface, as actions.md §2 describes a
// landmark: an oriented bounding box with sorted dims and its frame.
struct PerceivedObject {
  std::array<double, 3> dims{};  // [min(x, y), max(x, y), z], m
  // Landmark frame in the base frame: origin at the box centre, z up, x along
  // the longer horizontal side pointing away from the robot; for symmetric
  // objects the base's orientation.
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  bool symmetric = false;
  std::array<double, 3> mean_rgb{};  // mean colour of its pixels, 0..1
  int pixel_count = 0;
  std::array<int, 4> image_box{};  // u_min, v_min, u_max, v_max (inclusive)
  // The box is only what the camera saw when the object touches the image
  // border or is partly hidden behind something nearer: dims then
  // under-estimate the object.
  bool cut_by_border = false;
  bool occluded = false;
  // Fraction of the object's image boundary pixels next to something nearer
  // in front (objects stacked on it or touching it not counted).
  double occluded_fraction = 0.0;
  bool on_support = true;  // false: stands on another object (bottom = its lowest point)
  // Which support it is over: 0 the support surface, k > 0 the k-th further
  // support (Perception::supports), and that plane's height (B's z).
  int support = 0;
  double support_height = 0.0;

  bool complete() const { return !cut_by_border && !occluded; }
};

struct ObjectSegmentation {
  std::vector<PerceivedObject> objects;  // by distance from the robot, nearest first
  // Per pixel: the index into objects, or -1.
  std::vector<int> labels;
};

// Image-sized scratch buffers of SegmentObjects. Passing the same workspace
// to every call saves allocating (and page-faulting in) ~4 MB per 640x480
// frame; the contents are meaningless between calls.
struct SegmentationWorkspace {
  std::vector<float> height;
  std::vector<std::uint8_t> candidate;
  std::vector<int> parent;
  std::vector<int> cluster_of;
};

// Clusters the points above the support surface into objects and fits each
// one's box (docs/perception.md: clustering, footprint, height, frame).
// `higher`: other supports above this one; a point at or above one of them
// and over its footprint is that support's, not a candidate here (a drawer
// floor's segmentation leaves the cabinet top and what stands on it out).
// Objects get support index 0 and the surface's height.
// Throws std::invalid_argument when the colour image does not match the cloud.
ObjectSegmentation SegmentObjects(const OrganizedCloud& cloud, const render::RgbImage& rgb,
                                  const SupportSurface& surface, const ObjectParams& params = {},
                                  SegmentationWorkspace* workspace = nullptr,
                                  const std::vector<const SupportSurface*>& higher = {});

// The landmark frame of actions.md §2 for a box with horizontal centre p_B,
// long side along `long_axis_B` (any sign, horizontal), given the sorted
// dims: x along the long side away from the base origin, or the base's
// orientation when symmetric. Exposed for tests and demonstrations.
Eigen::Isometry3d LandmarkFrame(const Eigen::Vector3d& p_B, const Eigen::Vector2d& long_axis_B,
                                const std::array<double, 3>& dims, double symmetry_ratio);

}  // namespace roboflow::perception
