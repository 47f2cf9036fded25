#include "roboflow/render/offscreen_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/render/gl_context.h"

namespace roboflow::render {
namespace {

static_assert(mjNGROUP == 6, "RenderSettings group masks assume MuJoCo's 6 groups");

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::string CameraNames(const mjModel& model) {
  if (model.ncam == 0) return "(none)";
  std::string names;
  for (int i = 0; i < model.ncam; ++i) {
    if (!names.empty()) names += ", ";
    const char* name = mj_id2name(&model, mjOBJ_CAMERA, i);
    names += name != nullptr ? fmt::format("\"{}\"", name) : fmt::format("#{} (unnamed)", i);
  }
  return names;
}

std::string Describe(const CameraSpec& camera) {
  return std::visit(
      [](const auto& spec) -> std::string {
        using Spec = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<Spec, NamedCamera>) {
          return fmt::format("camera \"{}\"", spec.name);
        } else if constexpr (std::is_same_v<Spec, LookAtCamera>) {
          return fmt::format("look-at camera at ({}, {}, {})", spec.p_WEye.x(), spec.p_WEye.y(),
                             spec.p_WEye.z());
        } else {
          return "default free camera";
        }
      },
      camera);
}

// An MuJoCo camera for `spec` and the vertical field of view it renders with.
struct ResolvedCamera {
  mjvCamera camera;
  double fovy_deg = 45.0;
};

ResolvedCamera Resolve(const mjModel& model, const CameraSpec& spec) {
  ResolvedCamera resolved;
  mjv_defaultCamera(&resolved.camera);
  if (const auto* named = std::get_if<NamedCamera>(&spec)) {
    const int id = mj_name2id(&model, mjOBJ_CAMERA, named->name.c_str());
    if (id < 0) {
      throw RenderError(
          fmt::format("unknown camera \"{}\"; the model's cameras are: {}", named->name, CameraNames(model)));
    }
    resolved.camera.type = mjCAMERA_FIXED;
    resolved.camera.fixedcamid = id;
    resolved.fovy_deg = model.cam_fovy[id];
  } else if (const auto* look_at = std::get_if<LookAtCamera>(&spec)) {
    if (!look_at->p_WEye.allFinite() || !look_at->p_WTarget.allFinite()) {
      throw RenderError("look-at camera: eye and target must be finite");
    }
    if (!(look_at->fovy_deg > 0.0 && look_at->fovy_deg < 180.0)) {
      throw RenderError(
          fmt::format("look-at camera: fovy must be in (0, 180) degrees, got {}", look_at->fovy_deg));
    }
    const Eigen::Vector3d p_EyeTarget_W = look_at->p_WTarget - look_at->p_WEye;
    const double distance = p_EyeTarget_W.norm();
    if (distance < 1e-6) {
      throw RenderError("look-at camera: eye and target are the same point; the view direction is undefined");
    }
    // MuJoCo's free camera is an orbit: it looks at `lookat` from `distance`
    // along forward = (cos e cos a, cos e sin a, sin e), keeping the horizon
    // level, which is what a look-at camera with world-up +z is.
    resolved.camera.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) resolved.camera.lookat[i] = look_at->p_WTarget[i];
    resolved.camera.distance = distance;
    resolved.camera.azimuth = std::atan2(p_EyeTarget_W.y(), p_EyeTarget_W.x()) * kRadToDeg;
    resolved.camera.elevation = std::asin(std::clamp(p_EyeTarget_W.z() / distance, -1.0, 1.0)) * kRadToDeg;
    resolved.fovy_deg = look_at->fovy_deg;
  } else {
    mjv_defaultFreeCamera(&model, &resolved.camera);
    resolved.fovy_deg = model.vis.global.fovy;
  }
  return resolved;
}

