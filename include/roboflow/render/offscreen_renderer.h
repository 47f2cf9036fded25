#pragma once

#include <array>
#include <memory>

#include <mujoco/mujoco.h>

#include "roboflow/render/camera.h"
#include "roboflow/render/image.h"
#include "roboflow/render/render_error.h"

namespace roboflow::render {

enum class RenderPreset {
  // What the robot's perception sees: no shadows, reflections or haze, no
  // multisampling, a tiny shadow map. The fast one (see docs/rendering.md).
  // The sky is drawn: it has a colour and no depth, so it gives pictures a
  // backdrop without giving perception a surface.
  kPerception,
  // Pictures for people: shadows, reflections, skybox, 4x multisampling.
  kReport,
};

struct RenderSettings {
  // Fixed for the renderer's lifetime (they size MuJoCo's GL buffers):
  int multisamples = 0;      // offscreen MSAA samples (MJCF quality/offsamples)
  int shadow_map_size = 64;  // side of the shadow map texture (quality/shadowsize)
  // Effects, per frame:
  bool shadows = false;
  bool reflections = false;
  bool skybox = true;  // drawn only when the model has a skybox texture
  bool haze = false;
  // Geom and site groups drawn (mjvOption geomgroup / sitegroup). Sites are
  // markers for people, not things a camera sees, so none by default.
  std::array<bool, 6> geom_groups = {true, true, true, false, false, false};
  std::array<bool, 6> site_groups = {false, false, false, false, false, false};

  static RenderSettings For(RenderPreset preset);
};

// One RGB-D picture and the camera it was taken with.
struct RgbdFrame {
  RgbImage rgb;
  DepthImage depth;
  CameraView camera;
};

// Renders one MuJoCo model through any camera at any resolution, headless
// (OSMesa), in the process's GlContext. One renderer per model; it keeps
// MuJoCo's GL resources for that model (meshes, textures, offscreen buffer)
// and a scene. Use it only on the process's rendering thread (see
// GlContext). Every method throws RenderError on failure, with a message that
// says what to fix; nothing here aborts the process.
class OffscreenRenderer {
 public:
  // `model` must outlive the renderer and keep its sizes (any mjData rendered
  // must belong to it). The model is not modified: buffer sizes and
  // multisampling are applied to a private shallow copy used only to build
  // MuJoCo's GL context.
  explicit OffscreenRenderer(const mjModel& model, RenderPreset preset = RenderPreset::kPerception);
  OffscreenRenderer(const mjModel& model, const RenderSettings& settings);
  ~OffscreenRenderer();
  OffscreenRenderer(OffscreenRenderer&&) noexcept;
  OffscreenRenderer& operator=(OffscreenRenderer&&) noexcept;
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Colour and metric depth of `data`'s state seen through `camera`. The
  // offscreen buffer grows when `size` exceeds it (rebuilding MuJoCo's GL
  // context once). `data` is not modified.
  RgbdFrame Render(const mjData& data, const CameraSpec& camera, ImageSize size);
  // Colour only (skips reading depth back).
  RgbImage RenderRgb(const mjData& data, const CameraSpec& camera, ImageSize size);
  // Which model geom each pixel shows. Ground truth for tests and reports
  // only. Needs a renderer without multisampling (edge pixels would blend ids).
  SegmentationImage RenderSegmentation(const mjData& data, const CameraSpec& camera, ImageSize size);
  // Intrinsics and pose `camera` would have, without rendering.
  CameraView View(const mjData& data, const CameraSpec& camera, ImageSize size);

  const RenderSettings& settings() const;
  // Current size of the offscreen buffer; images up to this size render
  // without rebuilding.
  ImageSize buffer_size() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roboflow::render
