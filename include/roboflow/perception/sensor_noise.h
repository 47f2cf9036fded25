#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

#include "roboflow/render/offscreen_renderer.h"

// The head camera as the PR2's Kinect (v1) sees, not as the renderer draws:
// a noise model applied to each rendered RGB-D frame before perception
// (docs/perception.md, "The sensor", gives the published numbers and their
// sources). Every draw comes from the model's own generator, seeded from
// the job's seed, so a run is deterministic.
namespace roboflow::perception {

// Which sensor perception sees through (`roboflow run --sensor`).
enum class SensorModel {
  kKinect,  // the Kinect noise model below (the default)
  kIdeal,   // the renderer's exact depth and colour
};

const char* ToString(SensorModel model);  // "kinect", "ideal"
// "kinect" or "ideal"; nullopt for anything else.
std::optional<SensorModel> ParseSensorModel(std::string_view text);

struct KinectNoiseParams {
  // Axial (depth) noise, Nguyen, Izadi & Lovell 2012: the standard deviation
  // of the measured depth at depth z (m) on a surface seen at incidence angle
  // theta (between the ray and the surface normal):
  //   sigma_z = axial_a + axial_b (z - axial_z0)^2
  //             + axial_angle / sqrt(z) * theta^2 / (pi/2 - theta)^2      (m)
  // It is the spread of the quantised depth the sensor reports: the
  // Gaussian drawn before quantisation is narrower by the quantisation's
  // own variance (step^2 / 12), so that the reported depth has sigma_z.
  double axial_a = 0.0012;
  double axial_b = 0.0019;
  double axial_z0 = 0.4;
  double axial_angle = 0.0001;
  // Lateral noise (Nguyen et al. 2012): edges in the depth image wander by
  //   sigma_L = lateral_px + lateral_angle_px * theta / (pi/2 - theta)   (pixels).
  // Each pixel takes the depth of the pixel at a Gaussian offset of that
  // spread when that pixel is on another surface (across a depth edge);
  // on one continuous surface the axial model already holds the error.
  double lateral_px = 0.8;
  double lateral_angle_px = 0.035;
  // Two neighbouring pixels are on different surfaces when their depths
  // differ by more than max(edge_step_abs, edge_step_rel * depth).
  double edge_step_abs = 0.02;
  double edge_step_rel = 0.03;
  // The Kinect matches its speckle pattern over a window of pixels, and a
  // window that straddles two surfaces often finds no match: a pixel next
  // to a depth edge (on either side) has no depth with this probability.
  // This one is the model's own choice (the papers above measure noise on
  // continuous surfaces, not dropout at edges), set to give silhouettes
  // the ragged one-pixel gaps of real Kinect frames.
  double edge_dropout = 0.5;
  // Depth from disparity (Khoshelham & Elberink 2012): the IR projector
  // sits baseline_m to the right of the IR camera (as the camera looks),
  // whose focal length is ir_focal_px; disparity is measured in steps of
  // disparity_step_px, so depth comes in steps of
  //   z^2 * disparity_step_px / (ir_focal_px * baseline_m)
  // (2.9 mm at 1 m, 11.5 mm at 2 m, 7.2 cm at 5 m). Surfaces the projector
  // cannot light (its shadow, left of anything in front of something
  // farther) have no depth.
  double baseline_m = 0.075;
  double ir_focal_px = 580.0;
  double disparity_step_px = 0.125;
  // The operating range: nearer or farther surfaces have no depth.
  double min_range = 0.5;
  double max_range = 5.0;
  // Surfaces seen at grazing angles return no pattern: a pixel's depth is
  // dropped with a probability rising linearly from 0 at grazing_start_deg
  // to 1 at grazing_end_deg of incidence.
  double grazing_start_deg = 70.0;
  double grazing_end_deg = 85.0;
  // Multiplies that probability (1: the Kinect; ScaledNoise sets it).
  double grazing_dropout = 1.0;
  // The chance that a pixel the sensor cannot measure (the projector's
  // shadow, out of range) has no depth: 1 for the Kinect, lower only for a
  // sensor scaled towards ideal (ScaledNoise).
  double unmeasurable_dropout = 1.0;
  // Colour: Gaussian noise per channel, in 8-bit levels.
  double colour_sigma = 3.0;
};

// The model's magnitudes times `scale` (a suite's `sensor_noise` sweep,
// `roboflow run --sensor-noise`): the depth, lateral and colour standard
// deviations, the depth step and every dropout probability (each at most
// 1). Scale 1 gives `params` exactly; scale 0 a sensor that reports the
// rendered frame bit for bit (no noise, no steps, no dropout); 2 twice the
// Kinect's noise. The range, baseline and focal length stay the sensor's.
// Throws std::invalid_argument unless scale is finite and >= 0.
KinectNoiseParams ScaledNoise(const KinectNoiseParams& params, double scale);

// The Kinect model, applied frame by frame. One per simulation run: its
// generator advances with every frame (not thread-safe).
class KinectNoise {
 public:
  explicit KinectNoise(std::uint64_t seed, KinectNoiseParams params = {});