void CheckSize(ImageSize size, int max_side) {
  if (size.width <= 0 || size.height <= 0) {
    throw RenderError(
        fmt::format("image size must be positive in both dimensions, got {}x{}", size.width, size.height));
  }
  if (size.width > max_side || size.height > max_side) {
    throw RenderError(fmt::format("image size {}x{} exceeds the GL limit of {} pixels per side", size.width,
                                  size.height, max_side));
  }
}

}  // namespace

RenderSettings RenderSettings::For(RenderPreset preset) {
  RenderSettings settings;
  if (preset == RenderPreset::kReport) {
    settings.multisamples = 4;
    // 4 MB of GL texture; 2048 (16 MB, in every worker that draws trace
    // images) gave only slightly sharper shadow edges (docs/rendering.md).
    settings.shadow_map_size = 1024;
    settings.shadows = true;
    settings.reflections = true;
    settings.skybox = true;
    settings.haze = true;
  }
  return settings;
}

class OffscreenRenderer::Impl {
 public:
  Impl(const mjModel& model, const RenderSettings& settings) : model_(&model), settings_(settings) {
    core::InstallMujocoHandlers();
    if (settings.multisamples < 0) {
      throw RenderError(fmt::format("multisamples must be >= 0, got {}", settings.multisamples));
    }
    if (settings.shadow_map_size <= 0) {
      throw RenderError(fmt::format("shadow_map_size must be positive, got {}", settings.shadow_map_size));
    }
    const GlContext& gl = GlContext::Acquire();
    // MuJoCo would silently clamp the samples to what GL offers.
    if (settings.multisamples > gl.max_samples()) {
      throw RenderError(fmt::format("multisamples {} exceeds the GL context's maximum of {} ({})",
                                    settings.multisamples, gl.max_samples(), gl.renderer()));
    }
    mjv_defaultOption(&option_);
    for (int i = 0; i < mjNGROUP; ++i) {
      option_.geomgroup[i] = settings.geom_groups[static_cast<std::size_t>(i)] ? 1 : 0;
      option_.sitegroup[i] = settings.site_groups[static_cast<std::size_t>(i)] ? 1 : 0;
    }
    mjv_defaultPerturb(&perturb_);
    mjv_defaultScene(&scene_);
    mjr_defaultContext(&context_);
    // Room for every model geom and site, the capsules of wrapped tendons and
    // a margin for decorations, so that mjv_updateScene never runs out of
    // geoms (it would raise a warning on the caller's data).
    const int max_geoms = model.ngeom + model.nsite + 2 * model.nwrap + model.ntendon + model.ncam +
                          model.nlight + model.nbody + 100;
    try {
      mjv_makeScene(&model, &scene_, max_geoms);
    } catch (const core::MujocoError& error) {
      mjv_freeScene(&scene_);
      throw RenderError(fmt::format("cannot make a MuJoCo scene: {}", error.what()));
    }
    try {
      MakeContext({std::max(model.vis.global.offwidth, 1), std::max(model.vis.global.offheight, 1)});
    } catch (...) {
      mjv_freeScene(&scene_);
      throw;
    }
  }

  ~Impl() {
    // GL resources belong to the process's context; free them only where it
    // is current (a renderer destroyed on another thread or after a fork
    // leaks them instead of calling GL without a context).
    bool gl_usable = true;
    try {
      GlContext::Acquire();
    } catch (const RenderError&) {
      gl_usable = false;
    }
    if (gl_usable) mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
  }

  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  const RenderSettings& settings() const { return settings_; }
  ImageSize buffer_size() const { return {context_.offWidth, context_.offHeight}; }

  CameraView View(const mjData& data, const CameraSpec& spec, ImageSize size) {
    CheckSize(size, GlContext::Acquire().max_image_side());
    ResolvedCamera resolved = Resolve(*model_, spec);
    // mjv_updateCamera only fills scene_.camera; data is read, never written.
    mjv_updateCamera(model_, const_cast<mjData*>(&data), &resolved.camera, &scene_);
    return FinishCamera(resolved.fovy_deg, size);
  }

