#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "roboflow/perception/point_cloud.h"

namespace roboflow::perception {

struct SurfaceParams {
  int sample_stride = 6;             // pixels between RANSAC samples, both directions
  int normal_step = 2;               // pixels to the neighbours that give a sample's local normal
  int iterations = 100;              // RANSAC hypotheses per plane
  double inlier_distance = 0.008;    // m from the plane
  double max_tilt_deg = 10.0;        // plane normal (and local normals) vs base +z
  int max_planes = 4;                // horizontal planes extracted, largest first
  double min_plane_fraction = 0.02;  // of the samples, for a plane to count
  double min_height = 0.15;          // m above the base frame's floor: lower planes are the floor
  // Further supports (an open drawer's floor, a second table, a shelf): the
  // other planes at least min_height up whose seen footprint covers at least
  // min_support_area and whose height differs from every support taken
  // before by at least min_support_separation (docs/perception.md).
  double min_support_area = 0.01;        // m^2
  double min_support_separation = 0.03;  // m
  std::uint64_t seed = 1;                // RANSAC's generator (deterministic results)
};

// A horizontal plane found in the cloud, in the base frame B.
struct SupportSurface {
  Eigen::Vector3d normal_B = Eigen::Vector3d::UnitZ();  // unit, pointing up
  double offset = 0.0;                                  // plane: normal_B . p_B = offset
  double height = 0.0;                                  // mean height (B's z) of its inlier samples
  int inlier_samples = 0;  // RANSAC samples within inlier_distance after refitting
  // Convex footprint of the plane's seen extent, B's x-y, counter-clockwise.
  // Empty unless the plane is the support surface or a further support.
  std::vector<Eigen::Vector2d> hull_B;

  double HeightAbove(const Eigen::Vector3d& p_B) const { return normal_B.dot(p_B) - offset; }
  // Signed distance (m) of a footprint point inside the hull (positive
  // inside, negative outside), measured to the nearest edge line.
  double InsideDistance(const Eigen::Vector2d& xy_B) const;
  // Area (m^2) of hull_B.
  double FootprintArea() const;
};

// Every horizontal plane RANSAC extracted and which one is the support.
struct SurfaceSearch {
  std::vector<SupportSurface> planes;  // in order of extraction (largest first)
  int chosen = -1;                     // index into planes, -1: no support surface
  // Indices into planes of the further supports, most inliers first (each
  // with its hull_B); empty when chosen is -1.
  std::vector<int> further;
};

// Sequential RANSAC over samples with locally horizontal normals: extracts up
// to max_planes near-horizontal planes and picks the support surface, the
// plane with the most inliers among those at least min_height above the
// base frame's floor (docs/perception.md says why that picks the table top).
// The other planes that pass SurfaceParams' further-support tests are
// listed in `further`, with their footprints.
SurfaceSearch FindSupportSurface(const OrganizedCloud& cloud, const SurfaceParams& params = {});

}  // namespace roboflow::perception
