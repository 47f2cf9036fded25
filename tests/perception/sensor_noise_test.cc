#include "roboflow/perception/sensor_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <set>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace roboflow::perception {
namespace {

using ::testing::HasSubstr;

constexpr int kWidth = 640, kHeight = 480;
constexpr double kFovyDeg = 44.314;  // the PR2 head camera's

// A synthetic frame: depth(u, v) from `depth_at`, mid-grey colour.
render::RgbdFrame Frame(const std::function<float(int, int)>& depth_at) {
  render::RgbdFrame frame;
  frame.camera.intrinsics = render::CameraIntrinsics::FromFovy(kFovyDeg, kWidth, kHeight);
  frame.depth.width = frame.rgb.width = kWidth;
  frame.depth.height = frame.rgb.height = kHeight;
  frame.depth.metres.resize(static_cast<std::size_t>(kWidth) * kHeight);
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u)
      frame.depth.metres[static_cast<std::size_t>(v) * kWidth + u] = depth_at(u, v);
  }
  frame.rgb.pixels.assign(static_cast<std::size_t>(kWidth) * kHeight * 3, 128);
  return frame;
}

// A wall facing the camera at depth z (fronto-parallel).
render::RgbdFrame Wall(float z) {
  return Frame([z](int, int) { return z; });
}

// A plane through the optical axis at depth z whose normal is turned by
// `angle` about the camera's x axis: seen at incidence `angle` at the
// image centre.
render::RgbdFrame TiltedPlane(float z, double angle) {
  const render::CameraIntrinsics k = render::CameraIntrinsics::FromFovy(kFovyDeg, kWidth, kHeight);
  return Frame([&](int, int v) {
    const double y = (v - k.cy) / k.fy;
    return static_cast<float>(z * std::cos(angle) / (y * std::sin(angle) + std::cos(angle)));
  });
}

struct Moments {
  int count = 0;
  int invalid = 0;
  double mean = 0.0;
  double std = 0.0;
};

// Depth statistics over the pixels of [u0, u1) x [v0, v1).
Moments DepthMoments(const render::DepthImage& depth, int u0, int u1, int v0, int v1) {
  Moments m;
  double sum = 0.0, squares = 0.0;
  for (int v = v0; v < v1; ++v) {
    for (int u = u0; u < u1; ++u) {
      const float z = depth.At(u, v);
      if (z == render::DepthImage::kNoSurface) {
        ++m.invalid;
        continue;
      }
      ++m.count;
      sum += z;
      squares += static_cast<double>(z) * z;
    }
  }
  if (m.count > 0) {
    m.mean = sum / m.count;
    m.std = std::sqrt(std::max(0.0, squares / m.count - m.mean * m.mean));
  }
  return m;
}

double InvalidFraction(const render::DepthImage& depth, int u0, int u1, int v0, int v1) {
  const Moments m = DepthMoments(depth, u0, u1, v0, v1);
  return static_cast<double>(m.invalid) / (m.invalid + m.count);
}

TEST(KinectNoiseTest, ModelNumbersAreThePublishedOnes) {
  const KinectNoise noise(1);
  // Nguyen et al. 2012 at normal incidence: 1.88 mm at 1 m, 6.06 mm at 2 m.
  EXPECT_NEAR(noise.AxialSigma(1.0, 0.0), 0.0012 + 0.0019 * 0.36, 1e-12);
  EXPECT_NEAR(noise.AxialSigma(2.0, 0.0), 0.0012 + 0.0019 * 2.56, 1e-12);
  // Grows with the incidence angle.
  EXPECT_GT(noise.AxialSigma(1.0, 1.2), noise.AxialSigma(1.0, 0.0) + 0.001);
  // Depth steps (Khoshelham & Elberink 2012): z^2 / (580 px * 0.075 m) / 8.
  EXPECT_NEAR(noise.DepthStep(1.0), 0.00287, 0.00001);
  EXPECT_NEAR(noise.DepthStep(2.0), 0.01149, 0.00001);
  EXPECT_NEAR(noise.DepthStep(5.0), 0.0718, 0.0001);
}

