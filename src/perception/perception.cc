#include "roboflow/perception/perception.h"

#include <exception>
#include <utility>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "roboflow/render/render_error.h"

namespace roboflow::perception {

const char* ToString(PerceptionStatus status) {
  switch (status) {
    case PerceptionStatus::kOk:
      return "ok";
    case PerceptionStatus::kNoSupportSurface:
      return "no_support_surface";
    case PerceptionStatus::kInvalidInput:
      return "invalid_input";
    case PerceptionStatus::kRenderFailed:
      return "render_failed";
  }
  return "unknown";
}

namespace {

// Whether a plane is the top of an object already perceived (a box's lid,
// a bin's floor): its footprint's centre over the object's box and its
// height within the object's vertical extent.
bool IsObjectTop(const SupportSurface& plane, const std::vector<PerceivedObject>& objects) {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& corner : plane.hull_B) centre += corner;
  centre /= static_cast<double>(plane.hull_B.size());
  constexpr double kMargin = 0.01;
  for (const PerceivedObject& object : objects) {
    const Eigen::Vector3d c_L = object.X_BL.inverse() * Eigen::Vector3d(centre.x(), centre.y(), plane.height);
    if (std::abs(c_L.x()) <= object.dims[1] / 2 + kMargin &&
        std::abs(c_L.y()) <= object.dims[1] / 2 + kMargin &&
        std::abs(c_L.z()) <= object.dims[2] / 2 + kMargin) {
      return true;
    }
  }
  return false;
}

// Whether `upper` lies over part of `lower` and reaches beyond it: a
// cabinet's top over its open drawer's floor, a shelf over another; not the
// top of an object standing on `lower` (inside lower's footprint).
bool Over(const SupportSurface& upper, const SupportSurface& lower) {
  constexpr double kBeyond = 0.02;
  bool overlaps = false, beyond = false;
  for (const Eigen::Vector2d& corner : upper.hull_B) {
    const double inside = lower.InsideDistance(corner);
    overlaps = overlaps || inside > 0;
    beyond = beyond || inside < -kBeyond;
  }
  for (const Eigen::Vector2d& corner : lower.hull_B) overlaps = overlaps || upper.InsideDistance(corner) > 0;
  return overlaps && beyond;
}

}  // namespace

ObjectParams Perceiver::FurtherObjectParams() const {
  ObjectParams further = params_.objects;
  further.max_span_fraction = params_.further_span_fraction;
  further.side_face_occlusion_keeps_outline = true;
  return further;
}

void Perceiver::AddFurtherSupports(SurfaceSearch& search, const render::RgbImage& colour,
                                   Perception& result) {
  const ObjectParams further = FurtherObjectParams();
  for (int index : search.further) {
    const SupportSurface& plane = search.planes[static_cast<std::size_t>(index)];
    if (IsObjectTop(plane, result.objects)) continue;
    std::vector<const SupportSurface*> higher;
    for (const SupportSurface& other : result.supports) {
      if (other.height > plane.height) higher.push_back(&other);
    }
    for (int other : search.further) {
      const SupportSurface& candidate = search.planes[static_cast<std::size_t>(other)];
      if (other != index && candidate.height > plane.height) higher.push_back(&candidate);
    }
    ObjectSegmentation segmentation = SegmentObjects(cloud_, colour, plane, further, &workspace_, higher);
    const int support = static_cast<int>(result.supports.size());
    result.supports.push_back(plane);
    for (std::size_t k = 0; k < segmentation.objects.size(); ++k) {
      // A cluster already an object of an earlier support (a plane over
      // the same region) is not a second object.
      int shared = 0, pixels = 0;
      for (std::size_t i = 0; i < segmentation.labels.size(); ++i) {
        if (segmentation.labels[i] != static_cast<int>(k)) continue;
        ++pixels;
        if (result.object_labels[i] >= 0) ++shared;
      }
      if (2 * shared > pixels) continue;
      const int label = static_cast<int>(result.objects.size());
      for (std::size_t i = 0; i < segmentation.labels.size(); ++i) {
        if (segmentation.labels[i] == static_cast<int>(k) && result.object_labels[i] < 0) {
          result.object_labels[i] = label;
        }
      }
      PerceivedObject object = std::move(segmentation.objects[k]);
      object.support = support;
      result.objects.push_back(std::move(object));
    }
  }
}

