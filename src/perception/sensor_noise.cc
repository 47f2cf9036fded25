#include "roboflow/perception/sensor_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Core>

#include "roboflow/core/random.h"

namespace roboflow::perception {
namespace {

// Round half away from zero (std::lround's rule) without the library call.
int RoundToInt(float x) { return static_cast<int>(x + std::copysign(0.5f, x)); }

// Quantiles of the standard normal at the centres of kTableSize equal
// probability bins, scaled to unit variance: drawing a uniform index gives
// a normal deviate truncated at +-3.5 sigma, from 12 bits and one load
// (Box-Muller's log and sine cost more than the whole rest of the model).
// Found by bisection on erfc, which is exact to the last bits on every
// platform that has it.
std::vector<float> NormalTable() {
  constexpr int kTableSize = KinectNoise::kTableSize;
  std::vector<double> quantiles(kTableSize);
  for (int i = 0; i < kTableSize; ++i) {
    const double p = (i + 0.5) / kTableSize;
    double low = -10.0, high = 10.0;
    for (int k = 0; k < 64; ++k) {
      const double mid = 0.5 * (low + high);
      (0.5 * std::erfc(-mid / std::numbers::sqrt2) < p ? low : high) = mid;
    }
    quantiles[static_cast<std::size_t>(i)] = 0.5 * (low + high);
  }
  // Symmetric about 0 by construction; make the variance exactly 1.
  double squares = 0.0;
  for (int i = 0; i < kTableSize / 2; ++i) {
    const double q = quantiles[static_cast<std::size_t>(i)];
    squares += 2.0 * q * q;
  }
  const double scale = 1.0 / std::sqrt(squares / kTableSize);
  std::vector<float> table(kTableSize);
  for (int i = 0; i < kTableSize / 2; ++i) {
    const float q = static_cast<float>(quantiles[static_cast<std::size_t>(i)] * scale);
    table[static_cast<std::size_t>(i)] = q;
    table[static_cast<std::size_t>(kTableSize - 1 - i)] = -q;
  }
  return table;
}

}  // namespace

const char* ToString(SensorModel model) {
  switch (model) {
    case SensorModel::kKinect:
      return "kinect";
    case SensorModel::kIdeal:
      return "ideal";
  }
  return "unknown";
}

std::optional<SensorModel> ParseSensorModel(std::string_view text) {
  if (text == "kinect") return SensorModel::kKinect;
  if (text == "ideal") return SensorModel::kIdeal;
  return std::nullopt;
}

KinectNoiseParams ScaledNoise(const KinectNoiseParams& params, double scale) {
  if (!(scale >= 0.0) || !std::isfinite(scale))
    throw std::invalid_argument(
        fmt::format("sensor noise scale must be a finite number >= 0, not {}", scale));
  KinectNoiseParams scaled = params;
  for (double* magnitude : {&scaled.axial_a, &scaled.axial_b, &scaled.axial_angle, &scaled.lateral_px,
                            &scaled.lateral_angle_px, &scaled.disparity_step_px, &scaled.colour_sigma}) {
    *magnitude *= scale;
  }
  for (double* probability : {&scaled.edge_dropout, &scaled.grazing_dropout, &scaled.unmeasurable_dropout}) {
    *probability = std::min(1.0, *probability * scale);
  }
  return scaled;
}

KinectNoise::KinectNoise(std::uint64_t seed, KinectNoiseParams params)
    : params_(params), generator_(core::StreamSeed(seed, "sensor:kinect")), normal_table_(NormalTable()) {
  colour_offsets_.resize(kTableSize);
  for (int i = 0; i < kTableSize; ++i) {
    colour_offsets_[static_cast<std::size_t>(i)] = static_cast<std::int16_t>(
        RoundToInt(static_cast<float>(params_.colour_sigma) * normal_table_[static_cast<std::size_t>(i)]));
  }
  // What the model needs of the incidence angle, tabulated over its cosine
  // (acos and the angle terms per pixel would cost more than all the rest):
  // the nearest of kAngleSamples cosines is within 0.7 degrees of the
  // angle near normal incidence, where the angle terms vanish, and within
  // 0.01 degrees beyond 60 degrees, where they matter.
  const double grazing_end = params_.grazing_end_deg * std::numbers::pi / 180.0;
  angle_.resize(kAngleSamples);
  for (int i = 0; i < kAngleSamples; ++i) {
    const double theta = std::acos(static_cast<double>(i) / (kAngleSamples - 1));
    // The lateral spread stops growing where the surface is dropped anyway.
    const double lateral_theta = std::min(theta, grazing_end);
    AngleTerms& terms = angle_[static_cast<std::size_t>(i)];
    terms.theta = static_cast<float>(theta);
    terms.lateral_px = static_cast<float>(params_.lateral_px + params_.lateral_angle_px * lateral_theta /
                                                                   (std::numbers::pi / 2 - lateral_theta));
    terms.axial = static_cast<float>(AxialSigma(1.0, theta) - AxialSigma(1.0, 0.0));
  }
  // Offsets reach 3.5 sigma (the normal table's tails).
  const double widest = params_.lateral_px + params_.lateral_angle_px * std::min(grazing_end, 1.5) /
                                                 (std::numbers::pi / 2 - std::min(grazing_end, 1.5));
  lateral_reach_ = static_cast<int>(std::ceil(3.5 * widest + 0.5));
}

double KinectNoise::AxialSigma(double z, double theta) const {
  const double rest = std::numbers::pi / 2 - theta;
  const double angle = rest > 1e-6 ? theta * theta / (rest * rest) : 1e12;
  return params_.axial_a + params_.axial_b * (z - params_.axial_z0) * (z - params_.axial_z0) +
         params_.axial_angle / std::sqrt(z) * angle;
}

double KinectNoise::DepthStep(double z) const {
  return z * z * params_.disparity_step_px / (params_.ir_focal_px * params_.baseline_m);
}

void KinectNoise::Apply(render::RgbdFrame& frame) {
  render::DepthImage& depth = frame.depth;
  render::RgbImage& rgb = frame.rgb;
  const render::CameraIntrinsics& k = frame.camera.intrinsics;
  const int w = depth.width, h = depth.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(std::max(h, 0));
  if (w <= 0 || h <= 0 || depth.metres.size() != n || rgb.width != w || rgb.height != h ||
      rgb.pixels.size() != 3 * n || k.width != w || k.height != h || !(k.fx > 0) || !(k.fy > 0)) {
    throw std::invalid_argument(fmt::format(
        "sensor noise needs colour and depth images of the intrinsics' size: colour {}x{} ({} bytes), depth "
        "{}x{} ({} values), intrinsics {}x{} fx {} fy {}",
        rgb.width, rgb.height, rgb.pixels.size(), w, h, depth.metres.size(), k.width, k.height, k.fx, k.fy));
  }
  ideal_.assign(depth.metres.begin(), depth.metres.end());
  angle_index_.resize(n);
  shadow_.resize(n);
  near_edge_.resize(n);
  const float step_abs = static_cast<float>(params_.edge_step_abs);
  const float step_rel = static_cast<float>(params_.edge_step_rel);
  auto same_surface = [&](float a, float b) {
    if (a <= 0.0f || b <= 0.0f) return a <= 0.0f && b <= 0.0f;
    return std::abs(a - b) <= std::max(step_abs, step_rel * std::min(a, b));
  };

  // Incidence angle of every pixel's surface, from the depth gradient: for
  // a pinhole camera, with x = (u - cx) / fx, y = (v - cy) / fy, r = (x, y,
  // 1) and z_u, z_v the depth differences per pixel, the surface normal is
  // (-fx z_u, -fy z_v, z + fx x z_u + fy y z_v) and its cosine with the ray
  // z / (|r| |normal|). Differences are central where both neighbours are
  // on the pixel's surface, one-sided at an edge; a pixel with no neighbour
  // on its surface in a direction has no angle (taken as normal incidence).
  // Pixels with a neighbour on another surface are depth edges.
  const float fx = static_cast<float>(k.fx), fy = static_cast<float>(k.fy);
  edge_.assign(n, 0);
  for (int v = 0; v < h; ++v) {
    const float y = static_cast<float>((v - k.cy) / k.fy);
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      angle_index_[i] = kAngleSamples - 1;
      const float z = ideal_[i];
      const bool right = u + 1 < w && same_surface(z, ideal_[i + 1]);
      const bool left = u > 0 && same_surface(z, ideal_[i - 1]);
      const bool down = v + 1 < h && same_surface(z, ideal_[i + static_cast<std::size_t>(w)]);
      const bool up = v > 0 && same_surface(z, ideal_[i - static_cast<std::size_t>(w)]);
      if ((u + 1 < w && !right) || (u > 0 && !left) || (v + 1 < h && !down) || (v > 0 && !up)) edge_[i] = 1;
      if (!(z > 0.0f) || !(left || right) || !(up || down)) continue;
      const float z_u = right && left ? 0.5f * (ideal_[i + 1] - ideal_[i - 1])
                                      : (right ? ideal_[i + 1] - z : z - ideal_[i - 1]);
      const std::size_t row = static_cast<std::size_t>(w);
      const float z_v = down && up ? 0.5f * (ideal_[i + row] - ideal_[i - row])
                                   : (down ? ideal_[i + row] - z : z - ideal_[i - row]);
      const float x = static_cast<float>(u - k.cx) / fx;
      const float gu = fx * z_u, gv = fy * z_v;
      const float nz = z + x * gu + y * gv;
      const float squared = (x * x + y * y + 1.0f) * (gu * gu + gv * gv + nz * nz);
      const float cosine = std::min(1.0f, z / std::sqrt(squared));
      angle_index_[i] = static_cast<std::uint16_t>(cosine * (kAngleSamples - 1) + 0.5f);
    }
  }
  // The pixels a lateral offset can carry across an edge: within
  // lateral_reach_ (Chebyshev) of an edge pixel, by a separable dilation.
  {
    const int r = lateral_reach_;
    std::vector<std::uint8_t>& rows = shadow_;  // scratch until the shadow pass
    for (int v = 0; v < h; ++v) {
      int last = -1000000;
      for (int u = 0; u < w; ++u) {
        if (edge_[static_cast<std::size_t>(v) * w + u]) last = u;
        rows[static_cast<std::size_t>(v) * w + u] = u - last <= r ? 1 : 0;
      }
      last = 1000000;
      for (int u = w - 1; u >= 0; --u) {
        if (edge_[static_cast<std::size_t>(v) * w + u]) last = u;
        if (last - u <= r) rows[static_cast<std::size_t>(v) * w + u] = 1;
      }
    }
    for (int u = 0; u < w; ++u) {
      int last = -1000000;
      for (int v = 0; v < h; ++v) {
        if (rows[static_cast<std::size_t>(v) * w + u]) last = v;
        near_edge_[static_cast<std::size_t>(v) * w + u] = v - last <= r ? 1 : 0;
      }
      last = 1000000;
      for (int v = h - 1; v >= 0; --v) {
        if (rows[static_cast<std::size_t>(v) * w + u]) last = v;
        if (last - v <= r) near_edge_[static_cast<std::size_t>(v) * w + u] = 1;
      }
    }
  }