  RgbdFrame Render(const mjData& data, const CameraSpec& spec, ImageSize size) {
    RgbdFrame frame;
    frame.camera = Draw(data, spec, size, /*segmentation=*/false);
    ReadBack(size, /*with_depth=*/true);
    frame.rgb = FlippedRgb(size);
    frame.depth.width = size.width;
    frame.depth.height = size.height;
    frame.depth.metres.resize(static_cast<std::size_t>(size.width) * size.height);
    // The depth buffer holds d in [0, 1], non-linear in distance; invert
    // MuJoCo's perspective projection with the near/far planes it used.
    const double near = scene_.camera[0].frustum_near;
    const double far = scene_.camera[0].frustum_far;
    // MuJoCo draws the sky as a box around the camera at 0.7 of the far
    // plane, into the depth buffer. Its depth along the optical axis is at
    // least 0.7 far times the cosine of the ray's angle off the axis, above
    // half the far plane for views up to 88 degrees across the diagonal;
    // a model's own geometry lies within its extent, 25 times closer than
    // that (the far plane is 50 extents). So with the sky drawn, anything
    // beyond half the far plane is sky: no surface, as without a sky.
    const double sky_depth = SkyDrawn() ? 0.5 * far : std::numeric_limits<double>::infinity();
    for (int v = 0; v < size.height; ++v) {
      const float* gl_row =
          depth_scratch_.data() + static_cast<std::size_t>(size.height - 1 - v) * size.width;
      float* row = frame.depth.metres.data() + static_cast<std::size_t>(v) * size.width;
      for (int u = 0; u < size.width; ++u) {
        const double d = gl_row[u];
        const double metres = near / (1.0 - d * (1.0 - near / far));
        row[u] = d >= 1.0 || metres > sky_depth ? DepthImage::kNoSurface : static_cast<float>(metres);
      }
    }
    return frame;
  }

  bool SkyDrawn() const {
    if (!scene_.flags[mjRND_SKYBOX]) return false;
    for (int i = 0; i < model_->ntex; ++i) {
      if (model_->tex_type[i] == mjTEXTURE_SKYBOX) return true;
    }
    return false;
  }

  RgbImage RenderRgb(const mjData& data, const CameraSpec& spec, ImageSize size) {
    Draw(data, spec, size, /*segmentation=*/false);
    ReadBack(size, /*with_depth=*/false);
    return FlippedRgb(size);
  }

  SegmentationImage RenderSegmentation(const mjData& data, const CameraSpec& spec, ImageSize size) {
    if (settings_.multisamples > 0) {
      throw RenderError(fmt::format(
          "segmentation needs a renderer without multisampling (this one has {} samples, which blend "
          "the id colours of neighbouring geoms); use the perception preset",
          settings_.multisamples));
    }
    Draw(data, spec, size, /*segmentation=*/true);
    ReadBack(size, /*with_depth=*/false);
    SegmentationImage image;
    image.width = size.width;
    image.height = size.height;
    image.geom_ids.resize(static_cast<std::size_t>(size.width) * size.height);
    for (int v = 0; v < size.height; ++v) {
      const std::uint8_t* gl_row =
          rgb_scratch_.data() + static_cast<std::size_t>(size.height - 1 - v) * size.width * 3;
      for (int u = 0; u < size.width; ++u) {
        const std::uint8_t* pixel = gl_row + static_cast<std::size_t>(u) * 3;
        // mjRND_IDCOLOR paints scene geom i with colour i + 1 (0 = nothing).
        const int scene_index = pixel[0] + 256 * pixel[1] + 65536 * pixel[2] - 1;
        int geom_id = SegmentationImage::kNoGeom;
        if (scene_index >= 0 && scene_index < scene_.ngeom &&
            scene_.geoms[scene_index].objtype == mjOBJ_GEOM) {
          geom_id = scene_.geoms[scene_index].objid;
        }
        image.geom_ids[static_cast<std::size_t>(v) * size.width + u] = geom_id;
      }
    }
    return image;
  }

