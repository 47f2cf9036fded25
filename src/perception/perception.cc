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
    ObjectSegmentation segmentation =
        SegmentObjects(cloud, *colour, *result.surface, params.objects, &workspace_);
    result.objects = std::move(segmentation.objects);
    result.object_labels = std::move(segmentation.labels);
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