  // Replaces the frame's exact depth and colour by what the Kinect would
  // report: no depth (DepthImage::kNoSurface) where it returns none (out of
  // range, projector shadow, grazing angle, some pixels at depth edges), quantised noisy depth
  // elsewhere, noisy colour. Throws std::invalid_argument when the images'
  // sizes disagree with each other or the intrinsics.
  void Apply(render::RgbdFrame& frame);

  // The model's numbers, for tests and documentation: sigma_z (m) at depth
  // z (m) and incidence theta (rad), and the depth step (m) at depth z.
  double AxialSigma(double z, double theta) const;
  double DepthStep(double z) const;

  const KinectNoiseParams& params() const { return params_; }

  // Normal deviates come from a table of this many quantiles.
  static constexpr int kTableBits = 12;
  static constexpr int kTableSize = 1 << kTableBits;

 private:
  static constexpr int kAngleSamples = 4097;  // cosines 0, 1/4096, ..., 1

  // 12 bits of the generator (five per 64-bit draw), a standard normal
  // deviate from them and a uniform in (0, 1). Defined here to be inlined:
  // the model draws about seven per pixel.
  std::uint32_t Bits12() {
    if (bits_left_ < kTableBits) {
      word_ = generator_();
      bits_left_ = 64;
    }
    const auto bits = static_cast<std::uint32_t>(word_ & (kTableSize - 1));
    word_ >>= kTableBits;
    bits_left_ -= kTableBits;
    return bits;
  }
  float Normal() { return normal_table_[Bits12()]; }
  float Uniform() { return (static_cast<float>(Bits12()) + 0.5f) / kTableSize; }

  // The model's terms at one incidence angle.
  struct AngleTerms {
    float theta = 0.0f;       // rad
    float lateral_px = 0.0f;  // sigma_L
    float axial = 0.0f;       // the axial angle term at 1 m, m
  };

  KinectNoiseParams params_;
  std::mt19937_64 generator_;
  std::uint64_t word_ = 0;  // unused bits of the last draw
  int bits_left_ = 0;
  std::vector<float> normal_table_;           // 4096 quantiles of the standard normal, unit variance
  std::vector<AngleTerms> angle_;             // at kAngleSamples cosines of the incidence angle
  int lateral_reach_ = 0;                     // pixels: the largest lateral offset
  std::vector<std::int16_t> colour_offsets_;  // round(colour_sigma * normal_table_[i])
  // Per-frame buffers, reused.
  std::vector<float> ideal_;
  std::vector<std::uint16_t> angle_index_;  // per pixel, into angle_
  std::vector<std::uint8_t> edge_, near_edge_, shadow_;
};

}  // namespace roboflow::perception