 private:
  // Builds MuJoCo's GL resources with an offscreen buffer of `buffer`. The
  // buffer size, multisampling and shadow map size are read by
  // mjr_makeContext from the model's visual settings, so it gets a shallow
  // copy of the model struct with those changed: the arrays stay the
  // caller's (mjr_makeContext only reads them) and the caller's model is
  // untouched.
  void MakeContext(ImageSize buffer) {
    mjModel settings_model = *model_;
    settings_model.vis.global.offwidth = buffer.width;
    settings_model.vis.global.offheight = buffer.height;
    settings_model.vis.quality.offsamples = settings_.multisamples;
    settings_model.vis.quality.shadowsize = settings_.shadow_map_size;
    mjr_freeContext(&context_);
    try {
      mjr_makeContext(&settings_model, &context_, mjFONTSCALE_100);
    } catch (const core::MujocoError& error) {
      mjr_freeContext(&context_);
      throw RenderError(
          fmt::format("cannot make MuJoCo's GL context ({}x{} offscreen buffer, {} samples): {}",
                      buffer.width, buffer.height, settings_.multisamples, error.what()));
    }
    if (context_.offWidth < buffer.width || context_.offHeight < buffer.height) {
      const ImageSize made{context_.offWidth, context_.offHeight};
      mjr_freeContext(&context_);
      throw RenderError(fmt::format("MuJoCo made a {}x{} offscreen buffer, {}x{} was asked for", made.width,
                                    made.height, buffer.width, buffer.height));
    }
  }

  void EnsureBuffer(ImageSize size) {
    if (size.width <= context_.offWidth && size.height <= context_.offHeight) return;
    MakeContext({std::max(size.width, context_.offWidth), std::max(size.height, context_.offHeight)});
  }

  // The camera as MuJoCo placed it in scene_.camera, with the projection set
  // from fovy so that the intrinsics below are exactly what is drawn.
  CameraView FinishCamera(double fovy_deg, ImageSize size) {
    const double half_height_ratio = std::tan(0.5 * fovy_deg / kRadToDeg);
    for (mjvGLCamera& gl_camera : scene_.camera) {
      gl_camera.frustum_center = 0.0f;
      gl_camera.frustum_top = static_cast<float>(gl_camera.frustum_near * half_height_ratio);
      gl_camera.frustum_bottom = -gl_camera.frustum_top;
    }
    mjtNum p_WCamera[3];
    mjtNum forward_W[3];
    mjtNum up_W[3];
    mjv_cameraInModel(p_WCamera, forward_W, up_W, &scene_);
    const Eigen::Vector3d forward = Eigen::Vector3d(forward_W[0], forward_W[1], forward_W[2]).normalized();
    Eigen::Vector3d up(up_W[0], up_W[1], up_W[2]);
    up = (up - up.dot(forward) * forward).normalized();
    CameraView view;
    view.intrinsics = CameraIntrinsics::FromFovy(fovy_deg, size.width, size.height);
    view.X_WC.linear().col(0) = forward.cross(up);
    view.X_WC.linear().col(1) = up;
    view.X_WC.linear().col(2) = -forward;
    view.X_WC.translation() = Eigen::Vector3d(p_WCamera[0], p_WCamera[1], p_WCamera[2]);
    return view;
  }

