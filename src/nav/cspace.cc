#include "roboflow/nav/cspace.h"

#include <cmath>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "roboflow/nav/robot_base.h"

namespace roboflow::nav {
namespace {

// Headings inside a bucket are sampled this finely when its swept footprint
// is built; the gap between samples is covered by an allowance.
constexpr double kSweepStep = 0.5 * M_PI / 180.0;

}  // namespace

ConfigurationSpace::ConfigurationSpace(const GridSpec& spec, const Footprint& footprint,
                                       const CSpaceOptions& options)
    : spec_(spec), footprint_(footprint), clearance_(options.clearance), buckets_(options.yaw_buckets) {
  if (buckets_ < 4 || buckets_ % 4 != 0) {
    throw NavConfigError(fmt::format("yaw_buckets must be a positive multiple of 4, got {}", buckets_));
  }
  if (!(clearance_ >= 0.0)) throw NavConfigError(fmt::format("clearance must be >= 0, got {}", clearance_));
  bucket_width_ = 2.0 * M_PI / buckets_;
  const double period = footprint_.SymmetryPeriod();
  distinct_ = static_cast<int>(std::lround(buckets_ * period / (2.0 * M_PI)));

  const double res = spec_.resolution;
  const double radius = footprint_.CircumscribedRadius();
  const int samples = static_cast<int>(std::ceil(bucket_width_ / kSweepStep)) + 1;
  const double step = bucket_width_ / (samples - 1);
  const double margin = clearance_ + res * std::sqrt(0.5) + radius * step * 0.5;
  const double cell_half_diagonal = res * std::sqrt(0.5);
  kernel_radius_ = static_cast<int>(std::ceil((radius + margin) / res)) + 1;
  const int side = 2 * kernel_radius_ + 1;

  kernels_.assign(static_cast<size_t>(distinct_),
                  std::vector<std::uint8_t>(static_cast<size_t>(side * side), 0));
  for (int layer = 0; layer < distinct_; ++layer) {
    std::vector<ConvexPolygon> swept;
    for (int s = 0; s < samples; ++s) {
      const double yaw = BucketYaw(layer) - 0.5 * bucket_width_ + s * step;
      swept.push_back(footprint_.At({0.0, 0.0, yaw}));
    }
    for (int dy = -kernel_radius_; dy <= kernel_radius_; ++dy) {
      for (int dx = -kernel_radius_; dx <= kernel_radius_; ++dx) {
        const double cx = dx * res;
        const double cy = dy * res;
        const double centre_distance = std::hypot(cx, cy);
        bool hit = false;
        if (centre_distance - cell_half_diagonal > radius + margin) {
          hit = false;
        } else if (centre_distance + cell_half_diagonal <= footprint_.InscribedRadius() + margin) {
          hit = true;
        } else {
          const ConvexPolygon cell =
              AxisAlignedBox(cx - 0.5 * res, cy - 0.5 * res, cx + 0.5 * res, cy + 0.5 * res);
          for (const auto& shape : swept) {
            if (ConvexDistance(cell, shape) <= margin) {
              hit = true;
              break;
            }
          }
        }
        if (hit) kernels_[layer][(dy + kernel_radius_) * side + (dx + kernel_radius_)] = 1;
      }
    }
  }
  layers_.assign(static_cast<size_t>(distinct_),
                 std::vector<std::uint8_t>(static_cast<size_t>(spec_.size()), 0));
  some_heading_free_.assign(static_cast<size_t>(spec_.size()), 1);
}

void ConfigurationSpace::Rebuild(const OccupancyGrid& occupied) {
  const GridSpec& spec = occupied.spec();
  if (spec.width != spec_.width || spec.height != spec_.height) {
    throw NavConfigError("configuration space and occupancy grid differ in size");
  }
  const int side = 2 * kernel_radius_ + 1;
  cv::Mat source(spec_.height, spec_.width, CV_8U, const_cast<std::uint8_t*>(occupied.cells().data()));
  cv::Mat binary;
  cv::compare(source, 0, binary, cv::CMP_NE);  // 255 where occupied
  std::fill(some_heading_free_.begin(), some_heading_free_.end(), 0);
  for (int layer = 0; layer < distinct_; ++layer) {
    cv::Mat kernel(side, side, CV_8U, kernels_[layer].data());
    cv::Mat target(spec_.height, spec_.width, CV_8U, layers_[layer].data());
    // Outside the map counts as occupied, so no state lets the footprint
    // leave the map.
    cv::dilate(binary, target, kernel, cv::Point(kernel_radius_, kernel_radius_), 1, cv::BORDER_CONSTANT,
               cv::Scalar(255));
    for (int i = 0; i < spec_.size(); ++i) {
      if (layers_[layer][i] == 0) some_heading_free_[i] = 1;
    }
  }
}

int ConfigurationSpace::BucketOf(double yaw) const {
  const int bucket = static_cast<int>(std::lround(yaw / bucket_width_)) % buckets_;
  return bucket < 0 ? bucket + buckets_ : bucket;
}

int ConfigurationSpace::KernelSize(int bucket) const {
  int count = 0;
  for (std::uint8_t v : kernels_[bucket % distinct_]) count += v != 0;
  return count;
}

}  // namespace roboflow::nav