TEST(KinectNoiseTest, DepthSpreadOnAWallIsTheAxialModelsAt1mAnd2m) {
  for (const float z : {1.0f, 2.0f}) {
    SCOPED_TRACE(z);
    KinectNoise noise(42);
    render::RgbdFrame frame = Wall(z);
    noise.Apply(frame);
    // The centre of the image, where the rays are within 9 degrees of the
    // wall's normal (the angle term adds < 0.01 mm).
    const Moments m = DepthMoments(frame.depth, 220, 420, 140, 340);
    EXPECT_EQ(m.invalid, 0);
    const double sigma = noise.AxialSigma(z, 0.0);
    std::printf("wall at %.1f m: depth std %.2f mm (model %.2f mm), mean error %.2f mm\n", z, 1000 * m.std,
                1000 * sigma, 1000 * (m.mean - z));
    EXPECT_NEAR(m.std, sigma, 0.05 * sigma);
    EXPECT_NEAR(m.mean, z, 0.1 * sigma);
  }
}

TEST(KinectNoiseTest, DepthComesInDisparitySteps) {
  KinectNoise noise(7);
  render::RgbdFrame frame = Wall(2.0f);
  noise.Apply(frame);
  std::set<float> values;
  for (int v = 140; v < 340; ++v) {
    for (int u = 220; u < 420; ++u) values.insert(frame.depth.At(u, v));
  }
  // A handful of levels (+-3 sigma over 11.5 mm steps), not a continuum.
  ASSERT_GE(values.size(), 3u);
  EXPECT_LE(values.size(), 9u);
  const std::vector<float> levels(values.begin(), values.end());
  for (std::size_t i = 1; i < levels.size(); ++i) {
    const double middle = 0.5 * (levels[i] + levels[i - 1]);
    EXPECT_NEAR(levels[i] - levels[i - 1], noise.DepthStep(middle), 0.01 * noise.DepthStep(middle)) << i;
  }
}

TEST(KinectNoiseTest, TheProjectorsShadowLeftOfANearObjectHasNoDepth) {
  // A block at 1 m in front of a wall at 2 m, columns 270-369: the shadow
  // is fx * 0.075 m * (1/1 - 1/2) ~ 22 pixels wide, left of it.
  KinectNoise noise(3);
  render::RgbdFrame frame =
      Frame([](int u, int v) { return (u >= 270 && u < 370 && v >= 140 && v < 340) ? 1.0f : 2.0f; });
  const double fx = frame.camera.intrinsics.fx;
  const int shadow = static_cast<int>(std::lround(fx * 0.075 * 0.5));
  ASSERT_NEAR(shadow, 22, 1);
  noise.Apply(frame);
  // Away from the jittering edges (3 pixels): the shadow band all invalid,
  // the block and the wall right of it all valid.
  EXPECT_GT(InvalidFraction(frame.depth, 270 - shadow + 3, 270 - 3, 150, 330), 0.99);
  EXPECT_LT(InvalidFraction(frame.depth, 273, 367, 150, 330), 0.001);
  EXPECT_LT(InvalidFraction(frame.depth, 373, 400, 150, 330), 0.001);
  EXPECT_LT(InvalidFraction(frame.depth, 200, 270 - shadow - 3, 150, 330), 0.001);
  // Along the block's top edge (rows 139 and 140, away from the corners and
  // the shadow) half the pixels on either side have no depth.
  EXPECT_NEAR(InvalidFraction(frame.depth, 280, 360, 139, 141), noise.params().edge_dropout, 0.08);
  EXPECT_LT(InvalidFraction(frame.depth, 280, 360, 144, 146), 0.001);
  // The edges themselves are ragged: lateral noise (0.8 px) moves the
  // block's right edge; some wall pixels show the block and vice versa.
  int swapped = 0;
  for (int v = 150; v < 330; ++v) {
    swapped += frame.depth.At(370, v) > 0 && frame.depth.At(370, v) < 1.5f ? 1 : 0;
    swapped += frame.depth.At(369, v) > 1.5f ? 1 : 0;
  }
  EXPECT_GT(swapped, 20);
  EXPECT_LT(swapped, 200);
}

TEST(KinectNoiseTest, GrazingSurfacesLoseTheirDepth) {
  // 60 degrees: all there; 80: two thirds dropped (linear from 70 to 85).
  KinectNoise noise(11);
  render::RgbdFrame steep = TiltedPlane(1.0f, 60.0 * std::numbers::pi / 180.0);
  noise.Apply(steep);
  EXPECT_LT(InvalidFraction(steep.depth, 220, 420, 235, 245), 0.001);
  render::RgbdFrame grazing = TiltedPlane(1.0f, 80.0 * std::numbers::pi / 180.0);
  noise.Apply(grazing);
  EXPECT_NEAR(InvalidFraction(grazing.depth, 220, 420, 235, 245), 10.0 / 15.0, 0.04);
}