  // The projector's shadow. The projector, baseline_m to the right of the
  // camera, sees the point of pixel u at column u - fx * b / z of its own
  // image. Scanning a row leftwards, a point whose projector column lies
  // right of one already passed is behind that point from the projector:
  // unlit, no pattern, no depth (a band left of anything in front of
  // something farther, fx * b * (1/z_near - 1/z_far) pixels wide).
  const float baseline_px = static_cast<float>(k.fx * params_.baseline_m);
  for (int v = 0; v < h; ++v) {
    float lowest = std::numeric_limits<float>::infinity();
    for (int u = w - 1; u >= 0; --u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      shadow_[i] = 0;
      const float z = ideal_[i];
      if (!(z > 0.0f)) continue;
      const float column = static_cast<float>(u) - baseline_px / z;
      if (column > lowest + 1e-3f) {
        shadow_[i] = 1;
      } else {
        lowest = std::min(lowest, column);
      }
    }
  }

  const float min_range = static_cast<float>(params_.min_range);
  const float max_range = static_cast<float>(params_.max_range);
  const float grazing_start = static_cast<float>(params_.grazing_start_deg * std::numbers::pi / 180.0);
  const float grazing_span =
      static_cast<float>((params_.grazing_end_deg - params_.grazing_start_deg) * std::numbers::pi / 180.0);
  const float disparity_scale = static_cast<float>(params_.ir_focal_px * params_.baseline_m);  // px * m
  const float disparity_step = static_cast<float>(params_.disparity_step_px);
  // Depth step 0 (a sensor scaled to ideal): no quantisation.
  const bool quantised = disparity_step > 0.0f;
  const float steps_per_inverse_depth = quantised ? disparity_scale / disparity_step : 0.0f;  // steps * m
  const float a = static_cast<float>(params_.axial_a), b = static_cast<float>(params_.axial_b);
  const float z0 = static_cast<float>(params_.axial_z0);
  const float edge_dropout = static_cast<float>(params_.edge_dropout);
  const float grazing_dropout = static_cast<float>(params_.grazing_dropout);
  const float unmeasurable_dropout = static_cast<float>(params_.unmeasurable_dropout);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      // Lateral: the depth edge wanders; this pixel may show the surface of
      // a neighbour across it.
      std::size_t source = i;
      if (near_edge_[i]) {
        const float sigma_l = angle_[angle_index_[i]].lateral_px;
        const int du = RoundToInt(sigma_l * Normal());
        const int dv = RoundToInt(sigma_l * Normal());
        if (du != 0 || dv != 0) {
          const int su = std::clamp(u + du, 0, w - 1), sv = std::clamp(v + dv, 0, h - 1);
          const std::size_t s = static_cast<std::size_t>(sv) * w + su;
          if (!same_surface(ideal_[i], ideal_[s])) source = s;
        }
      }
      float& out = depth.metres[i];
      const float z = ideal_[source];
      out = render::DepthImage::kNoSurface;
      if (!(z > 0.0f)) continue;
      if (shadow_[source] != 0 || z < min_range || z > max_range) {
        // The Kinect (probability 1) draws nothing here, so its stream of
        // draws is the same as before there was a scale.
        if (unmeasurable_dropout >= 1.0f) continue;
        if (unmeasurable_dropout > 0.0f && Uniform() < unmeasurable_dropout) continue;
      }
      if (edge_[i] && Uniform() < edge_dropout) continue;
      const AngleTerms& angle = angle_[angle_index_[source]];
      if (angle.theta > grazing_start) {
        const float dropped = grazing_span > 0.0f ? (angle.theta - grazing_start) / grazing_span : 1.0f;
        if (Uniform() < dropped * grazing_dropout) continue;
      }
      // angle.axial is the angle term at 1 m; it goes as 1 / sqrt(z).
      const float sigma = a + b * (z - z0) * (z - z0) + angle.axial / std::sqrt(z);
      const float step = quantised ? z * z / steps_per_inverse_depth : 0.0f;
      const float variance = sigma * sigma - step * step * (1.0f / 12.0f);
      const float noisy = z + (variance > 0.0f ? std::sqrt(variance) : 0.0f) * Normal();
      if (!(noisy > 0.0f)) continue;
      if (!quantised) {
        out = noisy;
        continue;
      }
      // Disparity comes in steps: depth takes the value of the nearest one.
      const int steps = RoundToInt(steps_per_inverse_depth / noisy);
      if (steps <= 0) continue;
      out = steps_per_inverse_depth / static_cast<float>(steps);
    }
  }

  // Colour: round(c + sigma * x) = c + round(sigma * x) for integer c, so
  // the rounded offsets come from a table; five 12-bit draws per word.
  std::uint8_t* channel = rgb.pixels.data();
  std::uint8_t* const end = channel + rgb.pixels.size();
  while (channel != end) {
    std::uint64_t word = generator_();
    for (int j = 0; j < 5 && channel != end; ++j, ++channel) {
      const int offset = colour_offsets_[static_cast<std::size_t>(word & (kTableSize - 1))];
      word >>= kTableBits;
      *channel = static_cast<std::uint8_t>(std::clamp(*channel + offset, 0, 255));
    }
  }
}

}  // namespace roboflow::perception