  CameraView Draw(const mjData& data, const CameraSpec& spec, ImageSize size, bool segmentation) {
    CheckSize(size, GlContext::Acquire().max_image_side());
    ResolvedCamera resolved = Resolve(*model_, spec);
    try {
      EnsureBuffer(size);
      // mjv_updateScene takes mutable data only to count a full scene as a
      // warning; the scene is sized so that it cannot fill up.
      mjv_updateScene(model_, const_cast<mjData*>(&data), &option_, &perturb_, &resolved.camera, mjCAT_ALL,
                      &scene_);
    } catch (const core::MujocoError& error) {
      throw RenderError(fmt::format("cannot render {}: {}", Describe(spec), error.what()));
    }
    CameraView view = FinishCamera(resolved.fovy_deg, size);
    scene_.flags[mjRND_SHADOW] = settings_.shadows && !segmentation;
    scene_.flags[mjRND_REFLECTION] = settings_.reflections && !segmentation;
    scene_.flags[mjRND_SKYBOX] = settings_.skybox && !segmentation;
    scene_.flags[mjRND_HAZE] = settings_.haze && !segmentation;
    scene_.flags[mjRND_FOG] = 0;
    scene_.flags[mjRND_WIREFRAME] = 0;
    scene_.flags[mjRND_SEGMENT] = segmentation;
    scene_.flags[mjRND_IDCOLOR] = segmentation;
    const mjrRect viewport{0, 0, size.width, size.height};
    try {
      mjr_setBuffer(mjFB_OFFSCREEN, &context_);
      mjr_render(viewport, &scene_, &context_);
    } catch (const core::MujocoError& error) {
      throw RenderError(fmt::format("cannot render {}: {}", Describe(spec), error.what()));
    }
    return view;
  }

  void ReadBack(ImageSize size, bool with_depth) {
    const std::size_t pixels = static_cast<std::size_t>(size.width) * size.height;
    rgb_scratch_.resize(pixels * 3);
    if (with_depth) depth_scratch_.resize(pixels);
    const mjrRect viewport{0, 0, size.width, size.height};
    mjr_readPixels(rgb_scratch_.data(), with_depth ? depth_scratch_.data() : nullptr, viewport, &context_);
  }

  // GL rows come bottom first; images are top row first.
  RgbImage FlippedRgb(ImageSize size) const {
    RgbImage image;
    image.width = size.width;
    image.height = size.height;
    image.pixels.resize(static_cast<std::size_t>(size.width) * size.height * 3);
    const std::size_t row_bytes = static_cast<std::size_t>(size.width) * 3;
    for (int v = 0; v < size.height; ++v) {
      std::memcpy(image.pixels.data() + static_cast<std::size_t>(v) * row_bytes,
                  rgb_scratch_.data() + static_cast<std::size_t>(size.height - 1 - v) * row_bytes, row_bytes);
    }
    return image;
  }

  const mjModel* model_;
  RenderSettings settings_;
  mjvOption option_;
  mjvPerturb perturb_;
  mjvScene scene_;
  mjrContext context_;
  std::vector<std::uint8_t> rgb_scratch_;
  std::vector<float> depth_scratch_;
};

OffscreenRenderer::OffscreenRenderer(const mjModel& model, RenderPreset preset)
    : OffscreenRenderer(model, RenderSettings::For(preset)) {}

OffscreenRenderer::OffscreenRenderer(const mjModel& model, const RenderSettings& settings)
    : impl_(std::make_unique<Impl>(model, settings)) {}

OffscreenRenderer::~OffscreenRenderer() = default;
OffscreenRenderer::OffscreenRenderer(OffscreenRenderer&&) noexcept = default;
OffscreenRenderer& OffscreenRenderer::operator=(OffscreenRenderer&&) noexcept = default;

RgbdFrame OffscreenRenderer::Render(const mjData& data, const CameraSpec& camera, ImageSize size) {
  return impl_->Render(data, camera, size);
}

RgbImage OffscreenRenderer::RenderRgb(const mjData& data, const CameraSpec& camera, ImageSize size) {
  return impl_->RenderRgb(data, camera, size);
}

SegmentationImage OffscreenRenderer::RenderSegmentation(const mjData& data, const CameraSpec& camera,
                                                        ImageSize size) {
  return impl_->RenderSegmentation(data, camera, size);
}

CameraView OffscreenRenderer::View(const mjData& data, const CameraSpec& camera, ImageSize size) {
  return impl_->View(data, camera, size);
}

const RenderSettings& OffscreenRenderer::settings() const { return impl_->settings(); }

ImageSize OffscreenRenderer::buffer_size() const { return impl_->buffer_size(); }

}  // namespace roboflow::render
