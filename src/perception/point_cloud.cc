#include "roboflow/perception/point_cloud.h"

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace roboflow::perception {

OrganizedCloud MakeCloud(const render::DepthImage& depth, const render::CameraView& camera,
                         const Eigen::Isometry3d& X_WB, double max_range_m, const cv::Mat& ignore_mask) {
  OrganizedCloud cloud;
  MakeCloud(depth, camera, X_WB, max_range_m, ignore_mask, cloud);
  return cloud;
}

void MakeCloud(const render::DepthImage& depth, const render::CameraView& camera,
               const Eigen::Isometry3d& X_WB, double max_range_m, const cv::Mat& ignore_mask,
               OrganizedCloud& cloud) {
  const render::CameraIntrinsics& k = camera.intrinsics;
  if (depth.width <= 0 || depth.height <= 0 ||
      depth.metres.size() != static_cast<std::size_t>(depth.width) * depth.height) {
    throw std::invalid_argument(
        fmt::format("depth image {}x{} holds {} values", depth.width, depth.height, depth.metres.size()));
  }
  if (k.width != depth.width || k.height != depth.height) {
    throw std::invalid_argument(fmt::format("camera intrinsics are for {}x{} but the depth image is {}x{}",
                                            k.width, k.height, depth.width, depth.height));
  }
  if (!(k.fx > 0) || !(k.fy > 0)) {
    throw std::invalid_argument(fmt::format("focal lengths must be positive, got fx {} fy {}", k.fx, k.fy));
  }
  if (!ignore_mask.empty() && (ignore_mask.type() != CV_8UC1 || ignore_mask.cols != depth.width ||
                               ignore_mask.rows != depth.height)) {
    throw std::invalid_argument(fmt::format("ignore mask must be CV_8UC1 {}x{}, got type {} {}x{}",
                                            depth.width, depth.height, ignore_mask.type(), ignore_mask.cols,
                                            ignore_mask.rows));
  }

  cloud.width = depth.width;
  cloud.height = depth.height;
  const std::size_t n = depth.metres.size();
  cloud.p_B.resize(n);
  cloud.depth.assign(n, 0.0f);
  cloud.valid.assign(n, 0);
  cloud.X_BC = X_WB.inverse() * camera.X_WC;
  cloud.fx = k.fx;

  // Optical frame O (x right, y down, z forward) to B, in float: points are
  // within a few metres, float keeps sub-micrometre resolution there.
  const Eigen::Isometry3d X_BO = X_WB.inverse() * camera.X_WO();
  const Eigen::Matrix3f R_BO = X_BO.linear().cast<float>();
  const Eigen::Vector3f p_BO = X_BO.translation().cast<float>();
  std::vector<float> ray_x(static_cast<std::size_t>(cloud.width));
  for (int u = 0; u < cloud.width; ++u)
    ray_x[static_cast<std::size_t>(u)] = static_cast<float>((u - k.cx) / k.fx);
  const float max_range = static_cast<float>(max_range_m);
  for (int v = 0; v < cloud.height; ++v) {
    const float ray_y = static_cast<float>((v - k.cy) / k.fy);
    const std::uint8_t* ignore = ignore_mask.empty() ? nullptr : ignore_mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < cloud.width; ++u) {
      const std::size_t i = cloud.Index(u, v);
      const float z = depth.metres[i];
      if (!(z > 0.0f)) continue;
      // Points are kept even where they are not valid (masked out, beyond
      // range): occlusion checks still need to know what is in front.
      const Eigen::Vector3f p_O(ray_x[static_cast<std::size_t>(u)] * z, ray_y * z, z);
      cloud.p_B[i] = R_BO * p_O + p_BO;
      cloud.depth[i] = z;
      cloud.valid[i] = (z <= max_range && (ignore == nullptr || ignore[u] == 0)) ? 1 : 0;
    }
  }
}

void SmoothDepth(const render::DepthImage& depth, const DepthSmoothing& params,
                 render::DepthImage& smoothed) {
  const int w = depth.width, h = depth.height;
  if (w < 0 || h < 0 || depth.metres.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {
    throw std::invalid_argument(fmt::format("depth image {}x{} has {} values", w, h, depth.metres.size()));
  }
  if (params.radius < 0 || !(params.gate_abs >= 0.0) || !(params.gate_quadratic >= 0.0)) {
    throw std::invalid_argument(
        fmt::format("depth smoothing needs radius >= 0 and gates >= 0, not {}, {}, {}", params.radius,
                    params.gate_abs, params.gate_quadratic));
  }
  smoothed.width = w;
  smoothed.height = h;
  smoothed.metres.assign(depth.metres.begin(), depth.metres.end());
  const int r = params.radius;
  if (r == 0) return;
  // Half the window's offsets: each stands for itself and its mirror image.
  std::vector<std::pair<int, int>> half;
  for (int dv = 0; dv <= r; ++dv) {
    for (int du = -r; du <= r; ++du) {
      if (dv > 0 || du > 0) half.emplace_back(du, dv);
    }
  }
  const float gate_abs = static_cast<float>(params.gate_abs);
  const float gate_quadratic = static_cast<float>(params.gate_quadratic);
  const float* in = depth.metres.data();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float z = in[static_cast<std::size_t>(v) * w + u];
      if (!(z > 0.0f)) continue;
      const float gate = gate_abs + gate_quadratic * z * z;
      float inverse_sum = 1.0f / z;
      int count = 1;
      for (const auto& [du, dv] : half) {
        const int ua = u + du, va = v + dv, ub = u - du, vb = v - dv;
        if (ua < 0 || ua >= w || ub < 0 || ub >= w || va >= h || vb < 0) continue;
        const float a = in[static_cast<std::size_t>(va) * w + ua];
        const float b = in[static_cast<std::size_t>(vb) * w + ub];
        if (!(a > 0.0f) || !(b > 0.0f) || std::abs(a - z) > gate || std::abs(b - z) > gate) continue;
        inverse_sum += 1.0f / a + 1.0f / b;
        count += 2;
      }
      smoothed.metres[static_cast<std::size_t>(v) * w + u] = static_cast<float>(count) / inverse_sum;
    }
  }
}

}  // namespace roboflow::perception