TEST(KinectNoiseTest, OutsideTheOperatingRangeThereIsNoDepth) {
  KinectNoise noise(5);
  for (const float z : {0.4f, 5.5f}) {
    render::RgbdFrame frame = Wall(z);
    noise.Apply(frame);
    EXPECT_EQ(InvalidFraction(frame.depth, 0, kWidth, 0, kHeight), 1.0) << z;
  }
  render::RgbdFrame empty = Wall(render::DepthImage::kNoSurface);
  noise.Apply(empty);
  EXPECT_EQ(InvalidFraction(empty.depth, 0, kWidth, 0, kHeight), 1.0);
}

TEST(KinectNoiseTest, ColourNoiseHasTheModelsSpread) {
  KinectNoise noise(9);
  render::RgbdFrame frame = Wall(1.0f);
  noise.Apply(frame);
  double sum = 0.0, squares = 0.0;
  for (const std::uint8_t c : frame.rgb.pixels) {
    sum += c;
    squares += static_cast<double>(c) * c;
  }
  const double count = static_cast<double>(frame.rgb.pixels.size());
  const double mean = sum / count;
  EXPECT_NEAR(mean, 128.0, 0.05);
  // Rounding to levels adds 1/12 level^2.
  EXPECT_NEAR(std::sqrt(squares / count - mean * mean), std::sqrt(9.0 + 1.0 / 12.0), 0.05);
  // Clamped at the ends of the scale.
  render::RgbdFrame black = Wall(1.0f);
  std::fill(black.rgb.pixels.begin(), black.rgb.pixels.end(), 0);
  noise.Apply(black);
  EXPECT_EQ(*std::min_element(black.rgb.pixels.begin(), black.rgb.pixels.end()), 0);
  EXPECT_GT(*std::max_element(black.rgb.pixels.begin(), black.rgb.pixels.end()), 0);
}

TEST(KinectNoiseTest, SameSeedSameFramesBitForBitOtherSeedOtherFrames) {
  const render::RgbdFrame ideal = Frame([](int u, int v) {
    return (u >= 270 && u < 370 && v >= 140 && v < 340) ? 1.0f : 1.6f + 0.001f * static_cast<float>(v);
  });
  KinectNoise a(2015), b(2015), c(2016);
  for (int frame_index = 0; frame_index < 2; ++frame_index) {
    render::RgbdFrame fa = ideal, fb = ideal, fc = ideal;
    a.Apply(fa);
    b.Apply(fb);
    c.Apply(fc);
    EXPECT_EQ(fa.depth.metres, fb.depth.metres);
    EXPECT_EQ(fa.rgb.pixels, fb.rgb.pixels);
    EXPECT_NE(fa.depth.metres, fc.depth.metres);
    EXPECT_NE(fa.rgb.pixels, fc.rgb.pixels);
  }
  // The generator advances: the second frame differs from the first.
  KinectNoise d(2015);
  render::RgbdFrame first = ideal, second = ideal;
  d.Apply(first);
  d.Apply(second);
  EXPECT_NE(first.depth.metres, second.depth.metres);
}

TEST(KinectNoiseTest, MismatchedImagesAreRejectedWithTheSizes) {
  KinectNoise noise(1);
  render::RgbdFrame frame = Wall(1.0f);
  frame.rgb.width = 320;
  try {
    noise.Apply(frame);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("colour 320x480 (921600 bytes), depth 640x480 (307200 values)"));
  }
}

// A scene with every part the model treats apart: a block at 1 m before a
// sloping wall (edges, the projector's shadow), rows too near and too far,
// a grazing band, colours that vary.
render::RgbdFrame BusyFrame() {
  render::RgbdFrame frame = Frame([](int u, int v) {
    if (v < 20) return 0.4f;    // nearer than the range
    if (v >= 460) return 6.0f;  // farther
    if (u >= 270 && u < 370 && v >= 140 && v < 340) return 1.0f;
    if (u < 60) return 1.2f + 0.02f * static_cast<float>(u);  // steep, about 80 degrees
    return 1.6f + 0.001f * static_cast<float>(v);
  });
  for (std::size_t i = 0; i < frame.rgb.pixels.size(); ++i)
    frame.rgb.pixels[i] = static_cast<std::uint8_t>((i * 7 + i / 1920) % 256);
  return frame;
}

