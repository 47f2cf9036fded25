#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "roboflow/perception/markers.h"
#include "roboflow/perception/objects.h"
#include "roboflow/perception/point_cloud.h"
#include "roboflow/perception/support_surface.h"
#include "roboflow/render/offscreen_renderer.h"

// Perception from one RGB-D frame of the head camera: the support surface,
// the objects standing on it and the fiducial markers in view, all in the
// robot base frame B. Only rendered pixels are used (actions.md §5); the
// pipeline and its parameters are in docs/perception.md.
namespace roboflow::perception {

struct PerceptionParams {
  double max_range = 3.5;    // m along the optical axis; farther pixels are ignored (Kinect range)
  DepthSmoothing smoothing;  // applied to the depth image before everything else
  // Object segmentation compares neighbouring pixels' colours: a camera's
  // per-pixel colour noise (a few levels) would break surfaces apart, so
  // it sees the colour image through a median filter of this odd aperture
  // (which keeps colour edges sharp); 1 leaves it as it is. Markers are
  // detected on the image as it is.
  int colour_median = 3;
  SurfaceParams surface;
  ObjectParams objects;
  // Objects on the further supports (an open drawer's floor, a second
  // table): `objects` with the support's own walls dropped and a rim in
  // front handled (docs/perception.md, several supports); false: only the
  // support surface is segmented.
  bool further_supports = true;
  double further_span_fraction = 0.8;  // ObjectParams::max_span_fraction for them
  MarkerParams markers;
};

enum class PerceptionStatus {
  kOk,                // support surface found; objects and markers valid
  kNoSupportSurface,  // no table in view: no objects, markers still valid
  kInvalidInput,      // frame inconsistent (sizes, intrinsics, mask); nothing perceived
  kRenderFailed,      // PerceiveFrom only: the renderer threw; nothing perceived
};

const char* ToString(PerceptionStatus status);

struct Perception {
  PerceptionStatus status = PerceptionStatus::kOk;
  std::string message;  // why, when status is not kOk
  std::optional<SupportSurface> surface;
  // Every support objects were looked for on: supports[0] is `surface`, then
  // the further supports (PerceivedObject::support indexes this).
  std::vector<SupportSurface> supports;
  // Those on the support surface first, nearest first, then those on each
  // further support in turn, nearest first.
  std::vector<PerceivedObject> objects;
  std::vector<PerceivedMarker> markers;
  // Per pixel: index into objects or -1 (for debugging pictures and tests).
  std::vector<int> object_labels;
};

// Perceives frames with fixed parameters, keeping its image-sized buffers
// from one frame to the next (one per simulation run; not thread-safe).
class Perceiver {
 public:
  explicit Perceiver(PerceptionParams params = {}) : params_(std::move(params)) {}

  // Perceives one frame. X_WB is the robot base's pose in the world (what
  // the robot knows from odometry); the frame's camera pose X_WC comes with
  // it. `ignore_mask`: optional CV_8UC1 image of the frame's size; non-zero
  // pixels are left out (a self-filter for the robot's own body). Never
  // throws: bad input is kInvalidInput with the reason.
  Perception Perceive(const render::RgbdFrame& frame, const Eigen::Isometry3d& X_WB,
                      const cv::Mat& ignore_mask = {});
  // Renders `camera` (normally NamedCamera{"head_camera"}) at `size` and
  // perceives the frame. `data` must be current (mj_forward). Never throws:
  // renderer errors give kRenderFailed with the renderer's message.
  Perception PerceiveFrom(render::OffscreenRenderer& renderer, const mjData& data,
                          const render::CameraSpec& camera, render::ImageSize size,
                          const Eigen::Isometry3d& X_WB);

  const PerceptionParams& params() const { return params_; }

 private:
  // Objects on search.further's planes into result (after the support
  // surface's objects, labels and supports are in it).
  void AddFurtherSupports(SurfaceSearch& search, const render::RgbImage& colour, Perception& result);
  // params_.objects with the further supports' rules (walls, a rim in front).
  ObjectParams FurtherObjectParams() const;

  PerceptionParams params_;
  render::DepthImage smoothed_;  // the frame's depth after params_.smoothing
  render::RgbImage median_;      // the frame's colour after params_.colour_median
  OrganizedCloud cloud_;
  SegmentationWorkspace workspace_;
};

// One-off forms of the Perceiver's methods (allocate their buffers per call).
Perception Perceive(const render::RgbdFrame& frame, const Eigen::Isometry3d& X_WB,
                    const PerceptionParams& params = {}, const cv::Mat& ignore_mask = {});

Perception PerceiveFrom(render::OffscreenRenderer& renderer, const mjData& data,
                        const render::CameraSpec& camera, render::ImageSize size,
                        const Eigen::Isometry3d& X_WB, const PerceptionParams& params = {});

}  // namespace roboflow::perception