Perception Perceiver::Perceive(const render::RgbdFrame& frame, const Eigen::Isometry3d& X_WB,
                               const cv::Mat& ignore_mask) {
  const PerceptionParams& params = params_;
  Perception result;
  try {
    if (frame.rgb.width != frame.depth.width || frame.rgb.height != frame.depth.height) {
      throw std::invalid_argument(fmt::format("colour image {}x{} and depth image {}x{} differ in size",
                                              frame.rgb.width, frame.rgb.height, frame.depth.width,
                                              frame.depth.height));
    }
    SmoothDepth(frame.depth, params.smoothing, smoothed_);
    MakeCloud(smoothed_, frame.camera, X_WB, params.max_range, ignore_mask, cloud_);
    const OrganizedCloud& cloud = cloud_;
    result.markers = DetectMarkers(frame.rgb, &smoothed_, frame.camera, X_WB, params.markers);
    SurfaceSearch search = FindSupportSurface(cloud, params.surface);
    if (search.chosen < 0) {
      result.status = PerceptionStatus::kNoSupportSurface;
      result.message = fmt::format(
          "no horizontal surface at least {} m above the floor is in view ({} horizontal "
          "plane(s) found)",
          params.surface.min_height, search.planes.size());
      result.object_labels.assign(cloud.depth.size(), -1);
      return result;
    }
    result.surface = std::move(search.planes[static_cast<std::size_t>(search.chosen)]);
    const render::RgbImage* colour = &frame.rgb;
    if (params.colour_median != 1) {
      if (params.colour_median < 1 || params.colour_median % 2 == 0) {
        throw std::invalid_argument(
            fmt::format("colour_median must be an odd aperture >= 1, not {}", params.colour_median));
      }
      median_.width = frame.rgb.width;
      median_.height = frame.rgb.height;
      median_.pixels.resize(frame.rgb.pixels.size());
      cv::Mat out = median_.AsMat();
      cv::medianBlur(frame.rgb.AsMat(), out, params.colour_median);
      colour = &median_;
    }
    // A support surface under another support (an open drawer's floor
    // bigger in view than the cabinet top over it) is segmented as a further
    // support is: the points of the one above are left to it, its walls
    // dropped. Any other support surface is segmented as it always was.
    std::vector<const SupportSurface*> over;
    if (params.further_supports) {
      for (int index : search.further) {
        const SupportSurface& plane = search.planes[static_cast<std::size_t>(index)];
        if (plane.height > result.surface->height && Over(plane, *result.surface)) over.push_back(&plane);
      }
    }
    ObjectSegmentation segmentation =
        over.empty()
            ? SegmentObjects(cloud, *colour, *result.surface, params.objects, &workspace_)
            : SegmentObjects(cloud, *colour, *result.surface, FurtherObjectParams(), &workspace_, over);
    result.objects = std::move(segmentation.objects);
    result.object_labels = std::move(segmentation.labels);
    result.supports.push_back(*result.surface);
    if (params.further_supports) AddFurtherSupports(search, *colour, result);
  } catch (const std::exception& error) {
    result = Perception{};
    result.status = PerceptionStatus::kInvalidInput;
    result.message = error.what();
  }
  return result;
}

Perception Perceiver::PerceiveFrom(render::OffscreenRenderer& renderer, const mjData& data,
                                   const render::CameraSpec& camera, render::ImageSize size,
                                   const Eigen::Isometry3d& X_WB) {
  render::RgbdFrame frame;
  try {
    frame = renderer.Render(data, camera, size);
  } catch (const render::RenderError& error) {
    Perception result;
    result.status = PerceptionStatus::kRenderFailed;
    result.message = error.what();
    return result;
  }
  return Perceive(frame, X_WB);
}

Perception Perceive(const render::RgbdFrame& frame, const Eigen::Isometry3d& X_WB,
                    const PerceptionParams& params, const cv::Mat& ignore_mask) {
  return Perceiver(params).Perceive(frame, X_WB, ignore_mask);
}

Perception PerceiveFrom(render::OffscreenRenderer& renderer, const mjData& data,
                        const render::CameraSpec& camera, render::ImageSize size,
                        const Eigen::Isometry3d& X_WB, const PerceptionParams& params) {
  return Perceiver(params).PerceiveFrom(renderer, data, camera, size, X_WB);
}

}  // namespace roboflow::perception