// The `sensor_noise` sweep's scale: 1 is the model exactly (the same draws,
// the same frames), 0 the rendered frame bit for bit, others scale the
// spread and the dropout.
TEST(ScaledNoiseTest, ScaleOneIsTheModelAndZeroIsTheIdealFrameBitForBit) {
  const render::RgbdFrame ideal = BusyFrame();
  for (int frame_index = 0; frame_index < 2; ++frame_index) {
    KinectNoise model(2015), one(2015, ScaledNoise({}, 1.0)), zero(2015, ScaledNoise({}, 0.0));
    render::RgbdFrame a = ideal, b = ideal, c = ideal;
    model.Apply(a);
    one.Apply(b);
    zero.Apply(c);
    EXPECT_EQ(a.depth.metres, b.depth.metres);
    EXPECT_EQ(a.rgb.pixels, b.rgb.pixels);
    EXPECT_NE(a.depth.metres, ideal.depth.metres);
    EXPECT_EQ(c.depth.metres, ideal.depth.metres);
    EXPECT_EQ(c.rgb.pixels, ideal.rgb.pixels);
  }
}

TEST(ScaledNoiseTest, ScaleMultipliesTheSpreadAndTheDropout) {
  const KinectNoiseParams kinect;
  const KinectNoiseParams twice = ScaledNoise(kinect, 2.0);
  EXPECT_EQ(twice.axial_a, 2 * kinect.axial_a);
  EXPECT_EQ(twice.lateral_px, 2 * kinect.lateral_px);
  EXPECT_EQ(twice.colour_sigma, 2 * kinect.colour_sigma);
  EXPECT_EQ(twice.disparity_step_px, 2 * kinect.disparity_step_px);
  EXPECT_EQ(twice.edge_dropout, 1.0);  // 2 x 0.5, a probability
  EXPECT_EQ(twice.unmeasurable_dropout, 1.0);
  EXPECT_EQ(twice.min_range, kinect.min_range);
  EXPECT_EQ(twice.baseline_m, kinect.baseline_m);
  // The depth spread on a wall at 1 m follows the scale.
  for (const double scale : {0.5, 2.0}) {
    SCOPED_TRACE(scale);
    KinectNoise noise(42, ScaledNoise({}, scale));
    render::RgbdFrame frame = Wall(1.0f);
    noise.Apply(frame);
    const Moments m = DepthMoments(frame.depth, 220, 420, 140, 340);
    EXPECT_EQ(m.invalid, 0);
    const double sigma = scale * KinectNoise(42).AxialSigma(1.0, 0.0);
    EXPECT_NEAR(m.std, sigma, 0.06 * sigma);
  }
  // Half the Kinect's noise: half of the projector's shadow still has depth.
  KinectNoise half(3, ScaledNoise({}, 0.5));
  render::RgbdFrame frame =
      Frame([](int u, int v) { return (u >= 270 && u < 370 && v >= 140 && v < 340) ? 1.0f : 2.0f; });
  half.Apply(frame);
  EXPECT_NEAR(InvalidFraction(frame.depth, 270 - 22 + 3, 270 - 3, 150, 330), 0.5, 0.05);
}

TEST(ScaledNoiseTest, NegativeOrNonFiniteScalesAreRefused) {
  for (const double scale : {-0.5, std::nan(""), HUGE_VAL}) {
    try {
      ScaledNoise({}, scale);
      FAIL() << "no exception for " << scale;
    } catch (const std::invalid_argument& error) {
      EXPECT_THAT(error.what(), HasSubstr("sensor noise scale must be a finite number >= 0, not "));
    }
  }
}

TEST(SensorModelTest, NamesReadBack) {
  EXPECT_STREQ(ToString(SensorModel::kKinect), "kinect");
  EXPECT_STREQ(ToString(SensorModel::kIdeal), "ideal");
  EXPECT_EQ(ParseSensorModel("kinect"), SensorModel::kKinect);
  EXPECT_EQ(ParseSensorModel("ideal"), SensorModel::kIdeal);
  EXPECT_EQ(ParseSensorModel("Kinect"), std::nullopt);
  EXPECT_EQ(ParseSensorModel(""), std::nullopt);
}

}  // namespace
}  // namespace roboflow::perception
